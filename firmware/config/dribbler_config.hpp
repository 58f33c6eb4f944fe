#pragma once
// The dribbler's configuration (dribbler/dribbler.hpp).
#include <cstdint>

#include "control/pi_controller.hpp"

namespace rd::fw {

struct DribblerConfig {
    float gear_motor_per_roller = 5.4f;
    float roller_radius_m = 0.010f;  // 20 mm roller
    float encoder_counts_per_motor_rev = 512.0f;
    float max_roller_speed_radps = 775.0f;
    PidGains pid{0.0002f, 0.005f, 0.0f, 1.0f / 4200.0f, 0.3f, 1.0f};  // EC16 ≈ 4200 rad/s at full duty
    std::uint32_t period_us = 1000;
    std::uint32_t stall_timeout_ms = 500;  // under 10 % of the setpoint this long: fault
};

}  // namespace rd::fw
