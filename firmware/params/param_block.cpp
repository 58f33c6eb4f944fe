#include "params/param_block.hpp"

#include <bit>

#include "rd/codec/byte_io.hpp"
#include "rd/codec/crc16.hpp"

namespace rd::fw {
namespace {

constexpr std::uint8_t kMagic0 = 'R';
constexpr std::uint8_t kMagic1 = 'D';
constexpr std::size_t kCrcBytes = 2;

}  // namespace

const char* to_string(ParamLoad result) {
    switch (result) {
        case ParamLoad::Ok: return "ok";
        case ParamLoad::Empty: return "empty";
        case ParamLoad::TooShort: return "too-short";
        case ParamLoad::BadMagic: return "bad-magic";
        case ParamLoad::BadVersion: return "bad-version";
        case ParamLoad::BadCrc: return "bad-crc";
        case ParamLoad::BadValue: return "bad-value";
    }
    return "?";
}

std::size_t encode_param_block(const RobotConfig& config, std::span<std::uint8_t> out) {
    if (out.size() < kMaxParamBlockBytes) return 0;
    codec::ByteWriter w(out);
    w.u8(kMagic0);
    w.u8(kMagic1);
    w.u8(kParamBlockVersion);
    w.u8(static_cast<std::uint8_t>(kPersistedParamCount));
    for (const ParamDef& p : param_table()) {
        if (!p.has(ParamFlag::Persisted)) continue;
        w.u16(p.id);
        w.u32(std::bit_cast<std::uint32_t>(p.get(config, ParamReadings{})));
    }
    w.u16(codec::crc16_ccitt_false(w.written()));
    return w.overflow() || w.size() != kMaxParamBlockBytes ? 0 : w.size();
}

ParamLoad decode_param_block(std::span<const std::uint8_t> block, RobotConfig& config) {
    if (block.empty()) return ParamLoad::Empty;
    if (block.size() < kParamBlockHeaderBytes + kCrcBytes) return ParamLoad::TooShort;
    if (block[0] != kMagic0 || block[1] != kMagic1) return ParamLoad::BadMagic;
    if (block[2] != kParamBlockVersion) return ParamLoad::BadVersion;
    const std::size_t pairs = block[3];
    const std::size_t size = kParamBlockHeaderBytes + pairs * kParamBlockPairBytes + kCrcBytes;
    if (block.size() < size) return ParamLoad::TooShort;
    const auto body = block.first(size - kCrcBytes);
    const auto stored_crc = static_cast<std::uint16_t>((block[size - 2] << 8) | block[size - 1]);
    if (codec::crc16_ccitt_false(body) != stored_crc) return ParamLoad::BadCrc;

    RobotConfig loaded = config;
    codec::ByteReader r(body.subspan(kParamBlockHeaderBytes));
    for (std::size_t i = 0; i < pairs; ++i) {
        const std::uint16_t id = r.u16();
        const float value = std::bit_cast<float>(r.u32());
        const ParamDef* p = find_param(id);
        if (p == nullptr || !p->has(ParamFlag::Persisted)) continue;  // a newer firmware's, or no longer stored
        if (!param_value_valid(*p, value)) return ParamLoad::BadValue;
        p->set(loaded, value);
    }
    config = loaded;
    return ParamLoad::Ok;
}

}  // namespace rd::fw
