#pragma once
// The robot's tunable parameters: the one table that lists them (param_table.cpp).
// The radio's ParamRead / ParamWrite frames and the stored parameter block
// (param_block.hpp) both go through it, so a parameter added here can be read,
// written and persisted without further code.
//
// Ids are stable: an id names one parameter for ever. A parameter that is removed
// leaves its id unused, and an id is never given to another parameter, because
// stored blocks and host tools refer to parameters by id (a block written by a newer
// firmware is read by an older one, which skips the ids it does not know). Ids are
// grouped by module (0x00xx read-only values, 0x01xx identity and link, 0x02xx
// kicker, 0x03xx motion, 0x04xx dribbler, 0x05xx ball sense). Adding or removing an
// entry bumps kParamTableVersion.
//
// Values travel and are stored as float (IEEE 754 binary32). Integer fields carry
// the Integer flag: a value that is not a whole number is out of range for them.
#include <cstddef>
#include <cstdint>
#include <span>

#include "app/robot_config.hpp"

namespace rd::fw {

inline constexpr std::uint16_t kParamTableVersion = 1;
// Entries with the Persisted flag (checked against the table at compile time).
inline constexpr std::size_t kPersistedParamCount = 31;

enum class ParamFlag : std::uint8_t {
    ReadOnly = 0,  // a value the robot reports; writes are refused
    Persisted,     // kept in the stored parameter block
    Integer,       // only whole numbers (the field is an integer)
    Count
};
using ParamFlags = std::uint8_t;  // bit per ParamFlag
static_assert(static_cast<unsigned>(ParamFlag::Count) <= 8);

[[nodiscard]] constexpr ParamFlags param_flag(ParamFlag flag) {
    return static_cast<ParamFlags>(1u << static_cast<unsigned>(flag));
}
[[nodiscard]] const char* to_string(ParamFlag flag);

// The module whose reconfigure() checks and applies a written value.
enum class ParamModule : std::uint8_t { None = 0, Robot, Link, Motion, Dribbler, BallSense, Kicker, Count };
[[nodiscard]] const char* to_string(ParamModule module);

// Live values behind the read-only parameters, gathered by the robot when one is read.
struct ParamReadings {
    std::uint32_t uptime_ms = 0;
    std::uint32_t frames_accepted = 0;
    std::uint32_t frames_bad_crc = 0;
    std::uint32_t kicks = 0;
    std::uint32_t kicks_refused = 0;
};

struct ParamDef {
    std::uint16_t id;
    const char* name;  // dotted, lower case: "kicker.target"
    const char* unit;  // SI, "" for a pure number
    float min;         // inclusive range a write must lie in
    float max;
    ParamFlags flags;
    ParamModule module;
    float (*get)(const RobotConfig& config, const ParamReadings& readings);
    void (*set)(RobotConfig& config, float value);  // nullptr for read-only entries

    [[nodiscard]] constexpr bool has(ParamFlag flag) const { return (flags & param_flag(flag)) != 0; }
};

[[nodiscard]] std::span<const ParamDef> param_table();
// The entry with this id, or nullptr.
[[nodiscard]] const ParamDef* find_param(std::uint16_t id);
// True when `value` may be written to `def`'s field: finite, within [min, max], and a
// whole number for Integer entries. (The module may still refuse it.)
[[nodiscard]] bool param_value_valid(const ParamDef& def, float value);

}  // namespace rd::fw
