// The game controller's Referee message over arbitrary bytes: the decoder, game events
// included, then the game state. Properties beyond "no crash, no UB" (ASan/UBSan):
//  - accepted messages hold valid goalkeeper and robot ids, finite positions within the
//    bounds, at most kMaxGameEvents events, and enums that are known or marked Unknown
//    with the number kept;
//  - our encoder's bytes decode to the same command, stage, times and events;
//  - an unknown command plays as STOP.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "rd/referee/game_state.hpp"
#include "rd/referee/referee_message.hpp"

namespace {

using namespace rd;

bool ok_point(const std::optional<Eigen::Vector2d>& p) {
    return !p || (p->allFinite() && p->cwiseAbs().maxCoeff() <= vision::kMaxAbsCoordinate_m);
}

void check(const referee::RefereeMessage& m) {
    if (m.yellow.goalkeeper_id > vision::kMaxRobotId || m.blue.goalkeeper_id > vision::kMaxRobotId) std::abort();
    if (m.game_events.size() > referee::kMaxGameEvents || !ok_point(m.designated_position_m)) std::abort();
    if ((m.command == referee::Command::Unknown) != m.unknown.command.has_value()) std::abort();
    if ((m.stage == referee::Stage::Unknown) != m.unknown.stage.has_value()) std::abort();
    for (const auto& e : m.game_events) {
        if ((e.robot && *e.robot > vision::kMaxRobotId) || (e.other_robot && *e.other_robot > vision::kMaxRobotId)) {
            std::abort();
        }
        if (!ok_point(e.location_m) || !ok_point(e.kick_location_m) || !ok_point(e.end_location_m) ||
            !ok_point(e.ball_location_m)) {
            std::abort();
        }
        if (e.type == referee::GameEventType::Unknown) std::abort();  // those are counted, not kept
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::span<const std::uint8_t> bytes(data, size);
    const auto r = referee::decode_referee(bytes);
    if (r.ok()) {
        const auto& m = r.value();
        check(m);
        const auto again = referee::decode_referee(referee::encode_referee(m));
        if (!again.ok()) std::abort();
        const auto& a = again.value();
        if (a.command != m.command || a.stage != m.stage || a.command_counter != m.command_counter ||
            a.stage_time_left_us != m.stage_time_left_us ||
            a.current_action_time_remaining_us != m.current_action_time_remaining_us ||
            a.game_events.size() != m.game_events.size()) {
            std::abort();
        }
        for (std::size_t i = 0; i < m.game_events.size(); ++i) {
            if (a.game_events[i].type != m.game_events[i].type || a.game_events[i].team != m.game_events[i].team) {
                std::abort();
            }
        }
        const auto state = referee::on_referee({}, m, Eigen::Vector2d(0.0, 0.0));
        if (m.command == referee::Command::Unknown && state.phase != referee::Phase::Stop) std::abort();
    }
    return 0;
}
