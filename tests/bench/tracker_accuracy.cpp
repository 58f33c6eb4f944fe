// Tracker accuracy against an independent truth (tests/host/support/ball_world.hpp:
// fine-step ball physics with sliding, spin-up, rolling resistance that varies over the
// carpet, air drag, bounces with restitution and friction; 4 unsynchronised cameras at
// 60 Hz with clock offsets, exposure jitter, latency, occlusion; sigma 3 mm), not data
// drawn from the tracker's own model. Not a timing benchmark: a report. The pass/fail
// thresholds live in tests/host/tracker/world_tracking_test.cpp.
//   tracker_accuracy [--quick]
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

#include "kick_reference.hpp"
#include "world_scenarios.hpp"
#include "world_scoring.hpp"

namespace {

// The robot bounces both tables measure.
struct RobotBounceCase {
    const char* name;
    bool moving;
    double offset;
};
constexpr RobotBounceCase kRobotBounces[] = {{"standing robot, head-on, 2.5 m/s", false, 0.0},
                                             {"standing robot, 5 cm off-centre", false, 0.05},
                                             {"robot driving at the ball at 1 m/s, head-on", true, 0.0}};

using namespace rd;
using namespace rd::testkit;

constexpr double kDecels[] = {0.2, 0.35, 0.5, 0.7, 1.0};

double mm(double m) { return m * 1e3; }

void rolling_table() {
    std::printf("Rolling, steady (>= 0.25 s after any event, >= 0.1 m/s): RMSE against the truth\n");
    std::printf("%-10s %8s | %8s %6s %8s | %8s %6s %8s\n", "decel", "raw_mm", "pos_mm", "ratio", "vel_m/s", "pos_mm",
                "ratio", "vel_m/s");
    std::printf("%-10s %8s | %-24s | %-24s\n", "m/s^2", "", "  no ball model (online)", "  ball model from geometry");
    for (const double decel : kDecels) {
        const WorldScene s = rolling_scene({decel, 11, {}});
        std::printf("%-10.2f", decel);
        for (const bool model : {false, true}) {
            auto t = make_tracker(s, model);
            const auto r = score_ball(t, s.frames, *s.world, rolling_window(*s.world));
            if (!model) std::printf(" %8.2f |", mm(r.raw_m.value()));
            std::printf(" %8.2f %6.2f %8.3f %s", mm(r.pos_m.value()), r.pos_m.value() / r.raw_m.value(),
                        r.vel_mps.value(), model ? "" : "|");
        }
        std::printf("\n");
    }
}

// The targets: after a kick from rest or a bounce, the worst position error in the
// first 100 ms from the frame that brings the first detection showing it (no tracker can
// know of it sooner), the ball 1 cm off its old path, and 2 cm (beyond the noise: see
// world_scoring.hpp); the worst velocity error from the second detection showing it (1 cm),
// and from the first one 10 ms or more after the first (2 cm): two detections 3-5 ms apart,
// as two cameras' can be, tell a speed only to +-1 m/s at 3 mm noise.
struct TargetResult {
    Worst pos_first, pos_first_clear, vel_second, vel_apart;
};

constexpr double kApart_s = 0.010;

void add_targets(TargetResult& r, const WorldScene& s, BallEventKind kind) {
    const auto worst = [&](const FrameWindow& w) {
        auto t = make_tracker(s, false);
        return score_ball(t, s.frames, *s.world, w);
    };
    r.pos_first.add(worst(after_detections(*s.world, s.frames, kind, 1)).worst_pos_m.value);
    r.pos_first_clear.add(
        worst(after_detections(*s.world, s.frames, kind, 1, 0.1, kShowsEventBeyondNoise_m)).worst_pos_m.value);
    r.vel_second.add(worst(after_detections(*s.world, s.frames, kind, 2)).worst_vel_mps.value);
    r.vel_apart.add(worst(after_detections_apart(*s.world, s.frames, kind, kApart_s, 0.1, kShowsEventBeyondNoise_m))
                        .worst_vel_mps.value);
}

void target_row(const char* name, const TargetResult& r) {
    std::printf("%-44s | %7.1f %7.1f | %6.2f %7.2f\n", name, mm(r.pos_first.value), mm(r.pos_first_clear.value),
                r.vel_second.value, r.vel_apart.value);
}

void target_table() {
    std::printf(
        "\nKicks from rest and bounces, worst in the first 100 ms (targets 30 mm, 0.5 m/s): position from the frame "
        "that\nbrings the 1st detection showing it 1 cm / 2 cm off its old path, velocity from the 2nd (1 cm) and "
        "from the\nfirst 10 ms or more after the 1st (2 cm)\n");
    std::printf("%-44s | %7s %7s | %6s %7s\n", "scene", "1cm_mm", "2cm_mm", "2nd_v", "10ms_v");
    for (const double speed : {3.0, 4.5, 6.0}) {
        TargetResult r;
        for (int phase = 0; phase < 8; ++phase)
            add_targets(r, kick_scene({0.5, 21 + static_cast<std::uint64_t>(phase), {}}, speed, 0.0, phase / 480.0),
                        BallEventKind::Kick);
        char name[80];
        std::snprintf(name, sizeof name, "kick %.1f m/s, 8 instants over a frame period", speed);
        target_row(name, r);
    }
    for (const double angle : {0.0, 30.0, 60.0}) {
        TargetResult r;
        add_targets(r, wall_scene({0.35, 31, {}}, angle), BallEventKind::WallBounce);
        char name[80];
        std::snprintf(name, sizeof name, "wall, 2.5 m/s at %2.0f deg, decel 0.35", angle);
        target_row(name, r);
    }
    for (const auto& b : kRobotBounces) {
        TargetResult r;
        add_targets(r, robot_bounce_scene({0.5, 41, {}}, b.moving, b.offset), BallEventKind::RobotBounce);
        target_row(b.name, r);
    }
}

// The worst over kicks at 8 instants spread over a frame period, in the first 100 ms
// after the kick: at every instant (strict), and from the frame that brings the 1st, 2nd
// and 3rd detection showing the kick to the tracker (no tracker can know of it sooner).
struct KickResult {
    Worst pos[4], vel[4], settle;
    Rmse later_pos, later_vel;
};

KickResult kick_row(double decel, double speed, double spin, bool model) {
    KickResult r;
    for (int phase = 0; phase < 8; ++phase) {
        const WorldScene s =
            kick_scene({decel, 21 + static_cast<std::uint64_t>(phase), {}}, speed, spin, phase / 480.0);
        const double t_kick = s.world->events().front().t_s;
        for (int w = 0; w < 4; ++w) {
            auto t = make_tracker(s, model);
            const auto score = w == 0 ? score_ball(t, s.frames, *s.world, after_events(*s.world, BallEventKind::Kick))
                                      : score_ball(t, s.frames, *s.world,
                                                   after_detections(*s.world, s.frames, BallEventKind::Kick, w));
            r.pos[w].add(score.worst_pos_m.value);
            r.vel[w].add(score.worst_vel_mps.value);
        }
        auto c = make_tracker(s, model);
        r.settle.add(settle_time(c, s.frames, *s.world, t_kick, 0.5));
        auto d = make_tracker(s, model);
        const auto later =
            score_ball(d, s.frames, *s.world, [t_kick](double t) { return t >= t_kick + 0.1 && t < t_kick + 1.0; });
        r.later_pos.merge(later.pos_m);
        r.later_vel.merge(later.vel_mps);
    }
    return r;
}

void kick_table(bool quick) {
    std::printf(
        "\nKicked from rest (slides, then rolls), 8 kick instants spread over a frame period, worst of them in the "
        "first 100 ms:\nall instants (strict) / from the frame that brings the 1st, 2nd, 3rd detection showing the "
        "kick; the last instant\nthe velocity is off by > 0.5 m/s (from the kick); RMSE from 0.1 s to 1 s after the "
        "kick (slide, switch, roll)\n");
    std::printf("%-5s %-4s %-4s %-5s | %6s %5s | %6s %5s | %6s %5s | %6s %5s | %6s | %6s %5s\n", "decel", "kick",
                "spin", "model", "all_mm", "all_v", "1st_mm", "1st_v", "2nd_mm", "2nd_v", "3rd_mm", "3rd_v", "set_ms",
                "pos_mm", "vel");
    for (const double decel : kDecels) {
        if (quick && decel != 0.5) continue;
        for (const double speed : {3.0, 4.5, 6.0}) {
            for (const double spin : {0.0, 0.15}) {
                if (spin != 0.0 && speed != 4.5) continue;
                for (const bool model : {false, true}) {
                    const KickResult r = kick_row(decel, speed, spin, model);
                    std::printf("%-5.2f %-4.1f %-4.2f %-5s |", decel, speed, spin, model ? "yes" : "no");
                    for (int w = 0; w < 4; ++w) std::printf(" %6.1f %5.2f |", mm(r.pos[w].value), r.vel[w].value);
                    std::printf(" %6.0f | %6.2f %5.3f\n", r.settle.value * 1e3, mm(r.later_pos.value()),
                                r.later_vel.value());
                }
            }
        }
    }
}

void bounce_row(const char* name, const WorldScene& s, BallEventKind kind) {
    std::printf("%-44s", name);
    for (int w = 0; w < 3; ++w) {
        auto t = make_tracker(s, false);
        const auto r = w == 0 ? score_ball(t, s.frames, *s.world, after_events(*s.world, kind))
                              : score_ball(t, s.frames, *s.world, after_detections(*s.world, s.frames, kind, w));
        std::printf(" | %6.1f %5.2f", mm(r.worst_pos_m.value), r.worst_vel_mps.value);
    }
    std::printf("\n");
}

void bounce_table(bool quick) {
    std::printf(
        "\nBounces: worst error in the first 100 ms after the bounce (all instants / from the frame that brings the "
        "1st, 2nd\ndetection showing it)\n");
    std::printf("%-44s | %6s %5s | %6s %5s | %6s %5s\n", "scene", "all_mm", "all_v", "1st_mm", "1st_v", "2nd_mm",
                "2nd_v");
    for (const double decel : {0.35, 0.7}) {
        if (quick && decel != 0.35) continue;
        for (const double angle : {0.0, 30.0, 60.0}) {
            const WorldScene s = wall_scene({decel, 31, {}}, angle);
            char name[80];
            std::snprintf(name, sizeof name, "wall, 2.5 m/s at %2.0f deg, decel %.2f", angle, decel);
            bounce_row(name, s, BallEventKind::WallBounce);
        }
    }
    for (const auto& r : kRobotBounces) {
        bounce_row(r.name, robot_bounce_scene({0.5, 41, {}}, r.moving, r.offset), BallEventKind::RobotBounce);
    }
}

// The rows above are one run each; the same scenes over 24 seeds (noise, camera
// jitter and, for kicks, the kick's instant), as median / 90th percentile / worst.
void spread_table() {
    std::vector<double> settle, robot_v, robot_mm, moving_v, moving_mm, wall_v, wall_mm, wall_seen_v, robot_seen_v;
    std::vector<double> kick_mm[3], kick_mm_clear[3], kick_v[3];
    struct {
        int n = 0, fast = 0;
        double fastest_mps = 0.0;
    } lying;
    for (int seed = 1; seed <= 24; ++seed) {
        const auto u = static_cast<std::uint64_t>(seed);
        for (int i = 0; i < 3; ++i) {
            TargetResult r;
            add_targets(r, kick_scene({0.5, u, {}}, 3.0 + 1.5 * i, 0.0, (seed % 8) / 480.0), BallEventKind::Kick);
            kick_mm[i].push_back(mm(r.pos_first.value));
            kick_mm_clear[i].push_back(mm(r.pos_first_clear.value));
            kick_v[i].push_back(r.vel_apart.value);
        }
        const WorldScene k = kick_scene({0.5, u, {}}, 4.5, 0.0, (seed % 8) / 480.0);
        auto a = make_tracker(k, false);
        settle.push_back(settle_time(a, k.frames, *k.world, k.world->events().front().t_s, 0.5));
        // Before the kick: noise at the robot taken for a kick shows a speed for a frame.
        auto l = make_tracker(k, false);
        for (const Measurement& m : k.frames) {
            l.process(m.frame);
            const auto e = l.estimates().ball;
            if (l.latest_s() < 0.2 || l.latest_s() >= k.world->events().front().t_s || !e) continue;
            ++lying.n;
            if (e->vel_mps.norm() > 0.5) ++lying.fast;
            lying.fastest_mps = std::max(lying.fastest_mps, e->vel_mps.norm());
        }
        for (const bool moving : {false, true}) {
            const WorldScene r = robot_bounce_scene({0.5, u, {}}, moving, moving ? 0.0 : 0.05);
            auto t = make_tracker(r, false);
            const auto sc = score_ball(t, r.frames, *r.world, after_events(*r.world, BallEventKind::RobotBounce));
            (moving ? moving_v : robot_v).push_back(sc.worst_vel_mps.value);
            (moving ? moving_mm : robot_mm).push_back(mm(sc.worst_pos_m.value));
            auto ts = make_tracker(r, false);
            robot_seen_v.push_back(
                score_ball(ts, r.frames, *r.world, after_detections(*r.world, r.frames, BallEventKind::RobotBounce, 2))
                    .worst_vel_mps.value);
        }
        const WorldScene w = wall_scene({0.35, u, {}}, 30.0);
        auto tw = make_tracker(w, false);
        const auto sw = score_ball(tw, w.frames, *w.world, after_events(*w.world, BallEventKind::WallBounce));
        wall_v.push_back(sw.worst_vel_mps.value);
        wall_mm.push_back(mm(sw.worst_pos_m.value));
        auto ts = make_tracker(w, false);
        wall_seen_v.push_back(
            score_ball(ts, w.frames, *w.world, after_detections(*w.world, w.frames, BallEventKind::WallBounce, 2))
                .worst_vel_mps.value);
    }
    const auto row = [](const char* name, std::vector<double> v) {
        std::sort(v.begin(), v.end());
        std::printf("%-60s %8.2f %8.2f %8.2f\n", name, v[v.size() / 2], v[v.size() * 9 / 10], v.back());
    };
    std::printf("\nOver 24 seeds (median, 90th percentile, worst)\n");
    for (int i = 0; i < 3; ++i) {
        char name[80];
        std::snprintf(name, sizeof name, "kick %.1f m/s: worst position from the 1st detection [mm]", 3.0 + 1.5 * i);
        row(name, kick_mm[i]);
        std::snprintf(name, sizeof name, "kick %.1f m/s: ... from the 1st 2 cm off [mm]", 3.0 + 1.5 * i);
        row(name, kick_mm_clear[i]);
        std::snprintf(name, sizeof name, "kick %.1f m/s: ... velocity from 10 ms after that [m/s]", 3.0 + 1.5 * i);
        row(name, kick_v[i]);
    }
    row("kick 4.5 m/s: settle (velocity within 0.5 m/s) [ms]", [&] {
        std::vector<double> ms;
        for (const double x : settle) ms.push_back(x * 1e3);
        return ms;
    }());
    row("wall at 30 deg: worst position in 100 ms [mm]", wall_mm);
    row("wall at 30 deg: worst velocity in 100 ms [m/s]", wall_v);
    row("wall at 30 deg: worst velocity from the 2nd detection on [m/s]", wall_seen_v);
    row("standing robot, 5 cm off-centre: worst position [mm]", robot_mm);
    row("standing robot, 5 cm off-centre: worst velocity [m/s]", robot_v);
    row("robot driving at the ball: worst position [mm]", moving_mm);
    row("robot driving at the ball: worst velocity [m/s]", moving_v);
    row("both robots: worst velocity from the 2nd detection on [m/s]", robot_seen_v);
    std::printf(
        "ball lying at a robot, 0.2 s to the kick: %d of %d estimates faster than 0.5 m/s, the fastest %.2f m/s\n",
        lying.fast, lying.n, lying.fastest_mps);
}

// Kicks from rest, seed by seed: what the detections allow against what the tracker makes of
// them. The velocity counted from the first detection 10 ms or more after the first 2 cm off
// (as above): the Cramer-Rao bound of the detections exposed since the kick at that frame
// (their times alone), the worst error of the reference (kick_reference.hpp: the truth's own
// model, its deceleration, flat priors; the best the noise drawn allows) and the tracker's;
// then counted from the frame with which that bound reaches a third of the 0.5 m/s target
// (an efficient estimate exceeds it with 0.3 % chance per instant).
constexpr double kSigma_m = 0.003;
constexpr double kBoundTarget_mps = 0.5 / 3.0;

struct SeedKick {
    double bound_mps, tracker_mps, reference_mps, excess_mps, tracker_bound_mps, reference_bound_mps;
};

SeedKick seed_kick(std::uint64_t seed, double speed) {
    const WorldScene s = kick_scene({0.5, seed, {}}, speed, 0.0, static_cast<double>(seed % 8) / 480.0);
    const auto at10 =
        after_detections_apart(*s.world, s.frames, BallEventKind::Kick, kApart_s, 0.1, kShowsEventBeyondNoise_m);
    SeedKick k{};
    double latest = 0.0;
    for (std::size_t i = 0; i < s.frames.size(); ++i) {
        latest = std::max(latest, s.frames[i].frame.t_capture_s);
        if (!at10(i, latest)) continue;
        k.bound_mps = velocity_bound_at(*s.world, s.frames, BallEventKind::Kick, i, kSigma_m);
        break;
    }
    auto a = make_tracker(s, false);
    const auto r10 = score_kick_against_reference(a, s.frames, *s.world, at10, kSigma_m);
    auto b = make_tracker(s, false);
    const auto rb = score_kick_against_reference(
        b, s.frames, *s.world,
        after_velocity_bound(*s.world, s.frames, BallEventKind::Kick, kSigma_m, kBoundTarget_mps), kSigma_m);
    k.tracker_mps = r10.tracker_mps.value;
    k.reference_mps = r10.reference_mps.value;
    k.excess_mps = r10.excess_mps.value;
    k.tracker_bound_mps = rb.tracker_mps.value;
    k.reference_bound_mps = rb.reference_mps.value;
    return k;
}

void kick_seed_table() {
    std::printf(
        "\nKicks from rest over 24 seeds, worst velocity error in the first 100 ms [m/s]: from the 1st detection 10 ms "
        "after\nthe 1st 2 cm off: the Cramer-Rao bound there, the reference's (best possible) worst, the tracker's, "
        "the tracker's\nworst excess over the reference at one instant; from the frame with which the bound is <= "
        "0.5/3 m/s: reference, tracker\n");
    std::printf("%-6s %-5s | %6s %6s %6s %6s | %6s %6s\n", "seed", "kick", "bound", "ref", "trk", "excess", "ref_b",
                "trk_b");
    for (const double speed : {3.0, 4.5, 6.0}) {
        std::vector<SeedKick> all;
        for (std::uint64_t seed = 1; seed <= 24; ++seed) {
            all.push_back(seed_kick(seed, speed));
            const SeedKick& k = all.back();
            std::printf("%-6llu %-5.1f | %6.3f %6.3f %6.3f %6.3f | %6.3f %6.3f\n",
                        static_cast<unsigned long long>(seed), speed, k.bound_mps, k.reference_mps, k.tracker_mps,
                        k.excess_mps, k.reference_bound_mps, k.tracker_bound_mps);
        }
        const auto stat = [&](double SeedKick::*f, bool worst) {
            std::vector<double> v;
            for (const SeedKick& k : all) v.push_back(k.*f);
            std::sort(v.begin(), v.end());
            return worst ? v.back() : v[v.size() / 2];
        };
        for (const bool worst : {false, true}) {
            std::printf("%-6s %-5.1f | %6.3f %6.3f %6.3f %6.3f | %6.3f %6.3f\n", worst ? "max" : "median", speed,
                        stat(&SeedKick::bound_mps, worst), stat(&SeedKick::reference_mps, worst),
                        stat(&SeedKick::tracker_mps, worst), stat(&SeedKick::excess_mps, worst),
                        stat(&SeedKick::reference_bound_mps, worst), stat(&SeedKick::tracker_bound_mps, worst));
        }
    }
}

void vanish_row() {
    const WorldScene s = vanish_scene({0.5, 51, {}});
    auto t = make_tracker(s, false);
    const int frames = frames_to_find(t, s.frames, *s.world, 1.8, 0.02);
    std::printf(
        "\nVanished under a robot for 0.8 s, put down 1.7 m from where it was seen: within 20 mm at its %d. "
        "detection\n",
        frames);
}

void robot_table() {
    std::printf("\nRobots (sigma 3 mm, 0.01 rad), 4 cameras, after 0.5 s\n");
    std::printf("%-52s %8s %8s %6s %8s %9s %8s\n", "scene", "raw_mm", "pos_mm", "ratio", "vel_m/s", "theta_rad",
                "omega");
    for (const auto& scene : robot_scenes(61)) {
        tracker::Tracker t;
        const auto r = score_robot(t, scene.frames, scene.robot, 0.5);
        std::printf("%-52s %8.2f %8.2f %6.2f %8.3f %9.4f %8.3f\n", scene.name.c_str(), mm(r.raw_m.value()),
                    mm(r.pos_m.value()), r.pos_m.value() / r.raw_m.value(), r.vel_mps.value(), r.theta_rad.value(),
                    r.omega_radps.value());
    }
}

}  // namespace

int main(int argc, char** argv) {
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    rolling_table();
    target_table();
    kick_table(quick);
    bounce_table(quick);
    if (!quick) spread_table();
    if (!quick) kick_seed_table();
    vanish_row();
    robot_table();
    return 0;
}
