#pragma once
// The failsafe rule. This is the one place it is stated; the link (which keeps the
// time), the robot (which applies it, Robot::run_link) and the modules refer here.
//
//   - The link is ok (Link::ok(), state Active) while the last valid frame for our
//     robot came less than failsafe_timeout_ms ago: a command, bench or parameter
//     frame, all the host talking to us. Flash frames do not count.
//   - Link not ok (NoLink since start-up, or Lost): the wheels brake at the bounded
//     deceleration, the dribbler stops (a bench dribble too), and the kicker drops
//     every kick request and discharges.
//   - The wheels have a stricter rule: they move only while the link is commanded
//     (Link::commanded(): a command frame for our robot within failsafe_timeout_ms).
//     With bench or parameter frames alone the wheels brake (a wheel test ends), the
//     commanded dribbler speed and the commanded kicks are dropped; the kicker keeps
//     its charge, and a bench dribble or bench kick may run. So a bench session cannot
//     leave a robot driving, and a robot being flashed rests braked and discharged.
//
// The link state as a table: NoLink -> Active on a valid frame, Active -> Lost on the
// timeout, Lost -> Active on a valid frame; LinkFailsafe keeps the time.
#include <array>
#include <cstdint>

#include "control/timing.hpp"
#include "rd/hal/clock.hpp"

namespace rd::fw {

enum class LinkState : std::uint8_t { NoLink = 0, Active, Lost };

enum class LinkEvent : std::uint8_t { None = 0, ValidFrame, Timeout };

struct LinkTransition {
    LinkState from;
    LinkEvent when;
    LinkState to;
};

inline constexpr std::array<LinkTransition, 3> kLinkTable{{
    {LinkState::NoLink, LinkEvent::ValidFrame, LinkState::Active},
    {LinkState::Active, LinkEvent::Timeout, LinkState::Lost},
    {LinkState::Lost, LinkEvent::ValidFrame, LinkState::Active},
}};

[[nodiscard]] constexpr LinkState find_link_transition(LinkState state, LinkEvent event) {
    for (const auto& row : kLinkTable)
        if (row.from == state && row.when == event) return row.to;
    return state;
}

[[nodiscard]] const char* to_string(LinkState state);

// The failsafe's timing: when the last valid frame and the last command came.
class LinkFailsafe {
   public:
    void reset() { *this = {}; }
    // A valid frame for our robot, of a kind the rule counts; returns the new state.
    LinkState valid_frame(hal::Micros now_us) {
        last_valid_us_ = now_us;
        state_ = find_link_transition(state_, LinkEvent::ValidFrame);
        return state_;
    }
    // An accepted command frame (a valid frame too: valid_frame() as well).
    void command(hal::Micros now_us) {
        commanded_ = true;
        last_command_us_ = now_us;
    }
    // Not commanded until the next command (a new identity).
    void forget_commands() { commanded_ = false; }
    // Both timeouts; returns the new state.
    LinkState step(hal::Micros now_us, std::uint32_t timeout_ms) {
        if (commanded_ && timed_out(now_us, last_command_us_, timeout_ms)) commanded_ = false;
        if (state_ == LinkState::Active && timed_out(now_us, last_valid_us_, timeout_ms)) {
            state_ = find_link_transition(state_, LinkEvent::Timeout);
        }
        return state_;
    }

    [[nodiscard]] LinkState state() const { return state_; }
    [[nodiscard]] bool ok() const { return state_ == LinkState::Active; }
    [[nodiscard]] bool commanded() const { return commanded_; }

   private:
    LinkState state_ = LinkState::NoLink;
    bool commanded_ = false;
    hal::Micros last_valid_us_ = 0;
    hal::Micros last_command_us_ = 0;
};

}  // namespace rd::fw
