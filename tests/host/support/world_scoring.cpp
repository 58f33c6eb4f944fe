#include "world_scoring.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rd/tracker/robot_filter.hpp"

namespace rd::testkit {

Window rolling_window(const BallWorld& world, double settle_s) {
    return [&world, settle_s](double t) {
        if (t < settle_s + 0.1) return false;
        for (const BallEvent& e : world.events()) {
            if (e.t_s <= t && t - e.t_s < settle_s) return false;
        }
        const BallState b = world.truth_at(t);
        return b.rolling && b.vel_mps.norm() >= 0.1;
    };
}

Window after_events(const BallWorld& world, BallEventKind kind, double span_s) {
    return [&world, kind, span_s](double t) {
        for (const BallEvent& e : world.events()) {
            if (e.kind == kind && e.t_s <= t && t - e.t_s < span_s) return true;
        }
        return false;
    };
}

BallScore score_ball(tracker::Tracker& tracker, const std::vector<Measurement>& frames, const BallWorld& world,
                     const Window& window) {
    return score_ball(tracker, frames, world, [&window](std::size_t, double t) { return window(t); });
}

BallScore score_ball(tracker::Tracker& tracker, const std::vector<Measurement>& frames, const BallWorld& world,
                     const FrameWindow& window) {
    BallScore s;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const Measurement& m = frames[i];
        tracker.process(m.frame);
        const double t = tracker.latest_s();
        if (!window(i, t)) continue;
        for (const auto& b : m.frame.balls) s.raw_m.add((b.pos_m - *m.truth.ball_m).norm());
        const auto est = tracker.estimates();
        if (!est.ball) {
            ++s.frames_without_ball;
            continue;
        }
        const BallState truth = world.truth_at(t);
        const double pos = (est.ball->pos_m - truth.pos_m).norm();
        const double vel = (est.ball->vel_mps - truth.vel_mps).norm();
        s.pos_m.add(pos);
        s.vel_mps.add(vel);
        s.worst_pos_m.add(pos);
        s.worst_vel_mps.add(vel);
    }
    return s;
}

double settle_time(tracker::Tracker& tracker, const std::vector<Measurement>& frames, const BallWorld& world,
                   double t_s, double threshold_mps, double span_s) {
    double last_bad = 0.0;
    for (const Measurement& m : frames) {
        tracker.process(m.frame);
        const double t = tracker.latest_s();
        if (t < t_s || t >= t_s + span_s) continue;
        const auto est = tracker.estimates();
        if (!est.ball || (est.ball->vel_mps - world.truth_at(t).vel_mps).norm() > threshold_mps) last_bad = t - t_s;
    }
    return last_bad;
}

int frames_to_find(tracker::Tracker& tracker, const std::vector<Measurement>& frames, const BallWorld& world,
                   double t_s, double tolerance_m) {
    int seen = 0;
    for (const Measurement& m : frames) {
        tracker.process(m.frame);
        if (m.frame.t_capture_s < t_s || m.frame.balls.empty()) continue;
        ++seen;
        const auto est = tracker.estimates();
        if (est.ball && (est.ball->pos_m - world.truth_at(tracker.latest_s()).pos_m).norm() <= tolerance_m) return seen;
        if (seen > 60) break;
    }
    return 0;
}

namespace {

// From the frame that brings the detection `shows` picks (given its number among those showing
// the event, 1 = the first, and its capture time after the first's) to span_s after each event.
// From a frame to a time after each event.
struct EventSpan {
    std::size_t from_frame;
    double until_s;
};

FrameWindow window_of(std::vector<EventSpan> spans) {
    return [spans = std::move(spans)](std::size_t frame, double t) {
        return std::any_of(spans.begin(), spans.end(),
                           [&](const EventSpan& s) { return frame >= s.from_frame && t < s.until_s; });
    };
}

FrameWindow from_detection(const BallWorld& world, const std::vector<Measurement>& frames, BallEventKind kind,
                           double span_s, double off_m, const std::function<bool(int n, double after_first_s)>& shows) {
    std::vector<EventSpan> spans;
    for (const BallEvent& e : world.events()) {
        if (e.kind != kind) continue;
        // A detection shows the event once the ball is off_m off the path it was on;
        // frames are in the order they were sent.
        const BallState at = world.truth_at(e.t_s);
        const Eigen::Vector2d before = world.truth_at(e.t_s - 0.001).vel_mps;
        int shown = 0;
        double t_first = 0.0;
        for (std::size_t i = 0; i < frames.size(); ++i) {
            const Measurement& m = frames[i];
            if (m.frame.balls.empty() || m.frame.t_capture_s < e.t_s) continue;
            const Eigen::Vector2d old_path = at.pos_m + before * (m.frame.t_capture_s - e.t_s);
            if ((*m.truth.ball_m - old_path).norm() < off_m) continue;
            if (++shown == 1) t_first = m.frame.t_capture_s;
            if (!shows(shown, m.frame.t_capture_s - t_first)) continue;
            spans.push_back({i, e.t_s + span_s});
            break;
        }
    }
    return window_of(std::move(spans));
}

}  // namespace

FrameWindow after_detections(const BallWorld& world, const std::vector<Measurement>& frames, BallEventKind kind, int n,
                             double span_s, double off_m) {
    return from_detection(world, frames, kind, span_s, off_m, [n](int shown, double) { return shown >= n; });
}

FrameWindow after_detections_apart(const BallWorld& world, const std::vector<Measurement>& frames, BallEventKind kind,
                                   double apart_s, double span_s, double off_m) {
    return from_detection(world, frames, kind, span_s, off_m,
                          [apart_s](int, double after_first_s) { return after_first_s >= apart_s; });
}

double line_velocity_bound(std::span<const double> t_s, double sigma_m) {
    if (t_s.size() < 2) return std::numeric_limits<double>::infinity();
    double mean = 0.0;
    for (const double t : t_s) mean += t;
    mean /= static_cast<double>(t_s.size());
    double spread = 0.0;
    for (const double t : t_s) spread += (t - mean) * (t - mean);
    return spread > 0.0 ? sigma_m / std::sqrt(spread) : std::numeric_limits<double>::infinity();
}

namespace {

// Whether the frame shows the ball exposed after the event and moving as it does after it
// (within span_s of it).
struct ExposedAfter {
    double t_s;
    double span_s;
    Eigen::Vector2d before;
    double change;
    ExposedAfter(const BallWorld& world, const BallEvent& e, double span)
        : t_s(e.t_s),
          span_s(span),
          before(world.truth_at(e.t_s - 0.001).vel_mps),
          change((world.truth_at(e.t_s + 0.001).vel_mps - before).norm()) {}
    [[nodiscard]] bool operator()(const Measurement& m) const {
        const double t = m.frame.t_capture_s;
        if (m.frame.balls.empty() || !m.truth.ball_vel_mps || t < t_s - 0.002 || t >= t_s + span_s) return false;
        return (*m.truth.ball_vel_mps - before).norm() >= 0.5 * change;
    }
};

}  // namespace

FrameWindow after_velocity_bound(const BallWorld& world, const std::vector<Measurement>& frames, BallEventKind kind,
                                 double sigma_m, double bound_mps, double span_s) {
    std::vector<EventSpan> spans;
    for (const BallEvent& e : world.events()) {
        if (e.kind != kind) continue;
        const ExposedAfter exposed(world, e, span_s);
        std::vector<double> times;
        for (std::size_t i = 0; i < frames.size(); ++i) {
            if (!exposed(frames[i])) continue;
            times.push_back(frames[i].frame.t_capture_s);
            if (line_velocity_bound(times, sigma_m) > bound_mps) continue;
            spans.push_back({i, e.t_s + span_s});
            break;
        }
    }
    return window_of(std::move(spans));
}

double velocity_bound_at(const BallWorld& world, const std::vector<Measurement>& frames, BallEventKind kind,
                         std::size_t frame, double sigma_m) {
    const auto e = std::find_if(world.events().begin(), world.events().end(),
                                [kind](const BallEvent& x) { return x.kind == kind; });
    if (e == world.events().end()) return std::numeric_limits<double>::infinity();
    const ExposedAfter exposed(world, *e, 1.0);
    std::vector<double> times;
    for (std::size_t i = 0; i <= frame && i < frames.size(); ++i) {
        if (exposed(frames[i])) times.push_back(frames[i].frame.t_capture_s);
    }
    return line_velocity_bound(times, sigma_m);
}

RobotScore score_robot(tracker::Tracker& tracker, const std::vector<Measurement>& frames, const WorldRobot& robot,
                       double from_s) {
    RobotScore s;
    for (const Measurement& m : frames) {
        tracker.process(m.frame);
        const double t = tracker.latest_s();
        if (t < from_s) continue;
        for (std::size_t i = 0; i < m.frame.robots.size(); ++i) {
            const auto& o = m.frame.robots[i];
            if (o.team == robot.team && o.id == robot.id) s.raw_m.add((o.pos_m - m.truth.robots[i].pos_m).norm());
        }
        const auto e = tracker.estimates().team(robot.team)[robot.id];
        if (!e) continue;
        const Eigen::Vector3d pose = robot.pose(t);
        const double h = 1e-4;
        const Eigen::Vector3d rate = (robot.pose(t + h) - robot.pose(t - h)) / (2.0 * h);
        s.pos_m.add((e->pos_m - pose.head<2>()).norm());
        s.vel_mps.add((e->vel_mps - rate.head<2>()).norm());
        s.theta_rad.add(tracker::wrap_angle(e->theta_rad - pose.z()));
        s.omega_radps.add(e->omega_radps - rate.z());
    }
    return s;
}

}  // namespace rd::testkit
