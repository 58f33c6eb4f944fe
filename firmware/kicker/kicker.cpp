#include "kicker/kicker.hpp"

#include <algorithm>
#include <cmath>

#include "control/timing.hpp"
#include "rd/codec/robot_faults.hpp"

namespace rd::fw {
namespace {

using codec::fault_bit;
using codec::RobotFault;

constexpr std::uint16_t kLatchedFaults = fault_bit(RobotFault::ChargeTimeout) | fault_bit(RobotFault::NoVoltageRise) |
                                         fault_bit(RobotFault::OverVoltage) |
                                         fault_bit(RobotFault::BoosterOverTemperature);

// Non-decreasing pulse over [0, max_speed]: d(pulse)/dv = c1 + 2 c2 v is linear in v,
// so it is enough to check both ends.
bool monotonic(const KickCalibration& c) {
    return c.c1_ms_per_mps >= 0.0f && c.c1_ms_per_mps + 2.0f * c.c2_ms_per_mps2 * c.max_speed_mps >= 0.0f &&
           c.max_speed_mps > 0.0f && std::isfinite(c.c0_ms);
}

}  // namespace

std::uint32_t kick_pulse_us(const KickCalibration& cal, float speed_mps, std::uint32_t min_us, std::uint32_t max_us) {
    const float v = std::clamp(speed_mps, 0.0f, cal.max_speed_mps);
    const float ms = cal.c0_ms + cal.c1_ms_per_mps * v + cal.c2_ms_per_mps2 * v * v;
    const float us = std::clamp(ms * 1000.0f, static_cast<float>(min_us), static_cast<float>(max_us));
    return static_cast<std::uint32_t>(us);
}

bool Kicker::valid(const KickerConfig& config) {
    return config.min_target_V <= config.max_target_V && config.max_target_V < config.over_voltage_V &&
           config.hysteresis_V > 0.0f && config.safe_V < config.min_target_V &&
           config.min_pulse_us <= config.max_pulse_us && monotonic(config.straight) && monotonic(config.chip);
}

bool Kicker::configure(const KickerConfig& config) {
    if (!valid(config)) return false;
    config_ = config;
    status_ = {};
    set_target_voltage(config.target_V);
    io_.booster.set_charge_enable(false);
    return true;
}

bool Kicker::reconfigure(const KickerConfig& config) {
    if (!valid(config) || !(config.target_V >= config.min_target_V && config.target_V <= config.max_target_V)) {
        return false;
    }
    config_ = config;
    set_target_voltage(config.target_V);
    return true;
}

void Kicker::bench_kick_speed(KickKind kind, float speed_mps) {
    if (kind != KickKind::Straight && kind != KickKind::Chip) return;
    now_request_ = {kind, speed_mps, true, false, 0};
}

void Kicker::bench_kick_pulse(KickKind kind, std::uint32_t pulse_us) {
    if (kind != KickKind::Straight && kind != KickKind::Chip) return;
    now_request_ = {kind, 0.0f, true, true, pulse_us};
}

void Kicker::set_target_voltage(float volts) {
    status_.target_V = std::clamp(volts, config_.min_target_V, config_.max_target_V);
}

void Kicker::command(const KickerCommand& command, hal::Micros now_us) {
    charge_enable_ = command.charge_enable;
    discharge_ = command.discharge;
    const auto kind = command.kind;
    if (kind != KickKind::Straight && kind != KickKind::Chip) return;
    if (command.trigger == KickTrigger::Now) {
        now_request_ = {kind, command.speed_mps, false, false, 0};
    } else {
        arm_request_ = {kind, command.speed_mps, false, false, 0};
        const float timeout_us = std::clamp(command.arm_timeout_s, 0.0f, 10.0f) * 1e6f;
        arm_until_us_ = static_cast<hal::Micros>(now_us + static_cast<hal::Micros>(timeout_us));
    }
}

void Kicker::set_link_ok(bool ok) {
    link_ok_ = ok;
    if (!ok) {
        now_request_ = {};
        arm_request_ = {};
    }
}

void Kicker::disarm() {
    arm_request_ = {};
    if (!now_request_.bench) now_request_ = {};
}

KickerConditions Kicker::conditions(hal::Micros now_us, bool ball_sensed, bool pulse_active) const {
    const float v = status_.capacitor_V;
    const bool charge = charge_enable_ && link_ok_;
    const bool discharge_wanted = discharge_ || !link_ok_;
    const bool enough = v >= config_.min_kick_fraction * status_.target_V;
    const bool arm_active = arm_request_.kind != KickKind::None && hal::is_before(now_us, arm_until_us_);
    KickerConditions c = 0;
    const auto set = [&c](KickerCondition k, bool on) {
        if (on) c = static_cast<KickerConditions>(c | condition_bit(k));
    };
    set(KickerCondition::FaultActive, (status_.faults & kLatchedFaults) != 0);
    // Latched faults are cleared by leaving Fault; what must hold to leave is that no
    // fault condition is present now, the host has turned charging off, and the
    // capacitor is safe.
    const bool fault_condition_now = v >= config_.over_voltage_V || temperature_C_ >= config_.max_temperature_C;
    set(KickerCondition::FaultCleared, !fault_condition_now && !charge && v <= config_.safe_V);
    set(KickerCondition::PulseDone, !pulse_active && (pulse_seen_ || kicking_steps_ >= 2));
    set(KickerCondition::DischargeWanted, discharge_wanted);
    set(KickerCondition::Discharged, !discharge_wanted && v <= config_.safe_V);
    set(KickerCondition::CooldownDone, timed_out(now_us, state_since_us_, config_.cooldown_ms));
    set(KickerCondition::KickNow, now_request_.kind != KickKind::None && enough && link_ok_);
    set(KickerCondition::ArmRequested, arm_active && link_ok_);
    set(KickerCondition::BallSensedAndCharged, ball_sensed && enough);
    set(KickerCondition::ArmExpired, !arm_active);
    set(KickerCondition::ChargeEnabled, charge);
    set(KickerCondition::ChargeDisabled, !charge);
    set(KickerCondition::AtTarget, v >= status_.target_V);
    set(KickerCondition::BelowHysteresis, v < status_.target_V - config_.hysteresis_V);
    return c;
}

void Kicker::update_faults(hal::Micros now_us) {
    const float v = status_.capacitor_V;
    auto latch = [this](RobotFault f) { status_.faults = static_cast<std::uint16_t>(status_.faults | fault_bit(f)); };
    if (v >= config_.over_voltage_V) latch(RobotFault::OverVoltage);
    if (temperature_C_ >= config_.max_temperature_C) latch(RobotFault::BoosterOverTemperature);
    if (status_.state == KickerState::Charging && timed_out(now_us, state_since_us_, config_.charge_timeout_ms))
        latch(RobotFault::ChargeTimeout);
    // "No voltage rise": while the booster runs, each window must gain min_rise_V.
    if (!status_.booster_on) {
        rise_window_open_ = false;
    } else if (!rise_window_open_) {
        rise_window_open_ = true;
        rise_window_start_us_ = now_us;
        rise_window_start_V_ = v;
    } else if (timed_out(now_us, rise_window_start_us_, config_.no_rise_window_ms)) {
        if (v - rise_window_start_V_ < config_.min_rise_V) latch(RobotFault::NoVoltageRise);
        rise_window_start_us_ = now_us;
        rise_window_start_V_ = v;
    }
}

void Kicker::enter(KickerState next, hal::Micros now_us) {
    const KickerState previous = status_.state;
    status_.state = next;
    state_since_us_ = now_us;
    if (next == KickerState::Kicking) {
        // An armed kick is consumed by firing; an immediate one by firing too.
        const KickRequest kick = previous == KickerState::Armed ? arm_request_ : now_request_;
        arm_request_ = {};
        now_request_ = {};
        fire(kick);
    }
    if (next == KickerState::Discharging || next == KickerState::Fault) {
        // The first discharge pulse goes out at once.
        last_discharge_us_ = static_cast<hal::Micros>(now_us - config_.discharge_period_ms * 1000u);
    }
    if (next == KickerState::Idle && previous == KickerState::Fault) {
        status_.faults = static_cast<std::uint16_t>(status_.faults & ~kLatchedFaults);
    }
}

void Kicker::fire(const KickRequest& kick) {
    const bool chip = kick.kind == KickKind::Chip;
    const auto width = kick.fixed_pulse ? std::clamp(kick.pulse_us, config_.min_pulse_us, config_.max_pulse_us)
                                        : kick_pulse_us(chip ? config_.chip : config_.straight, kick.speed_mps,
                                                        config_.min_pulse_us, config_.max_pulse_us);
    // The booster is already off (booster_should_charge is false in Kicking) before the
    // pulse starts, because the charge output is written first.
    io_.booster.set_charge_enable(false);
    status_.booster_on = false;
    io_.solenoids.fire(chip ? hal::Solenoid::Chip : hal::Solenoid::Straight, width);
    status_.last_pulse_us = width;
    ++status_.kicks;
    if (kick.bench) ++status_.bench_kicks;
    pulse_seen_ = false;
    kicking_steps_ = 0;
}

void Kicker::discharge_pulse(hal::Micros now_us, bool pulse_active) {
    if (status_.capacitor_V <= config_.safe_V || pulse_active) return;
    if (!timed_out(now_us, last_discharge_us_, config_.discharge_period_ms)) return;
    last_discharge_us_ = now_us;
    io_.solenoids.fire(hal::Solenoid::Straight, config_.discharge_pulse_us);
}

bool Kicker::booster_should_charge(bool pulse_active) const {
    const float v = status_.capacitor_V;
    if (pulse_active || v >= status_.target_V || v >= config_.over_voltage_V) return false;
    if (!charge_enable_ || !link_ok_) return false;
    switch (status_.state) {
        case KickerState::Charging: return true;
        // Armed and Ready hold the voltage with hysteresis: top up only once it sags.
        case KickerState::Armed: return status_.booster_on || v < status_.target_V - config_.hysteresis_V;
        default: return false;
    }
}

void Kicker::step(hal::Micros now_us, bool ball_sensed) {
    status_.capacitor_V = io_.analog.read(hal::AnalogChannel::Capacitor_V);
    temperature_C_ = io_.analog.read(hal::AnalogChannel::BoosterTemperature_C);
    bool pulse_active = io_.solenoids.pulse_active();
    if (status_.state == KickerState::Kicking) {
        ++kicking_steps_;
        pulse_seen_ = pulse_seen_ || pulse_active;
    }

    update_faults(now_us);
    const KickerState next = find_transition(status_.state, conditions(now_us, ball_sensed, pulse_active));
    if (next != status_.state) enter(next, now_us);
    // An immediate request is answered in the step it arrives: fired above, or refused.
    if (now_request_.kind != KickKind::None) {
        ++status_.refused_kicks;
        if (now_request_.bench) ++status_.bench_refused;
        now_request_ = {};
    }
    pulse_active = pulse_active || status_.state == KickerState::Kicking;

    status_.booster_on = booster_should_charge(pulse_active);
    io_.booster.set_charge_enable(status_.booster_on);
    if (status_.state == KickerState::Discharging || status_.state == KickerState::Fault) {
        discharge_pulse(now_us, pulse_active);
    }
}

}  // namespace rd::fw
