#pragma once
// The motion controller's configuration (motion/motion_controller.hpp).
#include <cstdint>

#include "config/omni_geometry.hpp"
#include "control/pi_controller.hpp"

namespace rd::fw {

struct MotionConfig {
    OmniGeometry geometry{};
    float gear_motor_per_wheel = 64.0f / 21.0f;  // gear 21:64 motor:wheel
    float encoder_counts_per_motor_rev = 2048.0f;
    // kff: EC45 flat ≈ 560 rad/s at full duty. kp and ki were tuned on the loaded motor
    // (the robot model's R J / k² of about 0.13 s, tests/boards/sim/robot_loops_test.cpp):
    // gains tuned on a light 20 ms plant let the wheels lag the 3 m/s² ramp, wind up, and
    // carry the robot 20 % past a 1.2 m/s command for 0.3 s.
    PidGains wheel_pid{0.015f, 0.4f, 0.0f, 1.0f / 560.0f, 0.3f, 1.0f};
    float max_linear_accel_mps2 = 3.0f;
    float max_angular_accel_radps2 = 30.0f;
    float brake_decel_mps2 = 4.0f;  // failsafe stop: bounded deceleration
    float brake_angular_decel_radps2 = 40.0f;
    float max_linear_speed_mps = 4.0f;
    float max_angular_speed_radps = 20.0f;
    std::uint32_t period_us = 1000;
    // One encoder count per tick is about 1 rad/s of motor speed: the loop uses the raw
    // per-tick speed (no lag), status and stall detection a low-passed one (τ ≈ 20 ms).
    float speed_filter_alpha = 0.05f;
    // A wheel is faulty when it turns at under stall_fraction of its setpoint for
    // longer than this (a healthy wheel lags its setpoint by tens of milliseconds).
    std::uint32_t stall_timeout_ms = 500;
    float stall_fraction = 0.1f;
};

}  // namespace rd::fw
