// Tracker accuracy against the built-in simulator's ground truth (tests/host/support/
// sim_ball_scenes.hpp: the ball on Bullet with the simulator's floor, flight and hop
// models, seen through its SSL-Vision, 4 cameras at 60 Hz, sigma 3 mm, decoded from the
// bytes): rolling, straight kicks and chip kicks from rest, as issue 11 asks. Not a timing
// benchmark: a report. The thresholds live in tests/host/tracker/sim_tracking_test.cpp.
//   tracker_sim_accuracy
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim_ball_scenes.hpp"

namespace {

using namespace rd;
using namespace rd::testkit;

double mm(double m) { return m * 1e3; }

void rolling_table() {
    std::printf("Simulator truth, rolling (>= 0.6 s after the ball was put down at 2 m/s, >= 0.1 m/s): RMSE\n");
    std::printf("%-8s %8s %8s %6s %8s\n", "decel", "raw_mm", "pos_mm", "ratio", "vel_m/s");
    for (const double decel : {0.2, 0.35, 0.7, 1.0}) {
        const SimBallScene s =
            sim_rolling_scene({decel, 0.003, 3}, {-3.5, -2.0}, Eigen::Vector2d(0.85, 0.53).normalized() * 2.0,
                              std::min(6.0, 2.0 / decel));
        auto t = sim_tracker(s);
        const auto r = score_sim(t, s, [&s](double at) {
            const auto b = s.truth_at(at);
            return at >= 0.6 && b.vel_mps.head<2>().norm() >= 0.1;
        });
        std::printf("%-8.2f %8.2f %8.2f %6.2f %8.3f\n", decel, mm(r.raw_m.value()), mm(r.pos_m.value()),
                    r.pos_m.value() / r.raw_m.value(), r.vel_mps.value());
    }
}

void kick_table() {
    std::printf(
        "\nSimulator truth, straight kicks from rest, 8 kick instants over a frame period, worst of them in the first "
        "100 ms:\nall instants (strict) / from the first frame that shows the kick / the second / the third; RMSE "
        "0.1-1 s after\n");
    std::printf("%-6s | %8s %8s | %8s %8s | %8s %8s | %8s %8s | %7s %7s | %5s\n", "kick", "all_mm", "all_v", "1st_mm",
                "1st_v", "2nd_mm", "2nd_v", "3rd_mm", "3rd_v", "pos_mm", "vel", "chips");
    for (const double speed : {3.0, 4.5, 6.0}) {
        double worst[8] = {};
        Rmse later_pos;
        Rmse later_vel;
        std::uint64_t chips = 0;
        for (int phase = 0; phase < 8; ++phase) {
            const double t_kick = 1.0 + 0.002 * phase;
            const SimBallScene s =
                sim_kick_scene({0.35, 0.003, 20 + static_cast<std::uint64_t>(phase)}, {speed, 0.0, 0.0}, t_kick, 2.2);
            const std::function<bool(double)> windows[] = {
                [t_kick](double t) { return t >= t_kick && t < t_kick + 0.1; }, sim_after_kick_seen(s, 1),
                sim_after_kick_seen(s, 2), sim_after_kick_seen(s, 3)};
            for (int w = 0; w < 4; ++w) {
                auto t = sim_tracker(s);
                const auto r = score_sim(t, s, windows[w]);
                worst[2 * w] = std::max(worst[2 * w], r.worst_pos_m);
                worst[2 * w + 1] = std::max(worst[2 * w + 1], r.worst_vel_mps);
            }
            auto t = sim_tracker(s);
            const auto later = score_sim(t, s, [t_kick](double at) { return at >= t_kick + 0.1 && at < t_kick + 1.0; });
            later_pos.merge(later.pos_m);
            later_vel.merge(later.vel_mps);
            chips += t.ball_stats().chips;
        }
        std::printf("%-6.1f | %8.1f %8.2f | %8.1f %8.2f | %8.1f %8.2f | %8.1f %8.2f | %7.2f %7.3f | %5llu\n", speed,
                    mm(worst[0]), worst[1], mm(worst[2]), worst[3], mm(worst[4]), worst[5], mm(worst[6]), worst[7],
                    mm(later_pos.value()), later_vel.value(), static_cast<unsigned long long>(chips));
    }
}

void chip_table(double clearance) {
    std::printf(
        "\nSimulator truth, chip kicks from rest (the kicker %.0f cm back), 4 kick instants over a frame period, worst "
        "of them: position\n(floor plan) in the first 100 ms (all instants / from the first frame that shows it), RMSE "
        "from 0.1 s to the first "
        "touchdown\n(position, height), landing point predicted 0.15 s after the kick and half-way, RMSE over the hops "
        "after it\n",
        clearance * 100.0);
    std::printf("%-14s %6s | %8s %8s | %7s %7s | %8s %8s | %7s\n", "kick", "flight", "all_mm", "1st_mm", "pos_mm",
                "h_mm", "land15_mm", "land_mid", "hops_mm");
    const struct { double speed, angle_deg; } chips[] = {{3.0, 45.0}, {4.0, 45.0}, {5.0, 30.0}, {5.0, 63.4}};
    for (const auto& c : chips) {
        const double a = c.angle_deg * 3.14159265358979323846 / 180.0;
        const Eigen::Vector3d kick(c.speed * std::cos(a), 0.0, c.speed * std::sin(a));
        double worst_all = 0.0;
        double worst_first = 0.0;
        double land_early = 0.0;
        double land_mid = 0.0;
        Rmse flight_pos;
        Rmse flight_h;
        Rmse hops;
        double flight_s = 0.0;
        for (int phase = 0; phase < 4; ++phase) {
            const double t_kick = 1.0 + 0.004 * phase;
            const SimBallScene s =
                sim_kick_scene({0.35, 0.003, 40 + static_cast<std::uint64_t>(phase), clearance}, kick, t_kick, 3.5);
            if (s.touchdowns.empty()) continue;
            const double t_land = s.touchdowns.front().t_s;
            flight_s = t_land - t_kick;
            {
                auto t = sim_tracker(s);
                worst_all = std::max(worst_all, score_sim(t, s, [t_kick](double at) {
                                                    return at >= t_kick && at < t_kick + 0.1;
                                                }).worst_pos_m);
            }
            {
                auto t = sim_tracker(s);
                worst_first = std::max(worst_first, score_sim(t, s, sim_after_kick_seen(s, 1)).worst_pos_m);
            }
            {
                auto t = sim_tracker(s);
                const auto r = score_sim(t, s, [=](double at) { return at >= t_kick + 0.1 && at < t_land; });
                flight_pos.merge(r.pos_m);
                flight_h.merge(r.height_m);
            }
            {
                auto t = sim_tracker(s);
                const auto r = score_sim(t, s, [=](double at) { return at >= t_land && at < t_kick + 2.0; });
                hops.merge(r.pos_m);
            }
            const auto landing = [&](double at) {
                auto t = sim_tracker(s);
                const double e = landing_error_m(t, s, at);
                return e < 0.0 ? 9.999 : e;  // none predicted: shown as 9999 mm
            };
            land_early = std::max(land_early, landing(t_kick + 0.15));
            land_mid = std::max(land_mid, landing(0.5 * (t_kick + t_land)));
        }
        char name[32];
        std::snprintf(name, sizeof name, "%.1f m/s %4.1f deg", c.speed, c.angle_deg);
        std::printf("%-14s %5.2fs | %8.1f %8.1f | %7.1f %7.1f | %8.1f %8.1f | %7.1f\n", name, flight_s, mm(worst_all),
                    mm(worst_first), mm(flight_pos.value()), mm(flight_h.value()), mm(land_early), mm(land_mid),
                    mm(hops.value()));
    }
}

}  // namespace

int main() {
    rolling_table();
    kick_table();
    chip_table(0.05);
    chip_table(0.0);
    return 0;
}
