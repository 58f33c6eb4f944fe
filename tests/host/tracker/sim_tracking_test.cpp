// The tracker against the built-in simulator's ground truth (Bullet, the simulator's
// SSL-Vision decoded from its bytes): not the tracker's model. The targets;
// tests/bench/tracker_sim_accuracy prints the whole sweep.
#include <algorithm>
#include <cmath>

#include "sim_ball_scenes.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;
using namespace rd::testkit;

TEST_GROUP(SimTracking){};

TEST(SimTracking, RollingBeatsTheRawNoise) {
    for (const double decel : {0.2, 1.0}) {
        const SimBallScene s = sim_rolling_scene({decel, 0.003, 5}, {-3.5, -2.0},
                                                 Eigen::Vector2d(0.85, 0.53).normalized() * 2.0, 2.0 / decel);
        auto t = sim_tracker(s);
        const auto r =
            score_sim(t, s, [&s](double at) { return at >= 0.6 && s.truth_at(at).vel_mps.head<2>().norm() >= 0.1; });
        CHECK(r.pos_m.n > 200);
        LONGS_EQUAL(0, r.frames_without_ball);
        CHECK(r.pos_m.value() <= 0.6 * r.raw_m.value());
        CHECK(r.vel_mps.value() <= 0.03);
        LONGS_EQUAL(0, t.ball_stats().chips);
    }
}

// Kicked from rest at 3 and 6 m/s, at 4 instants across a frame period: within 30 mm all
// the 100 ms (the simulator's cameras expose together, so no frame comes between the kick
// and the first that shows it); the velocity within 0.4 m/s from the third frame that shows
// the kick (33 ms: one frame gives no speed, two give it to 0.2 m/s, one sigma; worst of these
// 0.31); then slide and roll followed.
TEST(SimTracking, KickFromRest) {
    for (const double speed : {3.0, 6.0}) {
        for (int phase = 0; phase < 4; ++phase) {
            const double t_kick = 1.0 + 0.004 * phase;
            const SimBallScene s =
                sim_kick_scene({0.35, 0.003, 60 + static_cast<std::uint64_t>(phase)}, {speed, 0.0, 0.0}, t_kick, 2.2);
            auto a = sim_tracker(s);
            const auto all = score_sim(a, s, [t_kick](double t) { return t >= t_kick && t < t_kick + 0.1; });
            CHECK(all.pos_m.n > 15);
            CHECK(all.worst_pos_m <= 0.03);
            auto b = sim_tracker(s);
            const auto seen = score_sim(b, s, sim_after_kick_seen(s, 3));
            CHECK(seen.pos_m.n > 10);
            CHECK(seen.worst_vel_mps <= 0.4);
            auto c = sim_tracker(s);
            const auto later = score_sim(c, s, [t_kick](double t) { return t >= t_kick + 0.1 && t < t_kick + 1.0; });
            CHECK(later.pos_m.value() <= 0.004);
            CHECK(later.vel_mps.value() <= 0.08);
            LONGS_EQUAL(0, c.ball_stats().chips);
        }
    }
}

// The sweep tracker_sim_accuracy prints: kicked at 3, 4.5 and 6 m/s at 8 instants across a
// frame period. The worst velocity from the 2nd frame that shows the kick (0.14/0.20/0.21
// m/s with gcc's noise draws, 0.34/0.35/0.28 with clang's; the kick's fit had settled at its
// least speed behind a detection that still showed the ball lying, 0.33/0.51/0.69) and from
// the 3rd (0.14/0.14/0.16, clang 0.15/0.15/0.15); the RMSE 0.1 to 1 s after (1.70/1.82/2.03
// mm, 0.034/0.043/0.046 m/s; clang the same within 0.05 mm).
TEST(SimTracking, KickFromRestAtEightInstantsOfAFramePeriod) {
    for (const double speed : {3.0, 4.5, 6.0}) {
        Rmse later_pos;
        Rmse later_vel;
        for (int phase = 0; phase < 8; ++phase) {
            const double t_kick = 1.0 + 0.002 * phase;
            const SimBallScene s =
                sim_kick_scene({0.35, 0.003, 20 + static_cast<std::uint64_t>(phase)}, {speed, 0.0, 0.0}, t_kick, 2.2);
            auto a = sim_tracker(s);
            CHECK(score_sim(a, s, [t_kick](double t) { return t >= t_kick && t < t_kick + 0.1; }).worst_pos_m <= 0.01);
            auto b = sim_tracker(s);
            CHECK(score_sim(b, s, sim_after_kick_seen(s, 2)).worst_vel_mps <= 0.45);
            auto c = sim_tracker(s);
            CHECK(score_sim(c, s, sim_after_kick_seen(s, 3)).worst_vel_mps <= 0.25);
            auto d = sim_tracker(s);
            const auto later = score_sim(d, s, [t_kick](double t) { return t >= t_kick + 0.1 && t < t_kick + 1.0; });
            later_pos.merge(later.pos_m);
            later_vel.merge(later.vel_mps);
        }
        CHECK(later_pos.value() <= 0.0025);
        CHECK(later_vel.value() <= 0.06);
    }
}

// A chip is recognised within 0.15 s, followed through the air (floor plan and height), its
// landing point predicted half-way within 5 cm, and the hops after it followed. The kicker
// stands 5 cm back: a ball lying at a robot's flat front is inside the circle the tracker
// takes the robot for, and the tracker's bounce model throws it out (a false kick at rest
// that can spoil the chip's start; the README's tracker notes).
TEST(SimTracking, ChipKickFlightAndLanding) {
    const double a = 3.14159265358979323846 / 4.0;
    for (const double speed : {3.0, 5.0}) {
        const double t_kick = 1.0;
        const SimBallScene s =
            sim_kick_scene({0.35, 0.003, 70, 0.05}, {speed * std::cos(a), 0.0, speed * std::sin(a)}, t_kick, 3.5);
        CHECK(!s.touchdowns.empty());
        const double t_land = s.touchdowns.front().t_s;
        auto f = sim_tracker(s);
        const auto flight = score_sim(f, s, [=](double t) { return t >= t_kick + 0.15 && t < t_land; });
        CHECK(flight.pos_m.n > 20);
        LONGS_EQUAL(0, flight.frames_without_ball);
        CHECK(flight.pos_m.value() <= 0.02);
        CHECK(flight.height_m.value() <= 0.03);
        LONGS_EQUAL(1, f.ball_stats().chips);
        auto l = sim_tracker(s);
        const double landing = landing_error_m(l, s, 0.5 * (t_kick + t_land));
        CHECK(landing >= 0.0);
        CHECK(landing <= 0.05);
        auto h = sim_tracker(s);
        const auto hops = score_sim(h, s, [=](double t) { return t >= t_land && t < t_kick + 2.0; });
        CHECK(hops.pos_m.value() <= 0.01);
    }
}
