#include "motion/motion_controller.hpp"

#include <algorithm>
#include <cmath>

namespace rd::fw {
namespace {

constexpr float kTwoPi = 6.2831853f;

float clamp_abs(float v, float limit) { return std::clamp(v, -limit, limit); }

// Moves `current` toward `target` by at most `max_step`.
float approach(float current, float target, float max_step) { return current + clamp_abs(target - current, max_step); }

}  // namespace

bool MotionController::valid(const MotionConfig& config) {
    return config.gear_motor_per_wheel > 0.0f && config.encoder_counts_per_motor_rev > 0.0f && config.period_us != 0 &&
           config.max_linear_accel_mps2 > 0.0f && config.max_angular_accel_radps2 > 0.0f &&
           config.brake_decel_mps2 > 0.0f && config.brake_angular_decel_radps2 > 0.0f &&
           config.max_linear_speed_mps >= 0.0f && config.max_angular_speed_radps >= 0.0f;
}

bool MotionController::configure(const MotionConfig& config) {
    if (!valid(config) || !kinematics_.configure(config.geometry)) return false;
    config_ = config;
    for (auto& pid : pid_) pid.configure(config.wheel_pid);
    status_ = {};
    started_ = false;
    return true;
}

bool MotionController::reconfigure(const MotionConfig& config) {
    if (!valid(config)) return false;
    // The geometry stays the one configure() built the kinematics for: recomputing it
    // (trigonometry and a 3x3 inverse) would cost a tick's budget, and no parameter
    // changes it.
    const OmniGeometry geometry = config_.geometry;
    config_ = config;
    config_.geometry = geometry;
    for (auto& pid : pid_) pid.set_gains(config.wheel_pid);
    const bool braking = status_.braking;
    set_target(status_.target);
    status_.braking = braking;
    return true;
}

void MotionController::set_target(const BodyVelocity& target) {
    status_.braking = false;
    status_.target = {clamp_abs(target.vx_mps, config_.max_linear_speed_mps),
                      clamp_abs(target.vy_mps, config_.max_linear_speed_mps),
                      clamp_abs(target.omega_radps, config_.max_angular_speed_radps)};
}

void MotionController::brake() {
    status_.braking = true;
    status_.target = {};
    wheel_test_ = false;
}

void MotionController::start_wheel_test(std::size_t wheel, float speed_radps) {
    if (wheel >= kWheelCount) return;
    if (!wheel_test_ || wheel != test_wheel_) test_setpoint_radps_ = 0.0f;
    wheel_test_ = true;
    test_wheel_ = wheel;
    test_target_radps_ = speed_radps;
}

void MotionController::limit_acceleration(float dt_s) {
    const float linear = (status_.braking ? config_.brake_decel_mps2 : config_.max_linear_accel_mps2) * dt_s;
    const float angular =
        (status_.braking ? config_.brake_angular_decel_radps2 : config_.max_angular_accel_radps2) * dt_s;
    // The setpoint is a velocity over the floor written in the body's frame: as the body
    // turns, the same motion over the floor reads turned back by as much. Without this a
    // robot driving while it spins fast asks its wheels for more than the acceleration
    // limit gives, and its path curls (1.1 rad off at 6 rad/s and 1 m/s).
    const float turn = -status_.setpoint.omega_radps * dt_s;  // small: at most 0.1 rad a tick
    const float c = 1.0f - 0.5f * turn * turn;
    const float s = turn * (1.0f - turn * turn / 6.0f);
    const float vx = status_.setpoint.vx_mps;
    status_.setpoint.vx_mps = c * vx - s * status_.setpoint.vy_mps;
    status_.setpoint.vy_mps = s * vx + c * status_.setpoint.vy_mps;
    // Limit the linear change as a vector so the direction of travel is kept.
    const float dx = status_.target.vx_mps - status_.setpoint.vx_mps;
    const float dy = status_.target.vy_mps - status_.setpoint.vy_mps;
    // The square root (newlib's, in software: about 300 cycles) only when the limit bites:
    // a turning robot's setpoint moves a little every tick.
    const float norm2 = dx * dx + dy * dy;
    const float scale = norm2 > linear * linear ? linear / std::sqrt(norm2) : 1.0f;
    status_.setpoint.vx_mps += dx * scale;
    status_.setpoint.vy_mps += dy * scale;
    status_.setpoint.omega_radps = approach(status_.setpoint.omega_radps, status_.target.omega_radps, angular);
}

void MotionController::measure(float dt_s) {
    const auto counts = motors_.encoder_counts();
    const float rad_per_count = kTwoPi / config_.encoder_counts_per_motor_rev;
    for (std::size_t i = 0; i < kWheelCount; ++i) {
        const auto delta = counter_delta(counts[i], last_counts_[i]);
        last_counts_[i] = counts[i];
        raw_wheel_radps_[i] = static_cast<float>(delta) * rad_per_count / dt_s / config_.gear_motor_per_wheel;
        status_.wheel_speed_radps[i] +=
            config_.speed_filter_alpha * (raw_wheel_radps_[i] - status_.wheel_speed_radps[i]);
    }
    status_.measured = kinematics_.to_body(status_.wheel_speed_radps);
}

void MotionController::update_stall(std::size_t wheel, hal::Micros now_us) {
    const float want = std::fabs(status_.wheel_setpoint_radps[wheel]);
    const bool stalling = want > 1.0f && std::fabs(status_.wheel_speed_radps[wheel]) < config_.stall_fraction * want;
    const bool stalled = stall_[wheel].update(stalling, now_us, config_.stall_timeout_ms);
    const auto bit = static_cast<std::uint8_t>(1u << wheel);
    // A stalled wheel is released once it is commanded to stand still.
    if (want <= 1.0f) status_.stalled_wheels = static_cast<std::uint8_t>(status_.stalled_wheels & ~bit);
    if (stalled) { status_.stalled_wheels = static_cast<std::uint8_t>(status_.stalled_wheels | bit); }
    status_.wheel_fault = status_.stalled_wheels != 0;
}

void MotionController::step(hal::Micros now_us) {
    const float nominal_dt = static_cast<float>(config_.period_us) * 1e-6f;
    float dt_s = nominal_dt;
    if (!started_) {
        last_counts_ = motors_.encoder_counts();
        started_ = true;
    } else {
        // A late or early tick is measured, but bounded so one glitch cannot explode the loop.
        dt_s = std::clamp(static_cast<float>(hal::elapsed_us(now_us, last_step_us_)) * 1e-6f, 0.5f * nominal_dt,
                          2.0f * nominal_dt);
    }
    last_step_us_ = now_us;
    measure(dt_s);
    limit_acceleration(dt_s);

    auto wheels = kinematics_.to_wheels(status_.setpoint);
    if (wheel_test_) {
        const float step = config_.max_linear_accel_mps2 / config_.geometry.wheel_radius_m * dt_s;
        test_setpoint_radps_ = approach(test_setpoint_radps_, test_target_radps_, step);
        wheels = {};
        wheels[test_wheel_] = test_setpoint_radps_;
    }
    // Scale the whole command so the wheel that needs the most duty gets exactly the
    // limit: every wheel shrinks by the same factor, so the body direction is kept.
    float worst = 0.0f;
    for (std::size_t i = 0; i < kWheelCount; ++i)
        worst = std::max(worst, std::fabs(pid_[i].feed_forward(wheels[i] * config_.gear_motor_per_wheel)));
    const float limit = config_.wheel_pid.output_limit;
    status_.saturated = worst > limit;
    if (status_.saturated) {
        const float s = limit / worst;
        for (auto& w : wheels) w *= s;
        status_.setpoint = {status_.setpoint.vx_mps * s, status_.setpoint.vy_mps * s, status_.setpoint.omega_radps * s};
    }
    status_.wheel_setpoint_radps = wheels;

    // Each loop clamps its own output; if any went over, scale all four raw outputs
    // by the same factor instead, so the ratios between wheels (the direction) stay.
    std::array<float, kWheelCount> duty{};
    float worst_raw = 0.0f;
    for (std::size_t i = 0; i < kWheelCount; ++i) {
        const float g = config_.gear_motor_per_wheel;
        (void)pid_[i].step(wheels[i] * g, raw_wheel_radps_[i] * g, dt_s, !status_.saturated);
        duty[i] = pid_[i].unclamped_output();
        worst_raw = std::max(worst_raw, std::fabs(duty[i]));
    }
    if (worst_raw > limit) {
        status_.saturated = true;
        for (auto& d : duty) d *= limit / worst_raw;
    }
    for (std::size_t i = 0; i < kWheelCount; ++i) update_stall(i, now_us);
    // A wheel that has stalled is not driven further: it would only burn the motor.
    for (std::size_t i = 0; i < kWheelCount; ++i)
        if ((status_.stalled_wheels >> i) & 1u) duty[i] = 0.0f;
    status_.duty = duty;
    motors_.set_duty(duty);
}

}  // namespace rd::fw
