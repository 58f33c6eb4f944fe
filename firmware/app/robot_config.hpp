#pragma once
// Everything the robot is configured with: one struct per module, and the robot's own
// settings. Tunable fields are listed, with ids and ranges, in params/param_table.
#include <cstdint>

#include "ballsense/ball_sense.hpp"
#include "dribbler/dribbler.hpp"
#include "kicker/kicker.hpp"
#include "link/link.hpp"
#include "motion/motion_controller.hpp"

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
