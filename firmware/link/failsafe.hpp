#pragma once
// The link failsafe as a table: the robot starts in NoLink (nothing received since
// start-up), is Active while valid frames for our robot keep arriving (command, bench
// or parameter frames: all are the host talking to us), and goes Lost when none has
// arrived for the timeout. Leaving Active is what stops the robot: brake, dribbler
// off, kicker disarmed and discharged. The wheels have a stricter rule of their own
// (the robot brakes them whenever no command frame has come for the timeout, see
// Link::commanded()), so a bench session cannot leave a robot driving.
#include <array>
#include <cstdint>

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

}  // namespace rd::fw
