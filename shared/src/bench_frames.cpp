#include "rd/codec/bench_frames.hpp"

#include <bit>
#include <cmath>

#include "rd/codec/byte_io.hpp"
#include "rd/codec/wire_scales.hpp"

namespace rd::codec {
namespace {

namespace s = scales;

// Shared envelope handling for the fixed-size single-robot frames.
DecodeError open_fixed(std::span<const std::uint8_t> in, FrameType expected, std::size_t size, FrameHeader& header,
                       ByteReader& body, std::uint8_t& robot_id) {
    if (const DecodeError e = read_envelope(in, header); e != DecodeError::Ok) return e;
    if (header.type != expected) return DecodeError::WrongType;
    if (in.size() < size) return DecodeError::TooShort;
    if (in.size() > size) return DecodeError::TooLong;
    body = ByteReader(in.subspan(kHeaderSize, size - kHeaderSize - kCrcSize));
    robot_id = body.u8();
    return robot_id > kMaxRobotId ? DecodeError::BadRobotId : DecodeError::Ok;
}

EncodeResult close_fixed(ByteWriter& w, std::span<std::uint8_t> out, std::size_t size, std::uint8_t saturated) {
    const std::size_t written = finish_frame(w, out);
    if (written != size) return {EncodeError::BufferTooSmall, 0, 0};
    return {EncodeError::Ok, written, saturated};
}

bool valid_kick_kind(KickKind kind) { return kind == KickKind::Straight || kind == KickKind::Chip; }

}  // namespace

EncodeResult encode_bench_kick(const BenchKick& f, std::span<std::uint8_t> out) {
    if (f.robot_id > kMaxRobotId) return {EncodeError::BadRobotId, 0, 0};
    if (!valid_kick_kind(f.kind) || static_cast<std::uint8_t>(f.mode) > 1) return {EncodeError::BadEnum, 0, 0};
    if (!std::isfinite(f.speed_mps) || !std::isfinite(f.pulse_width_s)) return {EncodeError::NotFinite, 0, 0};
    if (out.size() < kBenchKickFrameBytes) return {EncodeError::BufferTooSmall, 0, 0};
    SaturationCounter q;
    const std::int32_t value = f.mode == BenchKickMode::BySpeed ? q(s::kBenchKickSpeed_mps, f.speed_mps)
                                                                : q(s::kBenchPulseWidth_s, f.pulse_width_s);
    ByteWriter w(out);
    write_header(w, {FrameType::BenchKick, f.team_id, f.sequence});
    w.u8(f.robot_id);
    w.u8(static_cast<std::uint8_t>(f.kind));
    w.u8(static_cast<std::uint8_t>(f.mode));
    w.u16(static_cast<std::uint16_t>(value));
    return close_fixed(w, out, kBenchKickFrameBytes, q.count());
}

DecodeError decode_bench_kick(std::span<const std::uint8_t> in, BenchKick& frame) {
    FrameHeader h;
    ByteReader r(in);
    BenchKick f;
    if (const DecodeError e = open_fixed(in, FrameType::BenchKick, kBenchKickFrameBytes, h, r, f.robot_id);
        e != DecodeError::Ok) {
        return e;
    }
    f.team_id = h.team_id;
    f.sequence = h.sequence;
    f.kind = static_cast<KickKind>(r.u8());
    const std::uint8_t mode = r.u8();
    const std::uint16_t value = r.u16();
    if (!valid_kick_kind(f.kind) || mode > 1) return DecodeError::ReservedValue;
    f.mode = static_cast<BenchKickMode>(mode);
    if (f.mode == BenchKickMode::BySpeed) {
        if (value > s::kBenchKickSpeed_mps.raw_max) return DecodeError::ReservedValue;
        f.speed_mps = s::kBenchKickSpeed_mps.to_si(value);
    } else {
        if (value > s::kBenchPulseWidth_s.raw_max) return DecodeError::ReservedValue;
        f.pulse_width_s = s::kBenchPulseWidth_s.to_si(value);
    }
    frame = f;
    return DecodeError::Ok;
}

EncodeResult encode_bench_dribble(const BenchDribble& f, std::span<std::uint8_t> out) {
    if (f.robot_id > kMaxRobotId) return {EncodeError::BadRobotId, 0, 0};
    if (!std::isfinite(f.roller_speed_radps) || !std::isfinite(f.duration_s)) return {EncodeError::NotFinite, 0, 0};
    if (out.size() < kBenchDribbleFrameBytes) return {EncodeError::BufferTooSmall, 0, 0};
    SaturationCounter q;
    ByteWriter w(out);
    write_header(w, {FrameType::BenchDribble, f.team_id, f.sequence});
    w.u8(f.robot_id);
    w.i16(static_cast<std::int16_t>(q(s::kBenchDribblerSpeed_radps, f.roller_speed_radps)));
    w.u16(static_cast<std::uint16_t>(q(s::kBenchDuration_s, f.duration_s)));
    return close_fixed(w, out, kBenchDribbleFrameBytes, q.count());
}

DecodeError decode_bench_dribble(std::span<const std::uint8_t> in, BenchDribble& frame) {
    FrameHeader h;
    ByteReader r(in);
    BenchDribble f;
    if (const DecodeError e = open_fixed(in, FrameType::BenchDribble, kBenchDribbleFrameBytes, h, r, f.robot_id);
        e != DecodeError::Ok) {
        return e;
    }
    f.team_id = h.team_id;
    f.sequence = h.sequence;
    const std::int16_t speed = r.i16();
    const std::uint16_t duration = r.u16();
    if (speed < s::kBenchDribblerSpeed_radps.raw_min || speed > s::kBenchDribblerSpeed_radps.raw_max ||
        duration > s::kBenchDuration_s.raw_max) {
        return DecodeError::ReservedValue;
    }
    f.roller_speed_radps = s::kBenchDribblerSpeed_radps.to_si(speed);
    f.duration_s = s::kBenchDuration_s.to_si(duration);
    frame = f;
    return DecodeError::Ok;
}

EncodeResult encode_param_read(const ParamRead& f, std::span<std::uint8_t> out) {
    if (f.robot_id > kMaxRobotId) return {EncodeError::BadRobotId, 0, 0};
    if (out.size() < kParamReadFrameBytes) return {EncodeError::BufferTooSmall, 0, 0};
    ByteWriter w(out);
    write_header(w, {FrameType::ParamRead, f.team_id, f.sequence});
    w.u8(f.robot_id);
    w.u16(f.parameter_id);
    return close_fixed(w, out, kParamReadFrameBytes, 0);
}

DecodeError decode_param_read(std::span<const std::uint8_t> in, ParamRead& frame) {
    FrameHeader h;
    ByteReader r(in);
    ParamRead f;
    if (const DecodeError e = open_fixed(in, FrameType::ParamRead, kParamReadFrameBytes, h, r, f.robot_id);
        e != DecodeError::Ok) {
        return e;
    }
    f.team_id = h.team_id;
    f.sequence = h.sequence;
    f.parameter_id = r.u16();
    frame = f;
    return DecodeError::Ok;
}

EncodeResult encode_param_write(const ParamWrite& f, std::span<std::uint8_t> out) {
    if (f.robot_id > kMaxRobotId) return {EncodeError::BadRobotId, 0, 0};
    if (!std::isfinite(f.value)) return {EncodeError::NotFinite, 0, 0};
    if (out.size() < kParamWriteFrameBytes) return {EncodeError::BufferTooSmall, 0, 0};
    ByteWriter w(out);
    write_header(w, {FrameType::ParamWrite, f.team_id, f.sequence});
    w.u8(f.robot_id);
    w.u16(f.parameter_id);
    w.u32(std::bit_cast<std::uint32_t>(f.value));
    return close_fixed(w, out, kParamWriteFrameBytes, 0);
}

DecodeError decode_param_write(std::span<const std::uint8_t> in, ParamWrite& frame) {
    FrameHeader h;
    ByteReader r(in);
    ParamWrite f;
    if (const DecodeError e = open_fixed(in, FrameType::ParamWrite, kParamWriteFrameBytes, h, r, f.robot_id);
        e != DecodeError::Ok) {
        return e;
    }
    f.team_id = h.team_id;
    f.sequence = h.sequence;
    f.parameter_id = r.u16();
    f.value = std::bit_cast<float>(r.u32());
    if (!std::isfinite(f.value)) return DecodeError::ReservedValue;
    frame = f;
    return DecodeError::Ok;
}

EncodeResult encode_param_value(const ParamValue& f, std::span<std::uint8_t> out) {
    if (f.robot_id > kMaxRobotId) return {EncodeError::BadRobotId, 0, 0};
    if (static_cast<std::uint8_t>(f.status) >= kParamStatusCount) return {EncodeError::BadEnum, 0, 0};
    if (!std::isfinite(f.value)) return {EncodeError::NotFinite, 0, 0};
    if (out.size() < kParamValueFrameBytes) return {EncodeError::BufferTooSmall, 0, 0};
    ByteWriter w(out);
    write_header(w, {FrameType::ParamValue, f.team_id, f.sequence});
    w.u8(f.robot_id);
    w.u16(f.parameter_id);
    w.u8(static_cast<std::uint8_t>(f.status));
    w.u32(std::bit_cast<std::uint32_t>(f.value));
    return close_fixed(w, out, kParamValueFrameBytes, 0);
}

DecodeError decode_param_value(std::span<const std::uint8_t> in, ParamValue& frame) {
    FrameHeader h;
    ByteReader r(in);
    ParamValue f;
    if (const DecodeError e = open_fixed(in, FrameType::ParamValue, kParamValueFrameBytes, h, r, f.robot_id);
        e != DecodeError::Ok) {
        return e;
    }
    f.team_id = h.team_id;
    f.sequence = h.sequence;
    f.parameter_id = r.u16();
    const std::uint8_t status = r.u8();
    if (status >= kParamStatusCount) return DecodeError::ReservedValue;
    f.status = static_cast<ParamStatus>(status);
    f.value = std::bit_cast<float>(r.u32());
    if (!std::isfinite(f.value)) return DecodeError::ReservedValue;
    frame = f;
    return DecodeError::Ok;
}

EncodeResult encode_bench_wheel(const BenchWheel& f, std::span<std::uint8_t> out) {
    if (f.robot_id > kMaxRobotId) return {EncodeError::BadRobotId, 0, 0};
    if (f.wheel >= kBenchWheelCount) return {EncodeError::BadEnum, 0, 0};
    if (!std::isfinite(f.speed_radps) || !std::isfinite(f.duration_s)) return {EncodeError::NotFinite, 0, 0};
    if (out.size() < kBenchWheelFrameBytes) return {EncodeError::BufferTooSmall, 0, 0};
    SaturationCounter q;
    ByteWriter w(out);
    write_header(w, {FrameType::BenchWheel, f.team_id, f.sequence});
    w.u8(f.robot_id);
    w.u8(f.wheel);
    w.i16(static_cast<std::int16_t>(q(s::kWheelSpeed_radps, f.speed_radps)));
    w.u16(static_cast<std::uint16_t>(q(s::kBenchDuration_s, f.duration_s)));
    return close_fixed(w, out, kBenchWheelFrameBytes, q.count());
}

DecodeError decode_bench_wheel(std::span<const std::uint8_t> in, BenchWheel& frame) {
    FrameHeader h;
    ByteReader r(in);
    BenchWheel f;
    if (const DecodeError e = open_fixed(in, FrameType::BenchWheel, kBenchWheelFrameBytes, h, r, f.robot_id);
        e != DecodeError::Ok) {
        return e;
    }
    f.team_id = h.team_id;
    f.sequence = h.sequence;
    f.wheel = r.u8();
    const std::int16_t speed = r.i16();
    const std::uint16_t duration = r.u16();
    if (f.wheel >= kBenchWheelCount || speed < s::kWheelSpeed_radps.raw_min || duration > s::kBenchDuration_s.raw_max) {
        return DecodeError::ReservedValue;
    }
    f.speed_radps = s::kWheelSpeed_radps.to_si(speed);
    f.duration_s = s::kBenchDuration_s.to_si(duration);
    frame = f;
    return DecodeError::Ok;
}

}  // namespace rd::codec
