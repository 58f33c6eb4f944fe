#include "params/param_table.hpp"

#include <cmath>
#include <iterator>
#include <type_traits>
#include <utility>

#include "rd/codec/frame_header.hpp"

namespace rd::fw {
namespace {

// One RobotConfig field, named by its path of member pointers
// (&RobotConfig::kicker, &KickerConfig::target_V), read and written as float.
// (config.*....*Members) is a fold over .*: config.*m1.*m2... is the field itself.
template <auto... Members>
using FieldType = std::remove_cvref_t<decltype((std::declval<RobotConfig&>().*....*Members))>;

template <auto... Members>
constexpr float get_field(const RobotConfig& config, const ParamReadings&) {
    return static_cast<float>((config.*....*Members));
}

// Only called with values param_value_valid() accepted, so the conversion of an
// Integer entry is exact.
template <auto... Members>
constexpr void set_field(RobotConfig& config, float value) {
    (config.*....*Members) = static_cast<FieldType<Members...>>(value);
}

// A tunable, persisted RobotConfig field; integer fields get the Integer flag.
template <auto... Members>
constexpr ParamDef field(std::uint16_t id, const char* name, const char* unit, float min, float max,
                         ParamModule module) {
    constexpr bool integer = std::is_integral_v<FieldType<Members...>>;
    const auto flags =
        static_cast<ParamFlags>(param_flag(ParamFlag::Persisted) | (integer ? param_flag(ParamFlag::Integer) : 0u));
    return {id, name, unit, min, max, flags, module, &get_field<Members...>, &set_field<Members...>};
}

// A read-only value the robot reports.
constexpr ParamDef reading(std::uint16_t id, const char* name, const char* unit,
                           float (*get)(const RobotConfig&, const ParamReadings&)) {
    return {id, name, unit, 0.0f, 4294967296.0f, param_flag(ParamFlag::ReadOnly), ParamModule::None, get, nullptr};
}

constexpr float count(std::uint32_t n) { return static_cast<float>(n); }

using RC = RobotConfig;
using KC = KickerConfig;
using Cal = KickCalibration;
using MC = MotionConfig;
using DC = DribblerConfig;
using BC = BallSenseConfig;
using LC = LinkConfig;
using M = ParamModule;
using PR = ParamReadings;

// A plain array, not a deduced std::array: GCC 12 places `constexpr std::array k{...}`
// (class template argument deduction) in .data, which on the robot costs RAM and a
// copy at start-up; this one stays in flash (.rodata).
constexpr ParamDef kParams[] = {
    // 0x00xx: read-only values.
    reading(0x0001, "param.table_version", "", [](const RC&, const PR&) { return count(kParamTableVersion); }),
    reading(0x0002, "link.protocol_version", "", [](const RC&, const PR&) { return count(codec::kProtocolVersion); }),
    reading(0x0003, "uptime", "s", [](const RC&, const PR& r) { return count(r.uptime_ms) / 1000.0f; }),
    reading(0x0004, "link.accepted", "frames", [](const RC&, const PR& r) { return count(r.frames_accepted); }),
    reading(0x0005, "link.bad_crc", "frames", [](const RC&, const PR& r) { return count(r.frames_bad_crc); }),
    reading(0x0006, "kicker.kicks", "kicks", [](const RC&, const PR& r) { return count(r.kicks); }),
    reading(0x0007, "kicker.refused", "kicks", [](const RC&, const PR& r) { return count(r.kicks_refused); }),

    // 0x01xx: identity, link, robot.
    field<&RC::link, &LC::team_id>(0x0100, "team_id", "", 0.0f, 255.0f, M::Link),
    field<&RC::link, &LC::robot_id>(0x0101, "robot_id", "", 0.0f, 15.0f, M::Link),
    field<&RC::link, &LC::failsafe_timeout_ms>(0x0102, "link.failsafe_timeout", "ms", 50.0f, 1000.0f, M::Link),
    field<&RC::telemetry_period_ms>(0x0103, "telemetry.period", "ms", 10.0f, 1000.0f, M::Robot),
    field<&RC::battery_low_V>(0x0104, "battery.low", "V", 10.0f, 17.0f, M::Robot),

    // 0x02xx: kicker. The target's range is the booster's (KickerConfig min/max_target_V).
    field<&RC::kicker, &KC::target_V>(0x0200, "kicker.target", "V", 150.0f, 200.0f, M::Kicker),
    field<&RC::kicker, &KC::cooldown_ms>(0x0201, "kicker.cooldown", "ms", 20.0f, 2000.0f, M::Kicker),
    field<&RC::kicker, &KC::straight, &Cal::c0_ms>(0x0210, "kick.straight.c0", "ms", -5.0f, 10.0f, M::Kicker),
    field<&RC::kicker, &KC::straight, &Cal::c1_ms_per_mps>(0x0211, "kick.straight.c1", "ms/(m/s)", -2.0f, 5.0f,
                                                           M::Kicker),
    field<&RC::kicker, &KC::straight, &Cal::c2_ms_per_mps2>(0x0212, "kick.straight.c2", "ms/(m/s)^2", -1.0f, 1.0f,
                                                            M::Kicker),
    field<&RC::kicker, &KC::straight, &Cal::max_speed_mps>(0x0213, "kick.straight.max_speed", "m/s", 0.5f, 15.0f,
                                                           M::Kicker),
    field<&RC::kicker, &KC::chip, &Cal::c0_ms>(0x0220, "kick.chip.c0", "ms", -5.0f, 10.0f, M::Kicker),
    field<&RC::kicker, &KC::chip, &Cal::c1_ms_per_mps>(0x0221, "kick.chip.c1", "ms/(m/s)", -2.0f, 5.0f, M::Kicker),
    field<&RC::kicker, &KC::chip, &Cal::c2_ms_per_mps2>(0x0222, "kick.chip.c2", "ms/(m/s)^2", -1.0f, 1.0f, M::Kicker),
    field<&RC::kicker, &KC::chip, &Cal::max_speed_mps>(0x0223, "kick.chip.max_speed", "m/s", 0.5f, 15.0f, M::Kicker),

    // 0x03xx: motion limits and the wheel loops.
    field<&RC::motion, &MC::max_linear_accel_mps2>(0x0300, "motion.max_accel", "m/s^2", 0.5f, 20.0f, M::Motion),
    field<&RC::motion, &MC::max_angular_accel_radps2>(0x0301, "motion.max_angular_accel", "rad/s^2", 5.0f, 300.0f,
                                                      M::Motion),
    field<&RC::motion, &MC::brake_decel_mps2>(0x0302, "motion.brake_decel", "m/s^2", 1.0f, 20.0f, M::Motion),
    field<&RC::motion, &MC::brake_angular_decel_radps2>(0x0303, "motion.brake_angular_decel", "rad/s^2", 5.0f, 300.0f,
                                                        M::Motion),
    field<&RC::motion, &MC::max_linear_speed_mps>(0x0304, "motion.max_speed", "m/s", 0.5f, 6.0f, M::Motion),
    field<&RC::motion, &MC::max_angular_speed_radps>(0x0305, "motion.max_angular_speed", "rad/s", 1.0f, 50.0f,
                                                     M::Motion),
    field<&RC::motion, &MC::wheel_pid, &PidGains::kp>(0x0310, "wheel.kp", "1/(rad/s)", 0.0f, 0.02f, M::Motion),
    field<&RC::motion, &MC::wheel_pid, &PidGains::ki>(0x0311, "wheel.ki", "1/rad", 0.0f, 1.0f, M::Motion),
    field<&RC::motion, &MC::wheel_pid, &PidGains::kff>(0x0312, "wheel.kff", "1/(rad/s)", 0.0f, 0.01f, M::Motion),

    // 0x04xx: dribbler.
    field<&RC::dribbler, &DC::max_roller_speed_radps>(0x0400, "dribbler.max_speed", "rad/s", 10.0f, 800.0f,
                                                      M::Dribbler),
    field<&RC::dribbler, &DC::pid, &PidGains::kp>(0x0401, "dribbler.kp", "1/(rad/s)", 0.0f, 0.01f, M::Dribbler),
    field<&RC::dribbler, &DC::pid, &PidGains::ki>(0x0402, "dribbler.ki", "1/rad", 0.0f, 0.5f, M::Dribbler),
    field<&RC::dribbler, &DC::pid, &PidGains::kff>(0x0403, "dribbler.kff", "1/(rad/s)", 0.0f, 0.01f, M::Dribbler),

    // 0x05xx: ball sense.
    field<&RC::ballsense, &BC::block_ratio>(0x0500, "ballsense.block_ratio", "", 0.05f, 0.95f, M::BallSense),
    field<&RC::ballsense, &BC::debounce_samples>(0x0501, "ballsense.debounce", "samples", 1.0f, 20.0f, M::BallSense),
    field<&RC::ballsense, &BC::dead_signal_counts>(0x0502, "ballsense.dead_signal", "counts", 1.0f, 1000.0f,
                                                   M::BallSense),
};

constexpr bool table_is_consistent() {
    std::size_t persisted = 0;
    for (std::size_t i = 0; i < std::size(kParams); ++i) {
        const ParamDef& p = kParams[i];
        for (std::size_t j = i + 1; j < std::size(kParams); ++j)
            if (kParams[j].id == p.id) return false;  // ids are unique
        if (!(p.min < p.max)) return false;
        const bool read_only = p.has(ParamFlag::ReadOnly);
        if (read_only != (p.set == nullptr) || (read_only && p.has(ParamFlag::Persisted))) return false;
        if (read_only != (p.module == ParamModule::None)) return false;
        if (p.has(ParamFlag::Persisted)) ++persisted;
        // Defaults lie within the range.
        const float v = p.get(RobotConfig{}, ParamReadings{});
        if (!read_only && !(v >= p.min && v <= p.max)) return false;
    }
    return persisted == kPersistedParamCount;
}
static_assert(table_is_consistent(), "parameter table: duplicate id, bad range, default out of range or wrong count");

}  // namespace

const char* to_string(ParamFlag flag) {
    switch (flag) {
        case ParamFlag::ReadOnly: return "read-only";
        case ParamFlag::Persisted: return "persisted";
        case ParamFlag::Integer: return "integer";
        case ParamFlag::Count: break;
    }
    return "?";
}

const char* to_string(ParamModule module) {
    switch (module) {
        case ParamModule::None: return "none";
        case ParamModule::Robot: return "robot";
        case ParamModule::Link: return "link";
        case ParamModule::Motion: return "motion";
        case ParamModule::Dribbler: return "dribbler";
        case ParamModule::BallSense: return "ballsense";
        case ParamModule::Kicker: return "kicker";
        case ParamModule::Count: break;
    }
    return "?";
}

std::span<const ParamDef> param_table() { return kParams; }

const ParamDef* find_param(std::uint16_t id) {
    for (const ParamDef& p : kParams)
        if (p.id == id) return &p;
    return nullptr;
}

bool param_value_valid(const ParamDef& def, float value) {
    if (!std::isfinite(value) || !(value >= def.min && value <= def.max)) return false;
    // Within the range every Integer field's values fit an int32 exactly.
    if (def.has(ParamFlag::Integer) && static_cast<float>(static_cast<std::int32_t>(value)) != value) return false;
    return true;
}

}  // namespace rd::fw
