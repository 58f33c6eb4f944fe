#pragma once
// Everything the robot is configured with: one struct per module, and the robot's own
// settings. Tunable fields are listed, with ids and ranges, in params/param_table.
// config/ includes no module: the modules, params/ and app/ include it, so the
// dependency runs one way.
#include <cstdint>

#include "config/ball_sense_config.hpp"
#include "config/dribbler_config.hpp"
#include "config/kicker_config.hpp"
#include "config/link_config.hpp"
#include "config/motion_config.hpp"

namespace rd::fw {

struct RobotConfig {
    MotionConfig motion{};
    DribblerConfig dribbler{};
    BallSenseConfig ballsense{};
    KickerConfig kicker{};
    LinkConfig link{};
    std::uint32_t tick_us = 1000;
    std::uint32_t telemetry_period_ms = 100;
    float battery_low_V = 13.6f;  // 4S LiPo at 3.4 V per cell
};

}  // namespace rd::fw
