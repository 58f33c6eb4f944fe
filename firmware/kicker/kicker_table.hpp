#pragma once
// The kicker's state machine as data: a table of (from-states, condition, to-state)
// rows, searched in order by a pure find_transition(). The first row whose from-set
// contains the state and whose condition holds wins, so the order is the priority:
// faults first, then a pulse finishing, then discharge, then kicks, then charging.
#include <array>
#include <cstdint>

namespace rd::fw {

// The kicker's own states (the robot maps them to the telemetry's, app/wire_types.hpp).
enum class KickerState : std::uint8_t {
    Idle = 0,  // not charging
    Charging,
    Ready,    // at target voltage, holding with hysteresis
    Armed,    // waiting for the ball to fire
    Kicking,  // solenoid pulse in progress
    Cooldown,
    Discharging,
    Fault,
};
inline constexpr std::uint8_t kKickerStateCount = 8;

// Facts about one step, computed from inputs and configuration (see Kicker::conditions).
enum class KickerCondition : std::uint8_t {
    FaultActive = 0,  // a booster fault is latched
    FaultCleared,     // no fault condition holds now, charging is off and the capacitor is safe
    PulseDone,        // the solenoid pulse has ended
    DischargeWanted,  // discharge commanded, or the link is lost
    Discharged,       // discharge no longer wanted and the capacitor is at a safe voltage
    CooldownDone,
    KickNow,               // an immediate kick is requested and the voltage is high enough
    ArmRequested,          // a kick-when-ball-sensed request is active
    BallSensedAndCharged,  // ball in the mouth and the voltage is high enough
    ArmExpired,
    ChargeEnabled,
    ChargeDisabled,
    AtTarget,         // capacitor at or above the target voltage
    BelowHysteresis,  // capacitor below target - hysteresis
    Count
};

using KickerConditions = std::uint16_t;  // bit per KickerCondition
static_assert(static_cast<unsigned>(KickerCondition::Count) <= 16);

[[nodiscard]] constexpr KickerConditions condition_bit(KickerCondition c) {
    return static_cast<KickerConditions>(1u << static_cast<unsigned>(c));
}

using KickerStateSet = std::uint8_t;  // bit per KickerState
static_assert(kKickerStateCount <= 8);

[[nodiscard]] constexpr KickerStateSet state_bit(KickerState s) {
    return static_cast<KickerStateSet>(1u << static_cast<unsigned>(s));
}

struct KickerTransition {
    KickerStateSet from;
    KickerCondition when;
    KickerState to;
};

namespace kicker_states {
inline constexpr KickerStateSet kIdle = state_bit(KickerState::Idle);
inline constexpr KickerStateSet kCharging = state_bit(KickerState::Charging);
inline constexpr KickerStateSet kReady = state_bit(KickerState::Ready);
inline constexpr KickerStateSet kArmed = state_bit(KickerState::Armed);
inline constexpr KickerStateSet kKicking = state_bit(KickerState::Kicking);
inline constexpr KickerStateSet kCooldown = state_bit(KickerState::Cooldown);
inline constexpr KickerStateSet kDischarging = state_bit(KickerState::Discharging);
inline constexpr KickerStateSet kFault = state_bit(KickerState::Fault);
inline constexpr KickerStateSet kCanKick = kIdle | kCharging | kReady;
inline constexpr KickerStateSet kNotFault = static_cast<KickerStateSet>(~kFault);
}  // namespace kicker_states

inline constexpr std::array<KickerTransition, 14> kKickerTable{{
    {kicker_states::kNotFault, KickerCondition::FaultActive, KickerState::Fault},
    {kicker_states::kFault, KickerCondition::FaultCleared, KickerState::Idle},
    {kicker_states::kKicking, KickerCondition::PulseDone, KickerState::Cooldown},
    {kicker_states::kCanKick | kicker_states::kArmed | kicker_states::kCooldown, KickerCondition::DischargeWanted,
     KickerState::Discharging},
    {kicker_states::kDischarging, KickerCondition::Discharged, KickerState::Idle},
    {kicker_states::kCooldown, KickerCondition::CooldownDone, KickerState::Idle},
    {kicker_states::kCanKick, KickerCondition::KickNow, KickerState::Kicking},
    {kicker_states::kCanKick, KickerCondition::ArmRequested, KickerState::Armed},
    {kicker_states::kArmed, KickerCondition::BallSensedAndCharged, KickerState::Kicking},
    {kicker_states::kArmed, KickerCondition::ArmExpired, KickerState::Idle},
    {kicker_states::kIdle, KickerCondition::ChargeEnabled, KickerState::Charging},
    {kicker_states::kCharging | kicker_states::kReady, KickerCondition::ChargeDisabled, KickerState::Idle},
    {kicker_states::kCharging, KickerCondition::AtTarget, KickerState::Ready},
    {kicker_states::kReady, KickerCondition::BelowHysteresis, KickerState::Charging},
}};

// The state after one step: the first matching row's target, or `state` if none matches.
[[nodiscard]] constexpr KickerState find_transition(KickerState state, KickerConditions conditions) {
    for (const auto& row : kKickerTable) {
        if ((row.from & state_bit(state)) != 0 && (conditions & condition_bit(row.when)) != 0) return row.to;
    }
    return state;
}

}  // namespace rd::fw
