#include "dribbler/dribbler.hpp"

#include <algorithm>
#include <cmath>

namespace rd::fw {

bool Dribbler::valid(const DribblerConfig& config) {
    return config.gear_motor_per_roller > 0.0f && config.encoder_counts_per_motor_rev > 0.0f &&
           config.max_roller_speed_radps >= 0.0f && config.period_us != 0;
}

bool Dribbler::configure(const DribblerConfig& config) {
    if (!valid(config)) return false;
    config_ = config;
    pid_.configure(config.pid);
    status_ = {};
    started_ = false;
    return true;
}

bool Dribbler::reconfigure(const DribblerConfig& config) {
    if (!valid(config)) return false;
    config_ = config;
    pid_.set_gains(config.pid);
    status_.target_radps =
        std::clamp(status_.target_radps, -config_.max_roller_speed_radps, config_.max_roller_speed_radps);
    return true;
}

void Dribbler::set_target(float roller_radps) {
    status_.target_radps = std::clamp(roller_radps, -config_.max_roller_speed_radps, config_.max_roller_speed_radps);
    if (status_.target_radps == 0.0f) status_.fault = false;  // commanded off: release a stall
}

void Dribbler::step(hal::Micros now_us) {
    const float nominal_dt = static_cast<float>(config_.period_us) * 1e-6f;
    float dt_s = nominal_dt;
    const std::uint16_t count = motor_.encoder_count();
    if (started_) {
        dt_s = std::clamp(static_cast<float>(hal::elapsed_us(now_us, last_step_us_)) * 1e-6f, 0.5f * nominal_dt,
                          2.0f * nominal_dt);
    } else {
        last_count_ = count;
        started_ = true;
    }
    last_step_us_ = now_us;
    const float motor_radps = static_cast<float>(counter_delta(count, last_count_)) * 6.2831853f /
                              config_.encoder_counts_per_motor_rev / dt_s;
    last_count_ = count;
    status_.speed_radps = motor_radps / config_.gear_motor_per_roller;

    const float g = config_.gear_motor_per_roller;
    float duty = status_.target_radps == 0.0f ? 0.0f : pid_.step(status_.target_radps * g, motor_radps, dt_s);
    if (status_.target_radps == 0.0f) pid_.reset();  // coast to a stop, no integral left over

    const float want = std::fabs(status_.target_radps);
    const bool stalling = want > 1.0f && std::fabs(status_.speed_radps) < 0.1f * want;
    if (stall_.update(stalling, now_us, config_.stall_timeout_ms)) status_.fault = true;
    if (status_.fault) duty = 0.0f;

    status_.duty = duty;
    motor_.set_duty(duty);
}

}  // namespace rd::fw
