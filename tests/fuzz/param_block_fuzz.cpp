// The stored parameter block's decoder on any bytes: no crash, and either Ok with
// every persisted parameter valid and the block re-encoding to one that decodes to
// the same configuration, or an error with the configuration untouched. Each input is
// decoded as it is and with its CRC made correct, so the pairs get parsed too.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "params/param_block.hpp"
#include "rd/codec/crc16.hpp"

namespace {

std::vector<std::uint8_t> block_of(const rd::fw::RobotConfig& config) {
    std::vector<std::uint8_t> b(rd::fw::kMaxParamBlockBytes);
    b.resize(rd::fw::encode_param_block(config, b));
    if (b.size() != rd::fw::kMaxParamBlockBytes) std::abort();
    return b;
}

void check_decode(std::span<const std::uint8_t> input) {
    rd::fw::RobotConfig config{};
    const auto before = block_of(config);
    const auto result = rd::fw::decode_param_block(input, config);
    if (result != rd::fw::ParamLoad::Ok) {
        if (block_of(config) != before) std::abort();  // a refused block changed something
        return;
    }
    for (const auto& p : rd::fw::param_table()) {
        if (p.has(rd::fw::ParamFlag::Persisted) && !rd::fw::param_value_valid(p, p.get(config, {}))) std::abort();
    }
    const auto again = block_of(config);
    rd::fw::RobotConfig reloaded{};
    if (rd::fw::decode_param_block(again, reloaded) != rd::fw::ParamLoad::Ok || block_of(reloaded) != again)
        std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> input(data, data + size);
    check_decode(input);
    if (size >= 4) {
        const std::size_t end = 4 + std::size_t{input[3]} * 6;
        if (size >= end + 2) {
            const auto crc = rd::codec::crc16_ccitt_false(std::span<const std::uint8_t>(input).first(end));
            input[end] = static_cast<std::uint8_t>(crc >> 8);
            input[end + 1] = static_cast<std::uint8_t>(crc);
            check_decode(input);
        }
    }
    return 0;
}
