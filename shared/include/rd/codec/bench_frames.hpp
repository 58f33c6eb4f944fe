#pragma once
// Bench frames for the host's kick / dribble test CLI and parameter access, each for
// one robot. Bodies after the 5-byte header, all big-endian:
//
//   BenchKick     robot u8 | kind u8 (1 straight, 2 chip) | mode u8 (0 speed, 1 pulse)
//                 | value u16 (0.01 m/s, or pulse width in µs)             -> 12 bytes
//   BenchDribble  robot u8 | roller speed i16 (1 rad/s) | duration u16 (ms) -> 12 bytes
//   ParamRead     robot u8 | parameter id u16                               -> 10 bytes
//   ParamWrite    robot u8 | parameter id u16 | value f32 (IEEE 754 binary32) -> 14 bytes
//   ParamValue    robot u8 | parameter id u16 | status u8 | value f32         -> 15 bytes
//   BenchWheel    robot u8 | wheel u8 (0..3) | wheel speed i16 (0.01 rad/s)
//                 | duration u16 (ms)                                       -> 13 bytes
//
// Parameter values travel as IEEE 754 binary32, big-endian (both CPUs are IEEE 754);
// NaN and infinities are refused both ways.
#include <cstddef>
#include <cstdint>
#include <span>

#include "rd/codec/command_frame.hpp"

namespace rd::codec {

enum class BenchKickMode : std::uint8_t { BySpeed = 0, ByPulseWidth = 1 };

struct BenchKick {
    std::uint8_t team_id = 0;
    std::uint16_t sequence = 0;
    std::uint8_t robot_id = 0;
    KickKind kind = KickKind::Straight;  // None is refused
    BenchKickMode mode = BenchKickMode::BySpeed;
    float speed_mps = 0.0f;      // used when mode == BySpeed
    float pulse_width_s = 0.0f;  // used when mode == ByPulseWidth
};

struct BenchDribble {
    std::uint8_t team_id = 0;
    std::uint16_t sequence = 0;
    std::uint8_t robot_id = 0;
    float roller_speed_radps = 0.0f;
    float duration_s = 0.0f;
};

struct ParamRead {
    std::uint8_t team_id = 0;
    std::uint16_t sequence = 0;
    std::uint8_t robot_id = 0;
    std::uint16_t parameter_id = 0;
};

struct ParamWrite {
    std::uint8_t team_id = 0;
    std::uint16_t sequence = 0;
    std::uint8_t robot_id = 0;
    std::uint16_t parameter_id = 0;
    float value = 0.0f;
};

enum class ParamStatus : std::uint8_t { Ok = 0, UnknownParameter, ReadOnly, OutOfRange, StorageError };
inline constexpr std::uint8_t kParamStatusCount = 5;

struct ParamValue {
    std::uint8_t team_id = 0;
    std::uint16_t sequence = 0;
    std::uint8_t robot_id = 0;
    std::uint16_t parameter_id = 0;
    ParamStatus status = ParamStatus::Ok;
    float value = 0.0f;
};

// One wheel turned on its own (the others held at zero), to check motor, gear and encoder.
struct BenchWheel {
    std::uint8_t team_id = 0;
    std::uint16_t sequence = 0;
    std::uint8_t robot_id = 0;
    std::uint8_t wheel = 0;  // 0..3
    float speed_radps = 0.0f;
    float duration_s = 0.0f;
};
inline constexpr std::uint8_t kBenchWheelCount = 4;

inline constexpr std::size_t kBenchKickFrameBytes = kHeaderSize + 5 + kCrcSize;
inline constexpr std::size_t kBenchDribbleFrameBytes = kHeaderSize + 5 + kCrcSize;
inline constexpr std::size_t kParamReadFrameBytes = kHeaderSize + 3 + kCrcSize;
inline constexpr std::size_t kParamWriteFrameBytes = kHeaderSize + 7 + kCrcSize;
inline constexpr std::size_t kParamValueFrameBytes = kHeaderSize + 8 + kCrcSize;
inline constexpr std::size_t kBenchWheelFrameBytes = kHeaderSize + 6 + kCrcSize;

[[nodiscard]] EncodeResult encode_bench_kick(const BenchKick& frame, std::span<std::uint8_t> out);
[[nodiscard]] DecodeError decode_bench_kick(std::span<const std::uint8_t> in, BenchKick& frame);
[[nodiscard]] EncodeResult encode_bench_dribble(const BenchDribble& frame, std::span<std::uint8_t> out);
[[nodiscard]] DecodeError decode_bench_dribble(std::span<const std::uint8_t> in, BenchDribble& frame);
[[nodiscard]] EncodeResult encode_param_read(const ParamRead& frame, std::span<std::uint8_t> out);
[[nodiscard]] DecodeError decode_param_read(std::span<const std::uint8_t> in, ParamRead& frame);
[[nodiscard]] EncodeResult encode_param_write(const ParamWrite& frame, std::span<std::uint8_t> out);
[[nodiscard]] DecodeError decode_param_write(std::span<const std::uint8_t> in, ParamWrite& frame);
[[nodiscard]] EncodeResult encode_param_value(const ParamValue& frame, std::span<std::uint8_t> out);
[[nodiscard]] DecodeError decode_param_value(std::span<const std::uint8_t> in, ParamValue& frame);
[[nodiscard]] EncodeResult encode_bench_wheel(const BenchWheel& frame, std::span<std::uint8_t> out);
[[nodiscard]] DecodeError decode_bench_wheel(std::span<const std::uint8_t> in, BenchWheel& frame);

}  // namespace rd::codec
