#pragma once
// The robot's tunable parameters bound to the robot: each entry of the shared table
// (rd/codec/param_specs.hpp: ids, names, units, ranges, flags, read by host and robot)
// with the RobotConfig field or live reading behind it and the module whose
// reconfigure() checks a written value (param_table.cpp). The radio's ParamRead /
// ParamWrite frames and the stored parameter block (param_block.hpp) both go through
// it, so a parameter added to both tables can be read, written and persisted without
// further code.
#include <cstddef>
#include <cstdint>
#include <span>

#include "config/robot_config.hpp"
#include "rd/codec/param_specs.hpp"

namespace rd::fw {

using codec::kParamTableVersion;
using codec::kPersistedParamCount;
using codec::param_flag;
using codec::ParamFlag;
using codec::ParamFlags;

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
    std::uint32_t firmware_version = 0;  // of the running image
    std::uint8_t board_id = 0;
    float dribbler_speed_radps = 0.0f;
};

// One shared entry (copied in: name, unit, range, flags) and its binding.
struct ParamDef : codec::ParamSpec {
    ParamModule module;
    float (*get)(const RobotConfig& config, const ParamReadings& readings);
    void (*set)(RobotConfig& config, float value);  // nullptr for read-only entries
};

[[nodiscard]] std::span<const ParamDef> param_table();
// The entry with this id, or nullptr.
[[nodiscard]] const ParamDef* find_param(std::uint16_t id);
using codec::param_value_valid;

}  // namespace rd::fw
