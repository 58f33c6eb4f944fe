#pragma once
// SSL messages as the league's senders put them on the wire, built with Wire from the
// published field numbers (SSL-Vision's messages_robocup_ssl_*.proto, the game
// controller's ssl_gc_*.proto): the bytes other teams' tools produce.
#include <string_view>

#include "wire.hpp"

namespace rd::testkit::ssl {

// SSL_DetectionFrame with one ball at (ball_x_mm, ball_y_mm) and one yellow robot 3.
inline Wire detection_frame(std::uint32_t camera_id, double t_capture_s, float ball_x_mm, float ball_y_mm) {
    const Wire ball =
        Wire().f32(1, 0.9f).varint(2, 120).f32(3, ball_x_mm).f32(4, ball_y_mm).f32(6, 320.f).f32(7, 240.f);
    const Wire robot =
        Wire().f32(1, 0.95f).varint(2, 3).f32(3, -1000.f).f32(4, 500.f).f32(5, 0.5f).f32(6, 100.f).f32(7, 90.f);
    return Wire()
        .varint(1, 77)                // frame_number
        .f64(2, t_capture_s)          // t_capture
        .f64(3, t_capture_s + 0.004)  // t_sent
        .varint(4, camera_id)
        .message(5, ball)
        .message(6, robot);
}

inline Wire vector2f(float x, float y) { return Wire().f32(1, x).f32(2, y); }

inline Wire field_line(std::string_view name, float x1, float y1, float x2, float y2, int type = -1) {
    Wire w;
    w.string(1, name).message(2, vector2f(x1, y1)).message(3, vector2f(x2, y2)).f32(4, 10.f);
    if (type >= 0) w.varint(5, static_cast<std::uint64_t>(type));
    return w;
}

inline Wire field_arc(std::string_view name, float cx, float cy, float radius, int type = -1) {
    Wire w;
    w.string(1, name).message(2, vector2f(cx, cy)).f32(3, radius).f32(4, 0.f).f32(5, 6.2831853f).f32(6, 10.f);
    if (type >= 0) w.varint(7, static_cast<std::uint64_t>(type));
    return w;
}

// grSim's Division B geometry (9 x 6 m, penalty area 1 x 2 m, centre circle 0.5 m):
// sizes 1-5 and the field lines and arc by name only (no type, no penalty sizes), as
// grSim builds it.
inline Wire grsim_division_b_field() {
    Wire f;
    f.varint(1, 9000).varint(2, 6000).varint(3, 1000).varint(4, 180).varint(5, 300);
    f.message(6, field_line("TopTouchLine", -4500, 3000, 4500, 3000));
    f.message(6, field_line("BottomTouchLine", -4500, -3000, 4500, -3000));
    f.message(6, field_line("LeftGoalLine", -4500, -3000, -4500, 3000));
    f.message(6, field_line("RightGoalLine", 4500, -3000, 4500, 3000));
    f.message(6, field_line("HalfwayLine", 0, -3000, 0, 3000));
    f.message(6, field_line("CenterLine", -4500, 0, 4500, 0));
    f.message(6, field_line("LeftPenaltyStretch", -3500, -1000, -3500, 1000));
    f.message(6, field_line("RightPenaltyStretch", 3500, -1000, 3500, 1000));
    f.message(6, field_line("LeftFieldLeftPenaltyStretch", -4500, -1000, -3500, -1000));
    f.message(6, field_line("LeftFieldRightPenaltyStretch", -4500, 1000, -3500, 1000));
    f.message(6, field_line("RightFieldLeftPenaltyStretch", 4500, -1000, 3500, -1000));
    f.message(6, field_line("RightFieldRightPenaltyStretch", 4500, 1000, 3500, 1000));
    f.message(7, field_arc("CenterCircle", 0, 0, 500));
    return f;
}

// The 2010 geometry (every size a required int32, mm): a Division B field of 2010.
inline Wire legacy_field() {
    return Wire()
        .varint(1, 10)     // line_width
        .varint(2, 6050)   // field_length
        .varint(3, 4050)   // field_width
        .varint(4, 250)    // boundary_width
        .varint(5, 425)    // referee_width
        .varint(6, 700)    // goal_width
        .varint(7, 180)    // goal_depth
        .varint(8, 20)     // goal_wall_width
        .varint(9, 500)    // center_circle_radius
        .varint(10, 800)   // defense_radius
        .varint(11, 350)   // defense_stretch
        .varint(12, 200)   // free_kick_from_defense_dist
        .varint(13, 750)   // penalty_spot_from_field_line_dist
        .varint(14, 400);  // penalty_line_from_spot_dist
}

// TeamInfo with the required fields.
inline Wire team_info(std::string_view name, std::uint32_t goalkeeper) {
    return Wire()
        .string(1, name)
        .varint(2, 1)
        .varint(3, 0)
        .varint(5, 0)
        .varint(6, 4)
        .varint(7, 300'000'000)
        .varint(8, goalkeeper);
}

// A Referee message with the required fields; add more to it.
inline Wire referee(std::uint32_t stage, std::uint32_t command, std::uint32_t counter) {
    return Wire()
        .varint(1, 1'700'000'000'000'000ull)  // packet_timestamp
        .varint(2, stage)
        .varint(4, command)
        .varint(5, counter)
        .varint(6, 1'699'999'990'000'000ull)  // command_timestamp
        .message(7, team_info("Yellow Team", 1))
        .message(8, team_info("Blue Team", 2));
}

}  // namespace rd::testkit::ssl
