#include "params/param_table.hpp"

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

// An entry of the shared table that does not match its binding (missing, read-only, or
// Integer where the field is not an integer or the other way round): the consistency
// check below refuses the table.
constexpr std::uint16_t kBadBinding = 0xFFFF;

// A tunable, persisted RobotConfig field; the shared entry must say Integer exactly for
// integer fields.
template <auto... Members>
constexpr ParamDef field(std::uint16_t id, ParamModule module) {
    constexpr bool integer = std::is_integral_v<FieldType<Members...>>;
    const codec::ParamSpec* spec = codec::find_param_spec(id);
    const bool ok = spec != nullptr && !spec->has(ParamFlag::ReadOnly) && spec->has(ParamFlag::Persisted) &&
                    spec->has(ParamFlag::Integer) == integer;
    codec::ParamSpec copy = ok ? *spec : codec::ParamSpec{kBadBinding, "", "", 0.0f, 1.0f, 0};
    return {copy, module, &get_field<Members...>, &set_field<Members...>};
}

// A read-only value the robot reports.
constexpr ParamDef reading(std::uint16_t id, float (*get)(const RobotConfig&, const ParamReadings&)) {
    const codec::ParamSpec* spec = codec::find_param_spec(id);
    const bool ok = spec != nullptr && spec->has(ParamFlag::ReadOnly);
    codec::ParamSpec copy = ok ? *spec : codec::ParamSpec{kBadBinding, "", "", 0.0f, 1.0f, 0};
    return {copy, ParamModule::None, get, nullptr};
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
    reading(0x0001, [](const RC&, const PR&) { return count(kParamTableVersion); }),
    reading(0x0002, [](const RC&, const PR&) { return count(codec::kProtocolVersion); }),
    reading(0x0003, [](const RC&, const PR& r) { return count(r.uptime_ms) / 1000.0f; }),
    reading(0x0004, [](const RC&, const PR& r) { return count(r.frames_accepted); }),
    reading(0x0005, [](const RC&, const PR& r) { return count(r.frames_bad_crc); }),
    reading(0x0006, [](const RC&, const PR& r) { return count(r.kicks); }),
    reading(0x0007, [](const RC&, const PR& r) { return count(r.kicks_refused); }),
    reading(0x0008, [](const RC&, const PR& r) { return count(r.firmware_version); }),
    reading(0x0009, [](const RC&, const PR& r) { return count(r.board_id); }),
    reading(0x000A, [](const RC&, const PR& r) { return r.dribbler_speed_radps; }),

    // 0x01xx: identity, link, robot.
    field<&RC::link, &LC::team_id>(0x0100, M::Link),
    field<&RC::link, &LC::robot_id>(0x0101, M::Link),
    field<&RC::link, &LC::failsafe_timeout_ms>(0x0102, M::Link),
    field<&RC::telemetry_period_ms>(0x0103, M::Robot),
    field<&RC::battery_low_V>(0x0104, M::Robot),

    // 0x02xx: kicker. The target's range is the booster's (KickerConfig min/max_target_V).
    field<&RC::kicker, &KC::target_V>(0x0200, M::Kicker),
    field<&RC::kicker, &KC::cooldown_ms>(0x0201, M::Kicker),
    field<&RC::kicker, &KC::straight, &Cal::c0_ms>(0x0210, M::Kicker),
    field<&RC::kicker, &KC::straight, &Cal::c1_ms_per_mps>(0x0211, M::Kicker),
    field<&RC::kicker, &KC::straight, &Cal::c2_ms_per_mps2>(0x0212, M::Kicker),
    field<&RC::kicker, &KC::straight, &Cal::max_speed_mps>(0x0213, M::Kicker),
    field<&RC::kicker, &KC::chip, &Cal::c0_ms>(0x0220, M::Kicker),
    field<&RC::kicker, &KC::chip, &Cal::c1_ms_per_mps>(0x0221, M::Kicker),
    field<&RC::kicker, &KC::chip, &Cal::c2_ms_per_mps2>(0x0222, M::Kicker),
    field<&RC::kicker, &KC::chip, &Cal::max_speed_mps>(0x0223, M::Kicker),

    // 0x03xx: motion limits and the wheel loops.
    field<&RC::motion, &MC::max_linear_accel_mps2>(0x0300, M::Motion),
    field<&RC::motion, &MC::max_angular_accel_radps2>(0x0301, M::Motion),
    field<&RC::motion, &MC::brake_decel_mps2>(0x0302, M::Motion),
    field<&RC::motion, &MC::brake_angular_decel_radps2>(0x0303, M::Motion),
    field<&RC::motion, &MC::max_linear_speed_mps>(0x0304, M::Motion),
    field<&RC::motion, &MC::max_angular_speed_radps>(0x0305, M::Motion),
    field<&RC::motion, &MC::wheel_pid, &PidGains::kp>(0x0310, M::Motion),
    field<&RC::motion, &MC::wheel_pid, &PidGains::ki>(0x0311, M::Motion),
    field<&RC::motion, &MC::wheel_pid, &PidGains::kff>(0x0312, M::Motion),

    // 0x04xx: dribbler.
    field<&RC::dribbler, &DC::max_roller_speed_radps>(0x0400, M::Dribbler),
    field<&RC::dribbler, &DC::pid, &PidGains::kp>(0x0401, M::Dribbler),
    field<&RC::dribbler, &DC::pid, &PidGains::ki>(0x0402, M::Dribbler),
    field<&RC::dribbler, &DC::pid, &PidGains::kff>(0x0403, M::Dribbler),

    // 0x05xx: ball sense.
    field<&RC::ballsense, &BC::block_ratio>(0x0500, M::BallSense),
    field<&RC::ballsense, &BC::debounce_samples>(0x0501, M::BallSense),
    field<&RC::ballsense, &BC::dead_signal_counts>(0x0502, M::BallSense),
};

// Every shared entry bound exactly once, each binding matching its entry.
constexpr bool table_is_consistent() {
    if (std::size(kParams) != codec::kParamSpecCount) return false;
    std::size_t persisted = 0;
    for (std::size_t i = 0; i < std::size(kParams); ++i) {
        const ParamDef& p = kParams[i];
        if (p.id == kBadBinding) return false;
        for (std::size_t j = i + 1; j < std::size(kParams); ++j)
            if (kParams[j].id == p.id) return false;  // ids are unique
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
static_assert(table_is_consistent(),
              "parameter table: a shared entry unbound or bound twice, a binding that does not match its entry "
              "(read-only, integer), or a default out of range");

}  // namespace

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

}  // namespace rd::fw
