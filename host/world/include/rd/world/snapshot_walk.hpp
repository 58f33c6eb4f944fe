#pragma once
// The one list of a snapshot's fields, with their names: world::walk(visitor, snapshot)
// visits every field of every struct inside a Snapshot, in declaration order. The digest
// and the view's JSON use it, so neither can miss a field the other has.
//
// Each struct's list starts with a structured binding of all its members: a member
// added to the struct without adding it here is a compile error ("N names provided
// for structured binding, while 'X' decomposes into M elements").
//
// A visitor V provides (x is T& when walking a mutable snapshot, const T& otherwise):
//   v.leaf(name, x)             x: bool, an integer, double, an enum, std::string, Eigen::Vector2d
//                               or Eigen::Vector3d
//   v.begin_object(name); v.end_object();
//   v.optional(name, opt)       opt: a std::optional or a std::shared_ptr<const T> (data the
//                               snapshots share); then, if it holds a value (the visitor may
//                               reset it), the value is visited under the same name. Walking a
//                               mutable snapshot, a shared value is copied before it is visited.
//   v.begin_array(name, range); v.end_array();   elements are visited with the name ""
#include <array>
#include <memory>
#include <optional>
#include <string_view>
#include <type_traits>
#include <vector>

#include "rd/world/snapshot.hpp"

namespace rd::world {

template <typename T>
struct Fields;  // specialised below for every struct a Snapshot contains

namespace walk_detail {

template <typename T>
struct IsOptional : std::false_type {};
template <typename T>
struct IsOptional<std::optional<T>> : std::true_type {};

template <typename T>
struct IsShared : std::false_type {};
template <typename T>
struct IsShared<std::shared_ptr<const T>> : std::true_type {};

template <typename T>
struct IsSequence : std::false_type {};
template <typename T>
struct IsSequence<std::vector<T>> : std::true_type {};
template <typename T, std::size_t N>
struct IsSequence<std::array<T, N>> : std::true_type {};

}  // namespace walk_detail

template <typename V, typename T>
void visit(V& v, std::string_view name, T& x) {
    using Plain = std::remove_const_t<T>;
    if constexpr (walk_detail::IsOptional<Plain>::value) {
        v.optional(name, x);
        if (x) visit(v, name, *x);
    } else if constexpr (walk_detail::IsShared<Plain>::value) {
        v.optional(name, x);
        if (!x) return;
        if constexpr (std::is_const_v<T>) {
            visit(v, name, *x);
        } else {
            // The other snapshots keep theirs.
            auto copy = std::make_shared<std::remove_const_t<typename Plain::element_type>>(*x);
            visit(v, name, *copy);
            x = std::move(copy);
        }
    } else if constexpr (walk_detail::IsSequence<Plain>::value) {
        v.begin_array(name, x);
        for (auto& element : x) visit(v, "", element);
        v.end_array();
    } else if constexpr (requires { Fields<Plain>::kStruct; }) {
        v.begin_object(name);
        Fields<Plain>::walk(v, x);
        v.end_object();
    } else {
        v.leaf(name, x);
    }
}

// The whole snapshot, as one unnamed object.
template <typename V, typename S>
requires std::is_same_v<std::remove_const_t<S>, Snapshot>
void walk(V& v, S& snapshot) { visit(v, "", snapshot); }

template <>
struct Fields<vision::FieldLine> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [name, shape, p1_m, p2_m, thickness_m] = s;
        visit(v, "name", name);
        visit(v, "shape", shape);
        visit(v, "p1_m", p1_m);
        visit(v, "p2_m", p2_m);
        visit(v, "thickness_m", thickness_m);
    }
};

template <>
struct Fields<vision::FieldArc> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [name, shape, center_m, radius_m, a1_rad, a2_rad, thickness_m] = s;
        visit(v, "name", name);
        visit(v, "shape", shape);
        visit(v, "center_m", center_m);
        visit(v, "radius_m", radius_m);
        visit(v, "a1_rad", a1_rad);
        visit(v, "a2_rad", a2_rad);
        visit(v, "thickness_m", thickness_m);
    }
};

template <>
struct Fields<vision::FieldMarkings> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [lines, arcs] = s;
        visit(v, "lines", lines);
        visit(v, "arcs", arcs);
    }
};

template <>
struct Fields<vision::FieldGeometry> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [length_m, width_m, goal_width_m, goal_depth_m, boundary_width_m, penalty_area_depth_m,
               penalty_area_width_m, center_circle_radius_m, line_thickness_m, goal_center_to_penalty_mark_m,
               goal_height_m, ball_radius_m, max_robot_radius_m, boundary_width_goal_line_m,
               goal_substitution_area_width_m, penalty_area_from, center_circle_from, markings, from_vision] = s;
        visit(v, "length_m", length_m);
        visit(v, "width_m", width_m);
        visit(v, "goal_width_m", goal_width_m);
        visit(v, "goal_depth_m", goal_depth_m);
        visit(v, "boundary_width_m", boundary_width_m);
        visit(v, "penalty_area_depth_m", penalty_area_depth_m);
        visit(v, "penalty_area_width_m", penalty_area_width_m);
        visit(v, "center_circle_radius_m", center_circle_radius_m);
        visit(v, "line_thickness_m", line_thickness_m);
        visit(v, "goal_center_to_penalty_mark_m", goal_center_to_penalty_mark_m);
        visit(v, "goal_height_m", goal_height_m);
        visit(v, "ball_radius_m", ball_radius_m);
        visit(v, "max_robot_radius_m", max_robot_radius_m);
        visit(v, "boundary_width_goal_line_m", boundary_width_goal_line_m);
        visit(v, "goal_substitution_area_width_m", goal_substitution_area_width_m);
        visit(v, "penalty_area_from", penalty_area_from);
        visit(v, "center_circle_from", center_circle_from);
        visit(v, "markings", markings);
        visit(v, "from_vision", from_vision);
    }
};

template <>
struct Fields<vision::BallModelTwoPhase> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [slide_decel_mps2, roll_decel_mps2, k_switch] = s;
        visit(v, "slide_decel_mps2", slide_decel_mps2);
        visit(v, "roll_decel_mps2", roll_decel_mps2);
        visit(v, "k_switch", k_switch);
    }
};

template <>
struct Fields<vision::BallModelChip> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [damping_xy_first_hop, damping_xy_other_hops, damping_z] = s;
        visit(v, "damping_xy_first_hop", damping_xy_first_hop);
        visit(v, "damping_xy_other_hops", damping_xy_other_hops);
        visit(v, "damping_z", damping_z);
    }
};

template <>
struct Fields<vision::BallModels> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [straight_two_phase, chip_fixed_loss] = s;
        visit(v, "straight_two_phase", straight_two_phase);
        visit(v, "chip_fixed_loss", chip_fixed_loss);
    }
};

template <>
struct Fields<vision::CameraInfo> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [id, focal_length_px, principal_point_px, distortion, q, translation_m, position_m, image_width_px,
               image_height_px] = s;
        visit(v, "id", id);
        visit(v, "focal_length_px", focal_length_px);
        visit(v, "principal_point_px", principal_point_px);
        visit(v, "distortion", distortion);
        visit(v, "q", q);
        visit(v, "translation_m", translation_m);
        visit(v, "position_m", position_m);
        visit(v, "image_width_px", image_width_px);
        visit(v, "image_height_px", image_height_px);
    }
};

template <>
struct Fields<referee::GameState> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [phase, team, indirect, ball_at_kick_m, command_counter] = s;
        visit(v, "phase", phase);
        visit(v, "team", team);
        visit(v, "indirect", indirect);
        visit(v, "ball_at_kick_m", ball_at_kick_m);
        visit(v, "command_counter", command_counter);
    }
};

template <>
struct Fields<referee::TeamInfo> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [name, score, red_cards, yellow_cards, timeouts_left, timeout_time_us, goalkeeper_id, can_place_ball,
               bot_substitution_intent, max_allowed_bots, yellow_card_times_us, foul_counter, ball_placement_failures,
               ball_placement_failures_reached, bot_substitution_allowed, bot_substitutions_left,
               bot_substitution_time_left_us, hull_color] = s;
        visit(v, "name", name);
        visit(v, "score", score);
        visit(v, "red_cards", red_cards);
        visit(v, "yellow_cards", yellow_cards);
        visit(v, "timeouts_left", timeouts_left);
        visit(v, "timeout_time_us", timeout_time_us);
        visit(v, "goalkeeper_id", goalkeeper_id);
        visit(v, "can_place_ball", can_place_ball);
        visit(v, "bot_substitution_intent", bot_substitution_intent);
        visit(v, "max_allowed_bots", max_allowed_bots);
        visit(v, "yellow_card_times_us", yellow_card_times_us);
        visit(v, "foul_counter", foul_counter);
        visit(v, "ball_placement_failures", ball_placement_failures);
        visit(v, "ball_placement_failures_reached", ball_placement_failures_reached);
        visit(v, "bot_substitution_allowed", bot_substitution_allowed);
        visit(v, "bot_substitutions_left", bot_substitutions_left);
        visit(v, "bot_substitution_time_left_us", bot_substitution_time_left_us);
        visit(v, "hull_color", hull_color);
    }
};

template <>
struct Fields<referee::GameEvent> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [type, team, robot, other_robot, kicking_team, location_m, kick_location_m, end_location_m,
               ball_location_m, speed_mps, distance_m, duration_s, text, wire_type, created_timestamp_us, id, origins] =
            s;
        visit(v, "type", type);
        visit(v, "team", team);
        visit(v, "robot", robot);
        visit(v, "other_robot", other_robot);
        visit(v, "kicking_team", kicking_team);
        visit(v, "location_m", location_m);
        visit(v, "kick_location_m", kick_location_m);
        visit(v, "end_location_m", end_location_m);
        visit(v, "ball_location_m", ball_location_m);
        visit(v, "speed_mps", speed_mps);
        visit(v, "distance_m", distance_m);
        visit(v, "duration_s", duration_s);
        visit(v, "text", text);
        visit(v, "wire_type", wire_type);
        visit(v, "created_timestamp_us", created_timestamp_us);
        visit(v, "id", id);
        visit(v, "origins", origins);
    }
};

template <>
struct Fields<referee::UnknownValues> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [stage, command, next_command, match_type, game_events] = s;
        visit(v, "stage", stage);
        visit(v, "command", command);
        visit(v, "next_command", next_command);
        visit(v, "match_type", match_type);
        visit(v, "game_events", game_events);
    }
};

template <>
struct Fields<referee::RefereeMessage> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [packet_timestamp_us, stage, stage_time_left_us, command, command_counter, command_timestamp_us, yellow,
               blue, designated_position_m, blue_team_on_positive_half, next_command, current_action_time_remaining_us,
               source_identifier, match_type, game_events, status_message, unknown] = s;
        visit(v, "packet_timestamp_us", packet_timestamp_us);
        visit(v, "stage", stage);
        visit(v, "stage_time_left_us", stage_time_left_us);
        visit(v, "command", command);
        visit(v, "command_counter", command_counter);
        visit(v, "command_timestamp_us", command_timestamp_us);
        visit(v, "yellow", yellow);
        visit(v, "blue", blue);
        visit(v, "designated_position_m", designated_position_m);
        visit(v, "blue_team_on_positive_half", blue_team_on_positive_half);
        visit(v, "next_command", next_command);
        visit(v, "current_action_time_remaining_us", current_action_time_remaining_us);
        visit(v, "source_identifier", source_identifier);
        visit(v, "match_type", match_type);
        visit(v, "game_events", game_events);
        visit(v, "status_message", status_message);
        visit(v, "unknown", unknown);
    }
};

template <>
struct Fields<Ball> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [pos_m, vel_mps, last_seen_s, height_m, landing_m, landing_s] = s;
        visit(v, "pos_m", pos_m);
        visit(v, "vel_mps", vel_mps);
        visit(v, "last_seen_s", last_seen_s);
        visit(v, "height_m", height_m);
        visit(v, "landing_m", landing_m);
        visit(v, "landing_s", landing_s);
    }
};

template <>
struct Fields<Robot> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [id, pos_m, theta_rad, vel_mps, omega_radps, last_seen_s] = s;
        visit(v, "id", id);
        visit(v, "pos_m", pos_m);
        visit(v, "theta_rad", theta_rad);
        visit(v, "vel_mps", vel_mps);
        visit(v, "omega_radps", omega_radps);
        visit(v, "last_seen_s", last_seen_s);
    }
};

template <>
struct Fields<KickSeen> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [kind, receive_ns, age_s] = s;
        visit(v, "kind", kind);
        visit(v, "receive_ns", receive_ns);
        visit(v, "age_s", age_s);
    }
};

template <>
struct Fields<RobotTelemetry> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [id, source, sequence, battery_V, capacitor_V, ir_pairs_blocked, ball_sensed, kicker_state,
               wheel_speed_radps, faults, last_command_sequence, link_quality, last_kick, receive_ns, age_s] = s;
        visit(v, "id", id);
        visit(v, "source", source);
        visit(v, "sequence", sequence);
        visit(v, "battery_V", battery_V);
        visit(v, "capacitor_V", capacitor_V);
        visit(v, "ir_pairs_blocked", ir_pairs_blocked);
        visit(v, "ball_sensed", ball_sensed);
        visit(v, "kicker_state", kicker_state);
        visit(v, "wheel_speed_radps", wheel_speed_radps);
        visit(v, "faults", faults);
        visit(v, "last_command_sequence", last_command_sequence);
        visit(v, "link_quality", link_quality);
        visit(v, "last_kick", last_kick);
        visit(v, "receive_ns", receive_ns);
        visit(v, "age_s", age_s);
    }
};

template <>
struct Fields<DetectedBall> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [pos_m, confidence] = s;
        visit(v, "pos_m", pos_m);
        visit(v, "confidence", confidence);
    }
};

template <>
struct Fields<DetectedRobot> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [id, pos_m, theta_rad, confidence] = s;
        visit(v, "id", id);
        visit(v, "pos_m", pos_m);
        visit(v, "theta_rad", theta_rad);
        visit(v, "confidence", confidence);
    }
};

template <>
struct Fields<Detections> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [camera_id, frame_number, t_capture_s, balls, ours, theirs] = s;
        visit(v, "camera_id", camera_id);
        visit(v, "frame_number", frame_number);
        visit(v, "t_capture_s", t_capture_s);
        visit(v, "balls", balls);
        visit(v, "ours", ours);
        visit(v, "theirs", theirs);
    }
};

template <>
struct Fields<GameEvent> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [type, team, ours, robot, other_robot, location_m, kick_location_m, end_location_m, ball_location_m,
               speed_mps, distance_m, duration_s] = s;
        visit(v, "type", type);
        visit(v, "team", team);
        visit(v, "ours", ours);
        visit(v, "robot", robot);
        visit(v, "other_robot", other_robot);
        visit(v, "location_m", location_m);
        visit(v, "kick_location_m", kick_location_m);
        visit(v, "end_location_m", end_location_m);
        visit(v, "ball_location_m", ball_location_m);
        visit(v, "speed_mps", speed_mps);
        visit(v, "distance_m", distance_m);
        visit(v, "duration_s", duration_s);
    }
};

template <>
struct Fields<Referee> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [game, ours, last_message, designated_position_m, our_goalkeeper_id, their_goalkeeper_id, game_events] =
            s;
        visit(v, "game", game);
        visit(v, "ours", ours);
        visit(v, "last_message", last_message);
        visit(v, "designated_position_m", designated_position_m);
        visit(v, "our_goalkeeper_id", our_goalkeeper_id);
        visit(v, "their_goalkeeper_id", their_goalkeeper_id);
        visit(v, "game_events", game_events);
    }
};

template <>
struct Fields<Snapshot> {
    static constexpr bool kStruct = true;
    template <typename V, typename S>
    static void walk(V& v, S& s) {
        auto& [sequence, receive_ns, t_capture_s, t_s, our_color, flipped, ball, ours, theirs, field, referee, cameras,
               ball_models, vision_source, telemetry, detections] = s;
        visit(v, "sequence", sequence);
        visit(v, "receive_ns", receive_ns);
        visit(v, "t_capture_s", t_capture_s);
        visit(v, "t_s", t_s);
        visit(v, "our_color", our_color);
        visit(v, "flipped", flipped);
        visit(v, "ball", ball);
        visit(v, "ours", ours);
        visit(v, "theirs", theirs);
        visit(v, "field", field);
        visit(v, "referee", referee);
        visit(v, "cameras", cameras);
        visit(v, "ball_models", ball_models);
        visit(v, "vision_source", vision_source);
        visit(v, "telemetry", telemetry);
        visit(v, "detections", detections);
    }
};

}  // namespace rd::world
