#include "sim_ball_scenes.hpp"

#include <algorithm>
#include <cmath>

#include "rd/sim/vision_emitter.hpp"
#include "rd/vision/decode.hpp"

namespace rd::testkit {

namespace {

constexpr double kStep_s = 1e-3;
constexpr std::int64_t kStep_ns = 1'000'000;

struct Setup {
    Eigen::Vector3d ball_at;
    Eigen::Vector3d ball_vel;
    bool robot = false;
    double robot_x_m = -2.0;
    Eigen::Vector3d kick{0.0, 0.0, 0.0};
    double kick_at_s = -1.0;
};

SimBallScene run(const SimSceneOptions& o, const Setup& setup, double duration_s) {
    SimBallScene s;
    const sim::FieldConfig field = sim::division_b();
    sim::BallParams ball;
    ball.roll_decel_mps2 = o.roll_decel_mps2;
    sim::Physics physics(field, 1, sim::RobotBody{}, ball);
    sim::VisionConfig vc;
    vc.position_noise_m = o.noise_m;
    sim::VisionEmitter emitter(field, ball, vc, o.seed, 0.0);

    std::vector<sim::TruthRobot> robots;
    if (setup.robot) {
        physics.place_robot(0, {setup.robot_x_m, 0.0}, 0.0);
        sim::TruthRobot r;
        r.team = vision::TeamColor::Blue;
        r.id = 1;
        r.state = physics.robot(0);
        robots.push_back(r);
    }
    physics.place_ball(setup.ball_at, setup.ball_vel);
    const auto steps = static_cast<std::int64_t>(std::ceil(duration_s / kStep_s));
    const auto kick_step = static_cast<std::int64_t>(std::llround(setup.kick_at_s / kStep_s));
    std::vector<sim::OutgoingPacket> out;
    bool kicked = false;
    for (std::int64_t i = 0; i <= steps; ++i) {
        const std::int64_t now_ns = i * kStep_ns;
        if (i == kick_step) {
            physics.kick_ball(setup.kick);
            s.kicks_s.push_back(static_cast<double>(i) * kStep_s);
            kicked = true;
        }
        s.truth.push_back(physics.ball());
        if (emitter.due(now_ns)) emitter.capture(now_ns, physics.ball(), robots, out);
        const std::uint64_t hops = physics.hops();
        physics.step(kStep_s);
        if (kicked && physics.hops() > hops)
            s.touchdowns.push_back({static_cast<double>(i + 1) * kStep_s, physics.ball().pos_m.head<2>()});
    }
    bool have_geometry = false;
    for (const sim::OutgoingPacket& p : out) {
        auto d = vision::decode_vision(p.bytes);
        if (!d) continue;  // the emitter's bytes always decode; a failure shows as missing frames
        if (d.value().geometry && !have_geometry) {
            s.geometry = d.value();
            have_geometry = true;
        }
        if (d.value().detection) s.frames.push_back(*d.value().detection);
    }
    s.packets = std::move(out);
    return s;
}

}  // namespace

sim::BallState SimBallScene::truth_at(double t_s) const {
    if (truth.empty()) return {};
    const double x = std::max(0.0, t_s / kStep_s);
    const auto i = std::min(static_cast<std::size_t>(x), truth.size() - 1);
    if (i + 1 >= truth.size()) return truth.back();
    const double f = x - static_cast<double>(i);
    sim::BallState b = truth[i];
    b.pos_m += f * (truth[i + 1].pos_m - truth[i].pos_m);
    b.vel_mps += f * (truth[i + 1].vel_mps - truth[i].vel_mps);
    return b;
}

SimBallScene sim_rolling_scene(const SimSceneOptions& o, const Eigen::Vector2d& from, const Eigen::Vector2d& vel,
                               double duration_s) {
    Setup setup;
    setup.ball_at = {from.x(), from.y(), 0.0};
    setup.ball_vel = {vel.x(), vel.y(), 0.0};
    return run(o, setup, duration_s);
}

SimBallScene sim_kick_scene(const SimSceneOptions& o, const Eigen::Vector3d& kick, double kick_at_s,
                            double duration_s) {
    Setup setup;
    const sim::RobotBody body;
    setup.ball_at = {-2.0 + body.front_m + 0.0215 + 0.002, 0.0, 0.0};
    setup.ball_vel.setZero();
    setup.robot = true;
    setup.robot_x_m = -2.0 - o.kicker_clearance_m;
    setup.kick = kick;
    setup.kick_at_s = kick_at_s;
    return run(o, setup, duration_s);
}

tracker::Tracker sim_tracker(const SimBallScene& s) {
    tracker::Tracker t;
    if (s.geometry.geometry) t.set_geometry(*s.geometry.geometry, s.geometry.ball_models, s.geometry.cameras);
    return t;
}

SimBallScore score_sim(tracker::Tracker& tracker, const SimBallScene& s,
                       const std::function<bool(double t_s)>& window) {
    SimBallScore score;
    const double r = s.geometry.geometry ? s.geometry.geometry->ball_radius_m : 0.0215;
    for (const vision::DetectionFrame& f : s.frames) {
        tracker.process(f);
        const double t = tracker.latest_s();
        if (!window(t)) continue;
        const sim::BallState at_capture = s.truth_at(f.t_capture_s);
        for (const auto& b : f.balls) score.raw_m.add((b.pos_m - at_capture.pos_m.head<2>()).norm());
        const auto est = tracker.estimates();
        if (!est.ball) {
            ++score.frames_without_ball;
            continue;
        }
        const sim::BallState truth = s.truth_at(t);
        const double pos = (est.ball->pos_m - truth.pos_m.head<2>()).norm();
        const double vel = (est.ball->vel_mps - truth.vel_mps.head<2>()).norm();
        score.pos_m.add(pos);
        score.vel_mps.add(vel);
        score.height_m.add(est.ball->height_m - std::max(0.0, truth.pos_m.z() - r));
        score.worst_pos_m = std::max(score.worst_pos_m, pos);
        score.worst_vel_mps = std::max(score.worst_vel_mps, vel);
    }
    return score;
}

std::function<bool(double)> sim_after_kick_seen(const SimBallScene& s, int n, double span_s) {
    std::vector<std::pair<double, double>> spans;
    for (const double t_kick : s.kicks_s) {
        const Eigen::Vector2d lay = s.truth_at(t_kick).pos_m.head<2>();
        std::vector<double> shown;
        for (const vision::DetectionFrame& f : s.frames) {
            if (f.balls.empty() || f.t_capture_s < t_kick) continue;
            if ((s.truth_at(f.t_capture_s).pos_m.head<2>() - lay).norm() >= 0.01) shown.push_back(f.t_capture_s);
        }
        std::sort(shown.begin(), shown.end());
        shown.erase(std::unique(shown.begin(), shown.end()), shown.end());  // cameras in overlap: one instant
        if (static_cast<int>(shown.size()) >= n)
            spans.emplace_back(shown[static_cast<std::size_t>(n - 1)], t_kick + span_s);
    }
    return [spans](double t) {
        return std::any_of(spans.begin(), spans.end(), [t](const auto& sp) { return t >= sp.first && t < sp.second; });
    };
}

double landing_error_m(tracker::Tracker& tracker, const SimBallScene& s, double at_s) {
    if (s.touchdowns.empty()) return -1.0;
    for (const vision::DetectionFrame& f : s.frames) {
        if (f.t_capture_s > at_s) break;
        tracker.process(f);
    }
    const auto est = tracker.estimates();
    if (!est.ball || !est.ball->landing_m) return -1.0;
    return (*est.ball->landing_m - s.touchdowns.front().pos_m).norm();
}

}  // namespace rd::testkit
