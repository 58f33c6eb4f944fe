#pragma once
// The one place where the radio's wire types (shared codec) meet the modules' own:
// the robot translates a command's kick fields and a bench kick's kind into the
// kicker's types, and the kicker's state into the telemetry's. Nothing else in the
// modules sees a codec struct.
#include "kicker/kicker.hpp"
#include "rd/codec/command_frame.hpp"
#include "rd/codec/telemetry_frame.hpp"

namespace rd::fw {

// A kind the kicker does not know (the wire's reserved 3) is no kick.
[[nodiscard]] constexpr KickKind from_wire(codec::KickKind kind) {
    switch (kind) {
        case codec::KickKind::Straight: return KickKind::Straight;
        case codec::KickKind::Chip: return KickKind::Chip;
        case codec::KickKind::None: break;
    }
    return KickKind::None;
}

[[nodiscard]] constexpr KickTrigger from_wire(codec::KickTrigger trigger) {
    return trigger == codec::KickTrigger::WhenBallSensed ? KickTrigger::WhenBallSensed : KickTrigger::Now;
}

[[nodiscard]] constexpr KickerCommand kicker_command(const codec::RobotCommand& command) {
    return {command.charge_enable,           command.discharge,      from_wire(command.kick.kind),
            from_wire(command.kick.trigger), command.kick.speed_mps, command.kick.arm_timeout_s};
}

[[nodiscard]] constexpr codec::KickerState to_wire(KickerState state) {
    switch (state) {
        case KickerState::Idle: return codec::KickerState::Idle;
        case KickerState::Charging: return codec::KickerState::Charging;
        case KickerState::Ready: return codec::KickerState::Ready;
        case KickerState::Armed: return codec::KickerState::Armed;
        case KickerState::Kicking: return codec::KickerState::Kicking;
        case KickerState::Cooldown: return codec::KickerState::Cooldown;
        case KickerState::Discharging: return codec::KickerState::Discharging;
        case KickerState::Fault: return codec::KickerState::Fault;
    }
    return codec::KickerState::Fault;
}
static_assert(kKickerStateCount == codec::kKickerStateCount, "every kicker state has a telemetry value");

}  // namespace rd::fw
