#include "link/byte_intake.hpp"

#include <array>
#include <cstddef>

#include "control/timing.hpp"

namespace rd::fw {
namespace {

constexpr std::size_t kUartChunk = 64;
constexpr std::size_t kMaxChunksPerStep = 4;  // 256 bytes/ms: far above the modem's rate

}  // namespace

void ByteIntake::step(hal::Micros now_us, const codec::ModemConfig& modem, codec::ModemSink& sink) {
    std::array<std::uint8_t, kUartChunk> chunk{};
    for (std::size_t i = 0; i < kMaxChunksPerStep; ++i) {
        const std::size_t n = uart_.read(chunk);
        if (n == 0) break;
        last_byte_us_ = now_us;
        receiver_.push(std::span<const std::uint8_t>(chunk).first(n), sink);
    }
    if (receiver_.in_packet() && timed_out_us(now_us, last_byte_us_, codec::line_idle_us(modem))) {
        receiver_.line_idle(sink);
    }
}

}  // namespace rd::fw
