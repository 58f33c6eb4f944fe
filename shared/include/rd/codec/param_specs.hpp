#pragma once
// The robot's tunable parameters as both sides see them: id, name, unit, range and
// flags, in one table that the firmware (params/param_table.cpp binds each entry to its
// RobotConfig field or live reading) and the host (rd bench param) read.
//
// Ids are stable: an id names one parameter for ever. A parameter that is removed
// leaves its id unused, and an id is never given to another parameter, because stored
// blocks and host tools refer to parameters by id (a block written by a newer firmware
// is read by an older one, which skips the ids it does not know). Ids are grouped by
// module (0x00xx read-only values, 0x01xx identity and link, 0x02xx kicker, 0x03xx
// motion, 0x04xx dribbler, 0x05xx ball sense). Adding or removing an entry bumps
// kParamTableVersion.
//
// Values travel (ParamRead / ParamWrite, bench_frames.hpp) and are stored as float
// (IEEE 754 binary32). Integer entries take whole numbers only. The ranges are the
// limits a write must lie in; the owning firmware module may still refuse a value that
// does not fit the rest of its configuration.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace rd::codec {

inline constexpr std::uint16_t kParamTableVersion = 2;

enum class ParamFlag : std::uint8_t {
    ReadOnly = 0,  // a value the robot reports; writes are refused
    Persisted,     // kept in the robot's stored parameter block
    Integer,       // only whole numbers (the field is an integer)
    Count
};
using ParamFlags = std::uint8_t;  // bit per ParamFlag
static_assert(static_cast<unsigned>(ParamFlag::Count) <= 8);

[[nodiscard]] constexpr ParamFlags param_flag(ParamFlag flag) {
    return static_cast<ParamFlags>(1u << static_cast<unsigned>(flag));
}
[[nodiscard]] const char* to_string(ParamFlag flag);

struct ParamSpec {
    std::uint16_t id;
    const char* name;  // dotted, lower case: "kicker.target"
    const char* unit;  // SI, "" for a pure number
    float min;         // inclusive range a write must lie in
    float max;
    ParamFlags flags;

    [[nodiscard]] constexpr bool has(ParamFlag flag) const { return (flags & param_flag(flag)) != 0; }
};

namespace param_spec_detail {
inline constexpr ParamFlags kReading = param_flag(ParamFlag::ReadOnly);
inline constexpr ParamFlags kReal = param_flag(ParamFlag::Persisted);
inline constexpr ParamFlags kWhole = param_flag(ParamFlag::Persisted) | param_flag(ParamFlag::Integer);
inline constexpr float kCountMax = 4294967296.0f;  // read-only counters: any u32
}  // namespace param_spec_detail

// A plain array, not a deduced std::array: GCC 12 places `constexpr std::array k{...}`
// (class template argument deduction) in .data, which on the robot costs RAM.
inline constexpr ParamSpec kParamSpecs[] = {
    // 0x00xx: read-only values.
    {0x0001, "param.table_version", "", 0.0f, 65535.0f, param_spec_detail::kReading},
    {0x0002, "link.protocol_version", "", 0.0f, 255.0f, param_spec_detail::kReading},
    {0x0003, "uptime", "s", 0.0f, param_spec_detail::kCountMax, param_spec_detail::kReading},
    {0x0004, "link.accepted", "frames", 0.0f, param_spec_detail::kCountMax, param_spec_detail::kReading},
    {0x0005, "link.bad_crc", "frames", 0.0f, param_spec_detail::kCountMax, param_spec_detail::kReading},
    {0x0006, "kicker.kicks", "kicks", 0.0f, param_spec_detail::kCountMax, param_spec_detail::kReading},
    {0x0007, "kicker.refused", "kicks", 0.0f, param_spec_detail::kCountMax, param_spec_detail::kReading},
    // The running image (firmware_image.hpp): version as major << 16 | minor << 8 | patch.
    {0x0008, "firmware.version", "", 0.0f, 16777215.0f, param_spec_detail::kReading},
    {0x0009, "firmware.board", "", 0.0f, 255.0f, param_spec_detail::kReading},
    {0x000A, "dribbler.speed", "rad/s", -1000.0f, 1000.0f, param_spec_detail::kReading},  // the roller, measured

    // 0x01xx: identity, link, robot.
    {0x0100, "team_id", "", 0.0f, 255.0f, param_spec_detail::kWhole},
    {0x0101, "robot_id", "", 0.0f, 15.0f, param_spec_detail::kWhole},
    {0x0102, "link.failsafe_timeout", "ms", 50.0f, 1000.0f, param_spec_detail::kWhole},
    {0x0103, "telemetry.period", "ms", 10.0f, 1000.0f, param_spec_detail::kWhole},
    {0x0104, "battery.low", "V", 10.0f, 17.0f, param_spec_detail::kReal},

    // 0x02xx: kicker. The target's range is the booster's.
    {0x0200, "kicker.target", "V", 150.0f, 200.0f, param_spec_detail::kReal},
    {0x0201, "kicker.cooldown", "ms", 20.0f, 2000.0f, param_spec_detail::kWhole},
    {0x0210, "kick.straight.c0", "ms", -5.0f, 10.0f, param_spec_detail::kReal},
    {0x0211, "kick.straight.c1", "ms/(m/s)", -2.0f, 5.0f, param_spec_detail::kReal},
    {0x0212, "kick.straight.c2", "ms/(m/s)^2", -1.0f, 1.0f, param_spec_detail::kReal},
    {0x0213, "kick.straight.max_speed", "m/s", 0.5f, 15.0f, param_spec_detail::kReal},
    {0x0220, "kick.chip.c0", "ms", -5.0f, 10.0f, param_spec_detail::kReal},
    {0x0221, "kick.chip.c1", "ms/(m/s)", -2.0f, 5.0f, param_spec_detail::kReal},
    {0x0222, "kick.chip.c2", "ms/(m/s)^2", -1.0f, 1.0f, param_spec_detail::kReal},
    {0x0223, "kick.chip.max_speed", "m/s", 0.5f, 15.0f, param_spec_detail::kReal},

    // 0x03xx: motion limits and the wheel loops.
    {0x0300, "motion.max_accel", "m/s^2", 0.5f, 20.0f, param_spec_detail::kReal},
    {0x0301, "motion.max_angular_accel", "rad/s^2", 5.0f, 300.0f, param_spec_detail::kReal},
    {0x0302, "motion.brake_decel", "m/s^2", 1.0f, 20.0f, param_spec_detail::kReal},
    {0x0303, "motion.brake_angular_decel", "rad/s^2", 5.0f, 300.0f, param_spec_detail::kReal},
    {0x0304, "motion.max_speed", "m/s", 0.5f, 6.0f, param_spec_detail::kReal},
    {0x0305, "motion.max_angular_speed", "rad/s", 1.0f, 50.0f, param_spec_detail::kReal},
    {0x0310, "wheel.kp", "1/(rad/s)", 0.0f, 0.02f, param_spec_detail::kReal},
    {0x0311, "wheel.ki", "1/rad", 0.0f, 1.0f, param_spec_detail::kReal},
    {0x0312, "wheel.kff", "1/(rad/s)", 0.0f, 0.01f, param_spec_detail::kReal},

    // 0x04xx: dribbler.
    {0x0400, "dribbler.max_speed", "rad/s", 10.0f, 800.0f, param_spec_detail::kReal},
    {0x0401, "dribbler.kp", "1/(rad/s)", 0.0f, 0.01f, param_spec_detail::kReal},
    {0x0402, "dribbler.ki", "1/rad", 0.0f, 0.5f, param_spec_detail::kReal},
    {0x0403, "dribbler.kff", "1/(rad/s)", 0.0f, 0.01f, param_spec_detail::kReal},

    // 0x05xx: ball sense.
    {0x0500, "ballsense.block_ratio", "", 0.05f, 0.95f, param_spec_detail::kReal},
    {0x0501, "ballsense.debounce", "samples", 1.0f, 20.0f, param_spec_detail::kWhole},
    {0x0502, "ballsense.dead_signal", "counts", 1.0f, 1000.0f, param_spec_detail::kWhole},
};

inline constexpr std::size_t kParamSpecCount = sizeof kParamSpecs / sizeof kParamSpecs[0];

[[nodiscard]] constexpr std::size_t count_params(ParamFlag flag) {
    std::size_t n = 0;
    for (const ParamSpec& p : kParamSpecs) n += p.has(flag) ? 1u : 0u;
    return n;
}
// Entries kept in the stored parameter block.
inline constexpr std::size_t kPersistedParamCount = count_params(ParamFlag::Persisted);

// The entry with this id, or nullptr.
[[nodiscard]] constexpr const ParamSpec* find_param_spec(std::uint16_t id) {
    for (const ParamSpec& p : kParamSpecs)
        if (p.id == id) return &p;
    return nullptr;
}
[[nodiscard]] constexpr const ParamSpec* find_param_spec(std::string_view name) {
    for (const ParamSpec& p : kParamSpecs)
        if (name == p.name) return &p;
    return nullptr;
}
[[nodiscard]] constexpr std::span<const ParamSpec> param_specs() { return kParamSpecs; }

// True when `value` may be written to the entry: finite, within [min, max], and a whole
// number for Integer entries. (A read-only entry refuses any write; this does not check that.)
[[nodiscard]] inline bool param_value_valid(const ParamSpec& spec, float value) {
    if (!std::isfinite(value) || !(value >= spec.min && value <= spec.max)) return false;
    // Within the range every Integer entry's values fit an int32 exactly.
    if (spec.has(ParamFlag::Integer) && static_cast<float>(static_cast<std::int32_t>(value)) != value) return false;
    return true;
}

namespace param_spec_detail {
constexpr bool table_is_consistent() {
    for (std::size_t i = 0; i < kParamSpecCount; ++i) {
        const ParamSpec& p = kParamSpecs[i];
        for (std::size_t j = i + 1; j < kParamSpecCount; ++j) {
            if (kParamSpecs[j].id == p.id || std::string_view(kParamSpecs[j].name) == p.name) return false;
        }
        if (!(p.min < p.max)) return false;
        if (p.has(ParamFlag::ReadOnly) && p.has(ParamFlag::Persisted)) return false;
    }
    return true;
}
static_assert(table_is_consistent(), "parameter specs: duplicate id or name, bad range, or a persisted reading");
}  // namespace param_spec_detail

}  // namespace rd::codec
