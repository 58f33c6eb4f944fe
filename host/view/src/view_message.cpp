#include "rd/view/view_message.hpp"

#include "rd/world/json_writer.hpp"
#include "rd/world/snapshot_walk.hpp"

// Labels of the enums the decision holds, where argument-dependent lookup finds them
// (the kick kind's is json_writer.hpp's, the snapshot's telemetry has one too).
// (Not in an unnamed namespace: argument-dependent lookup does not look inside one.)
namespace rd::codec {
static std::string_view label(KickTrigger t) {
    return t == KickTrigger::Now ? "now" : t == KickTrigger::WhenBallSensed ? "when-ball-sensed" : "unknown";
}
}  // namespace rd::codec

namespace rd::soccer {
static std::string_view label(MarkDebug::Kind k) { return k == MarkDebug::Kind::ShootCut ? "ShootCut" : "PassCut"; }
}  // namespace rd::soccer

namespace rd::world {

// The decision's and the status's field lists, in the snapshot walk's form.
template <>
struct Fields<codec::KickRequest> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [kind, speed_mps, trigger, arm_timeout_s] = s;
        visit(v, "kind", kind);
        visit(v, "speed_mps", speed_mps);
        visit(v, "trigger", trigger);
        visit(v, "arm_timeout_s", arm_timeout_s);
    }
};

template <>
struct Fields<codec::RobotCommand> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [robot_id, vx_mps, vy_mps, omega_radps, dribbler_radps, kick, charge_enable, discharge] = s;
        visit(v, "robot_id", robot_id);
        visit(v, "vx_mps", vx_mps);
        visit(v, "vy_mps", vy_mps);
        visit(v, "omega_radps", omega_radps);
        visit(v, "dribbler_radps", dribbler_radps);
        visit(v, "kick", kick);
        visit(v, "charge_enable", charge_enable);
        visit(v, "discharge", discharge);
    }
};

template <>
struct Fields<soccer::RobotDebug> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [id, role, skill, target_m, target_heading_rad, route_m] = s;
        visit(v, "id", id);
        visit(v, "role", role);
        visit(v, "skill", skill);
        visit(v, "target_m", target_m);
        visit(v, "target_heading_rad", target_heading_rad);
        visit(v, "route_m", route_m);
    }
};

template <>
struct Fields<soccer::MarkDebug> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [kind, defender_id, anchor_m, threat_m, target_m] = s;
        visit(v, "kind", kind);
        visit(v, "defender_id", defender_id);
        visit(v, "anchor_m", anchor_m);
        visit(v, "threat_m", threat_m);
        visit(v, "target_m", target_m);
    }
};

template <>
struct Fields<soccer::InterceptDebug> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [robot_id, meet_m, t_s] = s;
        visit(v, "robot_id", robot_id);
        visit(v, "meet_m", meet_m);
        visit(v, "t_s", t_s);
    }
};

template <>
struct Fields<soccer::DebugRecord> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [play, play_reason, robots, marks, intercepts] = s;
        visit(v, "play", play);
        visit(v, "play_reason", play_reason);
        visit(v, "robots", robots);
        visit(v, "marks", marks);
        visit(v, "intercepts", intercepts);
    }
};

template <>
struct Fields<soccer::Decision> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [commands, debug] = s;
        visit(v, "commands", commands);
        visit(v, "debug", debug);
    }
};

template <>
struct Fields<view::Timeline> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [t_s, end_s, paused, at_end] = s;
        visit(v, "t_s", t_s);
        visit(v, "end_s", end_s);
        visit(v, "paused", paused);
        visit(v, "at_end", at_end);
    }
};

template <>
struct Fields<view::ViewStatus> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [source, our_color, max_robots, play_lock, plays, last_refused, speed] = s;
        visit(v, "source", source);
        visit(v, "our_color", our_color);
        visit(v, "max_robots", max_robots);
        visit(v, "play_lock", play_lock);
        visit(v, "plays", plays);
        visit(v, "last_refused", last_refused);
        visit(v, "speed", speed);
    }
};

}  // namespace rd::world

namespace rd::view {

namespace {

// A shared part: its fields, or null.
template <typename T>
void part(world::JsonWriter& w, std::string_view name, const std::shared_ptr<const T>& p) {
    world::visit(w, name, p);
}

}  // namespace

std::string to_message(const ViewFrame& frame) {
    world::JsonWriter w(16384);  // a busy 2 x 11 frame with routes is about 12 kB
    w.begin_object("");
    part(w, "snapshot", frame.snapshot);
    part(w, "decision", frame.decision);
    part(w, "status", frame.status);
    world::visit(w, "timeline", frame.timeline);
    w.end_object();
    return w.take();
}

}  // namespace rd::view
