// The tracker against an independent truth (BallWorld: fine-step ball physics, not the
// tracker's model; 4 cameras with clock offsets, jitter, latency, occlusion; 3 mm
// noise). The targets where they are reachable; tests/bench/tracker_accuracy
// prints the whole sweep.
#include <algorithm>
#include <cmath>
#include <vector>

#include "kick_reference.hpp"
#include "world_scenarios.hpp"
#include "world_scoring.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;
using namespace rd::testkit;

namespace {

void check_rolling(double decel, bool model) {
    const WorldScene s = rolling_scene({decel, 3, {}});
    auto t = make_tracker(s, model);
    const auto r = score_ball(t, s.frames, *s.world, rolling_window(*s.world));
    CHECK(r.pos_m.n > 200);
    LONGS_EQUAL(0, r.frames_without_ball);
    CHECK(r.pos_m.value() <= 0.6 * r.raw_m.value());
    CHECK(r.vel_mps.value() <= 0.03);
}

// Within 20 mm all the time after the bounce (the target is 30; 15.6 mm here); within
// max_vel once a second detection has shown it (right at the contact a millisecond's
// difference is the whole jump in velocity).
void check_bounce(const WorldScene& s, BallEventKind kind, double max_vel) {
    auto a = make_tracker(s, false);
    const auto all = score_ball(a, s.frames, *s.world, after_events(*s.world, kind));
    CHECK(all.pos_m.n > 10);
    CHECK(all.worst_pos_m.value <= 0.02);
    auto b = make_tracker(s, false);
    const auto seen = score_ball(b, s.frames, *s.world, after_detections(*s.world, s.frames, kind, 2));
    CHECK(seen.pos_m.n > 5);
    CHECK(seen.worst_vel_mps.value <= max_vel);
}

}  // namespace

TEST_GROUP(WorldTracking){};

// Rolling at 0.2 and 1.0 m/s^2: learnt online, or taken from the vision's ball model.
TEST(WorldTracking, RollingAtAnyDecelerationBeatsTheRawNoise) {
    for (const double decel : {0.2, 1.0}) {
        check_rolling(decel, false);
        check_rolling(decel, true);
    }
}

// The velocity is within 0.5 m/s about 20 ms after the kick (the tracker cannot know of a
// kick before a camera shows the ball moved, nor its speed from one detection); then
// slide, switch and roll are followed.
TEST(WorldTracking, KickFromRestSlidesThenRolls) {
    std::vector<double> settle;
    for (int phase = 0; phase < 4; ++phase) {
        const WorldScene s = kick_scene({0.5, 5 + static_cast<std::uint64_t>(phase), {}}, 4.5, 0.0, phase / 240.0);
        const double t_kick = s.world->events().front().t_s;
        auto a = make_tracker(s, false);
        settle.push_back(settle_time(a, s.frames, *s.world, t_kick, 0.5));
        auto b = make_tracker(s, false);
        const auto later =
            score_ball(b, s.frames, *s.world, [t_kick](double t) { return t >= t_kick + 0.1 && t < t_kick + 1.0; });
        CHECK(later.pos_m.value() < 0.004);
        CHECK(later.vel_mps.value() < 0.08);
    }
    std::sort(settle.begin(), settle.end());
    CHECK(settle[1] <= 0.025);  // the median of four, from below
    CHECK(settle.back() <= 0.05);
}

// Kicks of 3, 4.5 and 6 m/s in 24 seeds (the noise, the cameras' jitter, the kick at 8
// instants over a frame period), counted from the frame that brings what shows the kick (no
// tracker can know of it sooner). The position within the 30 mm from the first
// detection 2 cm off where the ball lay (beyond the noise: world_scoring.hpp; 20.6 mm at worst
// here). The velocity within the 0.5 m/s from the frame with which the detections
// since the kick bound it to a third of that (after_velocity_bound: the Cramer-Rao bound from
// their times alone; 0.40 m/s at worst here): before, the noise drawn decides, not the tracker
// (next test).
namespace {

constexpr int kKickSeeds = 24;
constexpr double kSigma_m = 0.003;

WorldScene kick_seed(int seed, double speed) {
    return kick_scene({0.5, static_cast<std::uint64_t>(seed), {}}, speed, 0.0, (seed % 8) / 480.0);
}

}  // namespace

TEST(WorldTracking, KickFromRestOnceTheCamerasShowIt) {
    for (const double speed : {3.0, 4.5, 6.0}) {
        for (int seed = 1; seed <= kKickSeeds; ++seed) {
            const WorldScene s = kick_seed(seed, speed);
            auto a = make_tracker(s, false);
            const auto first =
                score_ball(a, s.frames, *s.world,
                           after_detections(*s.world, s.frames, BallEventKind::Kick, 1, 0.1, kShowsEventBeyondNoise_m));
            CHECK(first.pos_m.n > 15);
            CHECK(first.worst_pos_m.value <= 0.03);
            auto b = make_tracker(s, false);
            const auto bounded =
                score_ball(b, s.frames, *s.world,
                           after_velocity_bound(*s.world, s.frames, BallEventKind::Kick, kSigma_m, 0.5 / 3.0));
            CHECK(bounded.pos_m.n > 10);
            CHECK(bounded.worst_vel_mps.value <= 0.5);
        }
    }
}

// From the first detection 10 ms after the first 2 cm off, where two or three detections bound
// the velocity to 0.11-0.37 m/s: 0.5 m/s is not met in every seed by any estimate (the best
// the detections allow, kick_reference.hpp, is 0.89 m/s off in seed 14, where one detection
// drew 3.2 sigma). There the tracker is held to that best estimate: never more than 0.2 m/s
// worse at any instant (0.13 at worst here), and within 0.5 m/s in most seeds.
TEST(WorldTracking, KickFromRestNoWorseThanTheDetectionsAllow) {
    for (const double speed : {3.0, 4.5, 6.0}) {
        std::vector<double> worst;
        for (int seed = 1; seed <= kKickSeeds; ++seed) {
            const WorldScene s = kick_seed(seed, speed);
            auto t = make_tracker(s, false);
            const auto r = score_kick_against_reference(
                t, s.frames, *s.world,
                after_detections_apart(*s.world, s.frames, BallEventKind::Kick, 0.01, 0.1, kShowsEventBeyondNoise_m),
                kSigma_m);
            CHECK(r.n > 10);
            CHECK(r.excess_mps.value <= 0.2);
            worst.push_back(r.tracker_mps.value);
        }
        std::sort(worst.begin(), worst.end());
        CHECK(worst[kKickSeeds * 3 / 4] <= 0.5);  // the third quartile
    }
}

// Straight in and at 30 degrees, on two carpets, 8 seeds each.
TEST(WorldTracking, BounceOffTheWall) {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        check_bounce(wall_scene({0.35, seed, {}}, 0.0), BallEventKind::WallBounce, 0.4);
        check_bounce(wall_scene({0.7, seed, {}}, 30.0), BallEventKind::WallBounce, 0.4);
    }
}

// A robot's restitution and where it is are less certain than a wall's: the 0.5 m/s
// from the second detection (0.44 at worst here, off the driving robot), in 24 seeds.
TEST(WorldTracking, BounceOffRobotsStandingOrDriving) {
    for (std::uint64_t seed = 1; seed <= 24; ++seed) {
        check_bounce(robot_bounce_scene({0.5, seed, {}}, false, 0.05), BallEventKind::RobotBounce, 0.5);
        check_bounce(robot_bounce_scene({0.5, seed, {}}, true, 0.0), BallEventKind::RobotBounce, 0.5);
    }
}

// Hidden under a robot for 0.8 s and put down 1.7 m away: found at once.
TEST(WorldTracking, VanishedBallIsFoundAgainWithinTwoFrames) {
    const WorldScene s = vanish_scene({0.5, 11, {}});
    auto t = make_tracker(s, false);
    const int found = frames_to_find(t, s.frames, *s.world, 1.8, 0.02);
    CHECK(found >= 1);
    CHECK(found <= 2);
}

// Circling is followed closely; straight driving stays as good as with constant velocity.
TEST(WorldTracking, RobotsCirclingAndStraight) {
    const auto scenes = robot_scenes(13);
    for (const auto& scene : scenes) {
        tracker::Tracker t;
        const auto r = score_robot(t, scene.frames, scene.robot, 0.5);
        CHECK(r.pos_m.n > 500);
        const bool braking = scene.name.find("braking") != std::string::npos;
        CHECK(r.pos_m.value() <= (braking ? 1.05 : 0.75) * r.raw_m.value());
        CHECK(r.vel_mps.value() <= (braking ? 0.13 : 0.07));
        CHECK(r.theta_rad.value() <= 0.012);
    }
}
