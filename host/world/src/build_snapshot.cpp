#include "rd/world/build_snapshot.hpp"

#include <algorithm>

#include "rd/world/team_frame.hpp"

namespace rd::world {

namespace {

std::vector<Robot> robots(const tracker::TeamEstimates& team, const TeamFrame& frame) {
    std::vector<Robot> out;
    out.reserve(team.size());
    for (std::size_t id = 0; id < team.size(); ++id) {
        if (!team[id]) continue;
        const auto& e = *team[id];
        out.push_back(Robot{static_cast<std::uint8_t>(id), frame.point(e.pos_m), frame.angle(e.theta_rad),
                            frame.vector(e.vel_mps), e.omega_radps, e.last_seen_s});
    }
    return out;
}

Ball ball(const tracker::BallEstimate& e, const TeamFrame& frame) {
    Ball b;
    b.pos_m = frame.point(e.pos_m);
    b.vel_mps = frame.vector(e.vel_mps);
    b.last_seen_s = e.last_seen_s;
    if (!e.in_flight) return b;
    b.height_m = e.height_m;
    if (e.landing_m) {
        b.landing_m = frame.point(*e.landing_m);
        b.landing_s = e.landing_s;
    }
    return b;
}

// b - a in seconds; exact for any real pair of times, and no overflow for hostile ones.
double seconds_between(std::int64_t a, std::int64_t b) {
    std::int64_t d = 0;
    if (__builtin_sub_overflow(b, a, &d)) return (static_cast<double>(b) - static_cast<double>(a)) * 1e-9;
    return static_cast<double>(d) * 1e-9;
}

RobotTelemetry from_robot(std::uint8_t id, const TelemetryReport& report, std::int64_t snapshot_ns) {
    const codec::Telemetry& t = report.frame;
    RobotTelemetry r;
    r.id = id;
    r.source = TelemetrySource::Robot;
    r.sequence = t.sequence;
    r.battery_V = t.battery_V;
    r.capacitor_V = t.capacitor_V;
    r.ir_pairs_blocked = t.ir_pairs_blocked;
    r.ball_sensed = t.ball_detected;
    r.kicker_state = t.kicker_state;
    r.wheel_speed_radps.emplace();
    for (std::size_t w = 0; w < codec::kWheelCount; ++w) (*r.wheel_speed_radps)[w] = t.wheel_speed_radps[w];
    r.faults = t.faults;
    r.last_command_sequence = t.last_command_sequence;
    r.link_quality = t.link_quality;
    r.receive_ns = report.receive_ns;
    r.age_s = seconds_between(r.receive_ns, snapshot_ns);
    return r;
}

RobotTelemetry from_simulator(std::uint8_t id, const SimulatorReportState& report, std::int64_t snapshot_ns) {
    RobotTelemetry r;
    r.id = id;
    r.source = TelemetrySource::Simulator;
    r.ball_sensed = report.ball_contact;
    if (report.last_kick)
        r.last_kick =
            KickSeen{*report.last_kick, report.last_kick_ns, seconds_between(report.last_kick_ns, snapshot_ns)};
    r.receive_ns = report.receive_ns;
    r.age_s = seconds_between(r.receive_ns, snapshot_ns);
    return r;
}

std::vector<RobotTelemetry> telemetry(const SnapshotInputs& in) {
    std::vector<RobotTelemetry> out;
    const std::size_t n = std::max(in.telemetry.size(), in.simulator.size());
    for (std::size_t i = 0; i < n; ++i) {
        const auto id = static_cast<std::uint8_t>(i);
        if (i < in.telemetry.size() && in.telemetry[i]) {
            out.push_back(from_robot(id, *in.telemetry[i], in.receive_ns));
        } else if (i < in.simulator.size() && in.simulator[i]) {
            out.push_back(from_simulator(id, *in.simulator[i], in.receive_ns));
        }
    }
    return out;
}

std::optional<Eigen::Vector2d> point(const TeamFrame& frame, const std::optional<Eigen::Vector2d>& p) {
    if (!p) return std::nullopt;
    return frame.point(*p);
}

Detections detections(const vision::DetectionFrame& d, const TeamFrame& frame, vision::TeamColor our_color) {
    Detections out;
    out.camera_id = d.camera_id;
    out.frame_number = d.frame_number;
    out.t_capture_s = d.t_capture_s;
    out.balls.reserve(d.balls.size());
    for (const vision::BallObservation& b : d.balls) out.balls.push_back({frame.point(b.pos_m), b.confidence});
    for (const vision::RobotObservation& r : d.robots) {
        DetectedRobot seen{r.id, frame.point(r.pos_m), std::nullopt, r.confidence};
        if (r.has_theta) seen.theta_rad = frame.angle(r.theta_rad);
        (r.team == our_color ? out.ours : out.theirs).push_back(seen);
    }
    return out;
}

}  // namespace

bool our_goal_on_positive_x(const SnapshotInputs& in) {
    if (in.referee == nullptr || !in.referee->blue_team_on_positive_half) return in.our_goal_on_positive_x;
    // "Blue on the positive half" means blue defends the goal at +x.
    const bool blue_positive = *in.referee->blue_team_on_positive_half;
    return in.our_color == vision::TeamColor::Blue ? blue_positive : !blue_positive;
}

Snapshot build_snapshot(const SnapshotInputs& in) {
    Snapshot s;
    s.sequence = in.sequence;
    s.receive_ns = in.receive_ns;
    s.t_capture_s = in.t_capture_s;
    s.our_color = in.our_color;
    s.flipped = our_goal_on_positive_x(in);
    s.field = in.field;
    if (s.flipped && in.field.markings) {
        s.field.markings = in.flipped_markings
                               ? in.flipped_markings
                               : std::make_shared<const vision::FieldMarkings>(rotated_markings(*in.field.markings));
    }
    const TeamFrame frame{s.flipped};
    if (in.estimates != nullptr) {
        const tracker::Estimates& e = *in.estimates;
        s.t_s = e.t_s;
        if (e.ball) s.ball = ball(*e.ball, frame);
        const vision::TeamColor theirs =
            in.our_color == vision::TeamColor::Yellow ? vision::TeamColor::Blue : vision::TeamColor::Yellow;
        s.ours = robots(e.team(in.our_color), frame);
        s.theirs = robots(e.team(theirs), frame);
    }
    s.referee.game = in.game;
    s.referee.game.ball_at_kick_m = point(frame, in.game.ball_at_kick_m);
    s.referee.ours = in.game.is_for(in.our_color);
    if (in.referee != nullptr) {
        s.referee.last_message = *in.referee;
        s.referee.last_message->designated_position_m = point(frame, in.referee->designated_position_m);
        for (referee::GameEvent& e : s.referee.last_message->game_events) {
            for (auto* p : {&e.location_m, &e.kick_location_m, &e.end_location_m, &e.ball_location_m}) {
                *p = point(frame, *p);
            }
        }
        s.referee.designated_position_m = s.referee.last_message->designated_position_m;
        const vision::TeamColor theirs =
            in.our_color == vision::TeamColor::Yellow ? vision::TeamColor::Blue : vision::TeamColor::Yellow;
        s.referee.our_goalkeeper_id = in.referee->team(in.our_color).goalkeeper_id;
        s.referee.their_goalkeeper_id = in.referee->team(theirs).goalkeeper_id;
        s.referee.game_events = team_frame_events(in.referee->game_events, s.flipped, in.our_color);
    }
    s.cameras = in.cameras;
    s.ball_models = in.ball_models;
    s.vision_source = in.vision_source;
    s.telemetry = telemetry(in);
    if (in.detection != nullptr) s.detections = detections(*in.detection, frame, in.our_color);
    return s;
}

}  // namespace rd::world
