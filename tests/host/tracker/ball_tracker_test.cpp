// The ball model (slide, switch, roll, bounces) by hand, and the track's logic: birth,
// outliers, kicks followed at once, a near outlier costing one frame, death. Accuracy
// against an independent truth is in world_tracking_test.cpp.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "rd/tracker/ball_flight.hpp"
#include "rd/tracker/ball_motion.hpp"
#include "rd/tracker/tracker.hpp"
#include "synthetic.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;
using namespace rd::tracker;
using testkit::Truth;

namespace {

// At rest until t_kick = 1 s, then moving at 5 m/s (a straight line: the track logic
// needs no physics to be checked).
Truth kicked(double t) {
    Truth truth;
    const double moving = std::max(0.0, t - 1.0);
    truth.ball_m = Eigen::Vector2d(-1.0 + 5.0 * moving, 0.5 - 1.0 * moving);
    truth.ball_vel_mps = moving > 0.0 ? Eigen::Vector2d(5.0, -1.0) : Eigen::Vector2d(0.0, 0.0);
    return truth;
}

}  // namespace

TEST_GROUP(BallMotion){};

TEST(BallMotion, RollBallStopsUnderFriction) {
    const auto m = roll_ball({0.0, 0.0}, {1.0, 0.0}, 10.0, 0.5);
    // Stops after 2 s having travelled v^2 / 2a = 1 m; stays there.
    DOUBLES_EQUAL(1.0, m.pos_m.x(), 1e-12);
    DOUBLES_EQUAL(0.0, m.vel_mps.norm(), 1e-12);
    const auto half = roll_ball({0.0, 0.0}, {1.0, 0.0}, 1.0, 0.5);
    DOUBLES_EQUAL(0.75, half.pos_m.x(), 1e-12);
    DOUBLES_EQUAL(0.5, half.vel_mps.x(), 1e-12);
}

// Kicked without spin at 4 m/s: slides at 3 m/s^2 until 4 * 5/7 m/s (after 0.381 s),
// then rolls at 0.5 m/s^2.
TEST(BallMotion, SlidesThenRollsAtTheSwitchSpeed) {
    BallParams p;
    p.slide_decel_mps2 = 3.0;
    p.roll_decel_mps2 = 0.5;
    const BallKinematics kick{{0.0, 0.0}, {4.0, 0.0}, {0.0, 0.0}};
    MotionReport report;
    const auto sliding = propagate(kick, 0.0, 0.2, p, {}, {}, &report);
    DOUBLES_EQUAL(4.0 - 3.0 * 0.2, sliding.vel_mps.x(), 1e-9);
    DOUBLES_EQUAL(4.0 * 0.2 - 0.5 * 3.0 * 0.04, sliding.pos_m.x(), 1e-9);
    CHECK(sliding.sliding());
    CHECK_FALSE(report.started_rolling);
    const double v_switch = 4.0 * 5.0 / 7.0;
    const double t_switch = (4.0 - v_switch) / 3.0;
    const auto rolling = propagate(kick, 0.0, t_switch + 1.0, p, {}, {}, &report);
    CHECK(report.started_rolling);
    CHECK_FALSE(rolling.sliding());
    DOUBLES_EQUAL(v_switch - 0.5 * 1.0, rolling.vel_mps.x(), 1e-9);
    const double x_switch = 4.0 * t_switch - 0.5 * 3.0 * t_switch * t_switch;
    DOUBLES_EQUAL(x_switch + v_switch - 0.25, rolling.pos_m.x(), 1e-9);
    // A ball rolling already (spin matched) only rolls.
    const auto rolled = propagate({{0.0, 0.0}, {2.0, 0.0}, {2.0, 0.0}}, 0.0, 1.0, p);
    DOUBLES_EQUAL(1.5, rolled.vel_mps.x(), 1e-9);
}

// Into the +x wall at 2 m/s: back at -e * 2, and sliding (its forward spin is left).
TEST(BallMotion, BouncesOffTheWallAndSlidesAfter) {
    BallParams p;
    p.roll_decel_mps2 = 0.0;
    p.wall_restitution = 0.5;
    Walls w;
    w.x_m = 6.3;
    w.y_m = 4.8;
    MotionReport report;
    const auto b = propagate({{6.0, 1.0}, {2.0, 0.0}, {2.0, 0.0}}, 0.0, 0.2, p, w, {}, &report);
    CHECK(report.bounced);
    CHECK(b.vel_mps.x() < 0.0);
    CHECK(b.sliding());
    CHECK(b.pos_m.x() < 6.3 - p.radius_m);
    // Inside the goal the back wall is nearer.
    w.goal_line_x_m = 6.0;
    w.goal_half_width_m = 0.9;
    w.goal_back_x_m = 6.18;
    const auto in_goal = propagate({{6.05, 0.0}, {1.0, 0.0}, {1.0, 0.0}}, 0.0, 0.2, p, w, {}, &report);
    CHECK(in_goal.vel_mps.x() < 0.0);
    CHECK(in_goal.pos_m.x() < 6.18);
}

// A robot driving at the ball: the bounce is off the robot where it is at that moment.
TEST(BallMotion, BouncesOffAMovingRobot) {
    BallParams p;
    p.roll_decel_mps2 = 0.0;
    p.slide_decel_mps2 = 0.0;  // the speed just after the bounce, kept
    p.robot_restitution = 0.5;
    const Obstacle robot{{1.0, 0.0}, {-1.0, 0.0}, 0.09, 0.0, std::nullopt, std::nullopt};
    const auto b = propagate({{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}}, 0.0, 0.6, p, {}, std::span(&robot, 1));
    // Closing at 2 m/s from 1 - 0.1115 m: contact after 0.444 s; relative speed after -1 m/s.
    DOUBLES_EQUAL(-1.0 - 0.5 * 2.0, b.vel_mps.x(), 1e-9);
    const double t_contact = (1.0 - 0.09 - p.radius_m) / 2.0;
    DOUBLES_EQUAL(t_contact, 0.444, 0.002);
    CHECK(b.pos_m.x() < 1.0 - 1.0 * 0.6 - 0.09);  // ahead of the robot, going back faster than it
}

// A ball lying 2 mm in front of a robot's flat front is outside the robot, though inside its
// circle: a robot creeping at it (its estimate's noise) does not throw it out to the circle.
TEST(BallMotion, ABallAtTheFlatFrontIsOutsideTheRobot) {
    BallParams p;
    constexpr double kFront = 0.0633;
    Obstacle robot{{0.0, 0.0}, {0.03, 0.0}, 0.09, 0.0, 0.0, kFront};  // facing +x, creeping at the ball
    const BallKinematics lying{{kFront + p.radius_m + 0.002, 0.0}, {0.0, 0.0}, {0.0, 0.0}};
    MotionReport report;
    const auto b = propagate(lying, 0.0, 0.017, p, {}, std::span(&robot, 1), &report);
    CHECK_FALSE(report.bounced);
    DOUBLES_EQUAL(0.0, (b.pos_m - lying.pos_m).norm(), 1e-12);
    // The same robot taken as round: the ball is 25 mm inside it and thrown out.
    robot.front_m.reset();
    const auto round = propagate(lying, 0.0, 0.017, p, {}, std::span(&robot, 1), &report);
    CHECK(report.bounced);
    CHECK(round.pos_m.x() > 0.09 + p.radius_m);
}

// The outline: the front face (its normal the heading), the circle beside and behind it,
// the front's corners between.
TEST(BallMotion, TheRobotsOutlineIsACircleCutByItsFront) {
    const Obstacle robot{{1.0, 2.0}, {0.0, 0.0}, 0.09, 0.0, 0.5 * std::numbers::pi, 0.06};  // facing +y
    const Eigen::Vector2d at = robot.pos_m;
    const OutlineGap front = outline_gap(robot, at, at + Eigen::Vector2d(0.01, 0.08));
    DOUBLES_EQUAL(0.02, front.gap_m, 1e-12);
    DOUBLES_EQUAL(1.0, front.normal.y(), 1e-12);
    const OutlineGap inside = outline_gap(robot, at, at + Eigen::Vector2d(0.0, 0.05));
    DOUBLES_EQUAL(-0.01, inside.gap_m, 1e-12);  // out through the front, the shallower way
    DOUBLES_EQUAL(1.0, inside.normal.y(), 1e-12);
    const OutlineGap behind = outline_gap(robot, at, at + Eigen::Vector2d(0.0, -0.1));
    DOUBLES_EQUAL(0.01, behind.gap_m, 1e-12);
    DOUBLES_EQUAL(-1.0, behind.normal.y(), 1e-12);
    const Eigen::Vector2d corner(std::sqrt(0.09 * 0.09 - 0.06 * 0.06), 0.06);
    const OutlineGap off_corner = outline_gap(robot, at, at + corner + Eigen::Vector2d(0.0, 0.03));
    DOUBLES_EQUAL(0.03, off_corner.gap_m, 1e-12);
    DOUBLES_EQUAL(1.0, off_corner.normal.y(), 1e-12);
    const OutlineGap diagonal = outline_gap(robot, at, at + corner + Eigen::Vector2d(0.02, 0.02));
    DOUBLES_EQUAL(std::sqrt(0.0008), diagonal.gap_m, 1e-12);
    DOUBLES_EQUAL(std::sqrt(0.5), diagonal.normal.x(), 1e-12);
}

TEST_GROUP(BallTracker){};

namespace {

// A robot at the origin facing +x, its flat front (the simulator's) 63.3 mm ahead, the ball
// lying 2 mm in front of it until it is kicked along +x at 3 m/s at 1.003 s (sliding at 3 m/s^2).
constexpr double kFront_m = 0.0633;
constexpr double kKickAt_s = 1.003;
Truth kicked_from_the_front(double t) {
    Truth truth;
    const double tau = std::max(0.0, t - kKickAt_s);
    truth.ball_m = Eigen::Vector2d(kFront_m + 0.0215 + 0.002 + 3.0 * tau - 1.5 * tau * tau, 0.0);
    truth.ball_vel_mps = Eigen::Vector2d(tau > 0.0 ? 3.0 - 3.0 * tau : 0.0, 0.0);
    truth.robots = {{vision::TeamColor::Blue, 1, {0.0, 0.0}, 0.0}};
    return truth;
}

struct FrontKick {
    double worst_rest_m = 0.0;   // the ball lying, 0.3 s on: worst position error
    double worst_vel_mps = 0.0;  // from the 2nd detection that shows the kick, 0.1 s long
};

FrontKick track_front_kick(double center_to_dribbler_m) {
    testkit::SensorConfig sensor;
    sensor.seed = 7;
    const auto ms = testkit::observe(kicked_from_the_front, testkit::single_camera(), sensor, 0.0, 1.2);
    TrackerConfig config;
    config.robot.center_to_dribbler_m = center_to_dribbler_m;
    Tracker tracker(config);
    FrontKick out;
    int shown = 0;
    for (const auto& m : ms) {
        tracker.process(m.frame);
        const auto e = tracker.estimates().ball;
        if (!e) continue;
        const double t = m.frame.t_capture_s;
        if (t >= 0.3 && t < kKickAt_s)
            out.worst_rest_m = std::max(out.worst_rest_m, (e->pos_m - *m.truth.ball_m).norm());
        if (t > kKickAt_s && ++shown >= 2 && t < kKickAt_s + 0.1)
            out.worst_vel_mps = std::max(out.worst_vel_mps, (e->vel_mps - *m.truth.ball_vel_mps).norm());
    }
    return out;
}

}  // namespace

// A ball lying against a robot's flat front is not inside the robot: the robot's noisy
// velocity does not push it about (taken as round, the robot throws it out to its circle's
// edge, 25 mm: 29.5 mm off), and its kick is followed from the second detection (0.36 m/s
// off; 0.52 round).
TEST(BallTracker, ABallAtARobotsFlatFrontStaysPutAndItsKickIsCaught) {
    const FrontKick flat = track_front_kick(kFront_m);
    CHECK(flat.worst_rest_m < 0.008);
    CHECK(flat.worst_vel_mps < 0.5);
}

// Born from two consistent detections; a lone one is not a ball.
TEST(BallTracker, BornFromTwoDetectionsAndDiesAfterTheTimeout) {
    const auto ms = testkit::observe(kicked, testkit::single_camera(), {}, 0.0, 0.5);
    Tracker tracker;
    tracker.process(ms[0].frame);
    CHECK_FALSE(tracker.estimates().ball.has_value());
    tracker.process(ms[1].frame);
    CHECK(tracker.estimates().ball.has_value());
    DOUBLES_EQUAL(0.0, (tracker.estimates().ball->pos_m - *ms[1].truth.ball_m).norm(), 0.01);
    vision::DetectionFrame empty = ms.back().frame;
    empty.balls.clear();
    empty.t_capture_s += tracker.config().ball.timeout_s + 0.01;
    tracker.process(empty);
    CHECK_FALSE(tracker.estimates().ball.has_value());
}

TEST(BallTracker, SingleFarOutlierChangesNothing) {
    auto ms = testkit::observe(kicked, testkit::single_camera(), {}, 0.0, 0.8);
    ms[30].frame.balls = {{{1.0, -1.5}, 0.9}};  // 2 m away: out of any reach in 17 ms
    Tracker tracker;
    for (const auto& m : ms) tracker.process(m.frame);
    const auto clean_ms = testkit::observe(kicked, testkit::single_camera(), {}, 0.0, 0.8);
    Tracker clean;
    for (const auto& m : clean_ms) clean.process(m.frame);
    CHECK((tracker.estimates().ball->pos_m - clean.estimates().ball->pos_m).norm() < 1e-4);
    LONGS_EQUAL(1, tracker.ball_stats().rejected);
    LONGS_EQUAL(0, tracker.ball_stats().challenges - clean.ball_stats().challenges);
}

// A detection 5 cm off a ball at rest could be a kick: it is shown for one frame, and
// dropped as soon as the next detection agrees with the ball at rest.
TEST(BallTracker, NearOutlierCostsOneFrame) {
    auto ms = testkit::observe(kicked, testkit::single_camera(), {}, 0.0, 0.8);
    ms[30].frame.balls[0].pos_m += Eigen::Vector2d(0.05, 0.0);
    Tracker tracker;
    for (std::size_t k = 0; k <= 30; ++k) tracker.process(ms[k].frame);
    CHECK(tracker.estimates().ball->pos_m.x() > -0.96);  // followed at once
    tracker.process(ms[31].frame);
    DOUBLES_EQUAL(-1.0, tracker.estimates().ball->pos_m.x(), 0.005);  // back on the ball
    CHECK(tracker.estimates().ball->vel_mps.norm() < 0.1);
}

// Kicked from rest: the estimate follows from the first detection that shows it (a new
// track's position is its few detections, noise and all), and is within 0.5 m/s from
// the third.
TEST(BallTracker, KickIsFollowedAtOnce) {
    const auto ms = testkit::observe(kicked, testkit::single_camera(), {}, 0.0, 2.0);
    Tracker tracker;
    int seen = 0;
    for (const auto& m : ms) {
        tracker.process(m.frame);
        if (m.frame.t_capture_s <= 1.0) continue;
        ++seen;
        const auto e = tracker.estimates().ball;
        const double pos = (e->pos_m - *m.truth.ball_m).norm();
        const double vel = (e->vel_mps - *m.truth.ball_vel_mps).norm();
        CHECK(pos < (seen <= 2 ? 0.015 : 0.008));
        if (seen >= 3) CHECK(vel < 0.5);
    }
    LONGS_EQUAL(1, tracker.ball_stats().challenges - 1);  // the birth, and the kick
}

// A kick whose first detection noise put sideways (not away from the robot: a hidden
// challenger, no kick) is the robot's kick once the next detection shows the ball leaving
// it: fitted along its heading, not along the line through that first detection.
TEST(BallTracker, AKickWhoseFirstJumpLookedSidewaysIsStillTheRobotsKick) {
    BallTracker tracker{BallConfig{}};
    const Obstacle robot{{0.0, 0.0}, {0.0, 0.0}, 0.09, 0.0, 0.0, std::nullopt};  // facing +x, round
    const Eigen::Vector2d rest(0.09 + 0.0215 + 0.002, 0.0);
    constexpr double kSpeed = 3.0;
    constexpr double kSlide = 3.4;
    constexpr double kKick_s = 0.5021;
    const auto at = [&](double t) {
        const double tau = std::max(0.0, t - kKick_s);
        return Eigen::Vector2d(rest + Eigen::Vector2d(kSpeed * tau - 0.5 * kSlide * tau * tau, 0.0));
    };
    std::vector<std::pair<double, Eigen::Vector2d>> seen;  // two cameras, 4.1 ms apart at 60 Hz
    for (int k = 0; k < 36; ++k) {
        for (const double phase : {0.0, 0.0041}) {
            const double t = k / 60.0 + phase;
            const double wobble = (k % 2 == 0 ? 1.0 : -1.0) * 0.001;
            seen.emplace_back(t, at(t) + Eigen::Vector2d(wobble, -wobble));
        }
    }
    // The first detection after the kick (6 mm along): 10 mm sideways.
    const auto first = std::find_if(seen.begin(), seen.end(), [](const auto& s) { return s.first > kKick_s; });
    first->second = at(first->first) + Eigen::Vector2d(0.0, 0.010);
    std::uint32_t frame_number = 0;
    double vy_after_three = 1.0;
    int moved = 0;
    for (const auto& [t, z] : seen) {
        vision::DetectionFrame f;
        f.frame_number = frame_number++;
        f.t_capture_s = t;
        f.balls = {{z, 0.9}};
        Obstacle o = robot;
        o.t_s = t;
        tracker.process(f, std::span(&o, 1));
        if (t > kKick_s && ++moved == 3) vy_after_three = tracker.estimate(t)->vel_mps.y();
    }
    CHECK(std::abs(vy_after_three) < 0.1);
    CHECK(std::abs(tracker.estimate(seen.back().first)->vel_mps.y()) < 0.05);
}

// Two cameras exposing together see a ball lying in front of a round robot facing +x, kicked
// along +x at 3 m/s 3 ms before a frame: there camera 0 sees it 10 mm along (a kick's jump),
// camera 1 7 mm (within the lying ball's kick gate once it has taken camera 0's). Camera 1's
// view is the kick's too: taken for the ball lying, it ended the kick, and the estimate lay
// still until the next frame (0.01 m/s along x; now the kick's first guess, 3.6 m/s).
TEST(BallTracker, AnotherCamerasViewOfAKicksFirstInstantIsTheKicks) {
    BallTracker tracker{BallConfig{}};
    const Obstacle robot{{0.0, 0.0}, {0.0, 0.0}, 0.09, 0.0, 0.0, std::nullopt};
    const Eigen::Vector2d rest(0.09 + 0.0215 + 0.002, 0.0);
    std::uint32_t frame_number = 0;
    for (int k = 0; k <= 30; ++k) {
        const double t = k / 60.0;
        for (std::uint32_t camera = 0; camera < 2; ++camera) {
            const double wobble = ((k + static_cast<int>(camera)) % 2 == 0 ? 1.0 : -1.0) * 0.001;
            Eigen::Vector2d z = rest + Eigen::Vector2d(wobble, -wobble);
            if (k == 30) z = rest + Eigen::Vector2d(camera == 0 ? 0.010 : 0.007, 0.0);
            vision::DetectionFrame f;
            f.frame_number = frame_number++;
            f.camera_id = camera;
            f.t_capture_s = t;
            f.balls = {{z, 0.9}};
            Obstacle o = robot;
            o.t_s = t;
            tracker.process(f, std::span(&o, 1));
        }
    }
    const auto e = tracker.estimate(0.5);
    CHECK(e.has_value());
    CHECK(e->vel_mps.x() > 2.0);
}

// Kicked without spin, the ball slides; the friction spins it up (2.5 times its deceleration
// for a solid sphere) until it rolls at 5/7 of the kick's speed. The kick fitted 40 ms on
// carries the spin it has by then, from the fitted kick on (from the challenger's first
// detection, 14 ms after the kick, it lagged by 0.1 m/s and the switch to rolling came late).
TEST(BallTracker, AFittedKicksSpinIsWhatTheFrictionGaveItSinceTheKick) {
    BallTracker tracker{BallConfig{}};
    const Obstacle robot{{0.0, 0.0}, {0.0, 0.0}, 0.09, 0.0, 0.0, std::nullopt};
    const Eigen::Vector2d rest(0.09 + 0.0215 + 0.002, 0.0);
    constexpr double kKick_s = 0.4860;  // 14.7 ms before the next frame
    const auto at = [&](double t) {
        const double tau = std::max(0.0, t - kKick_s);
        return Eigen::Vector2d(rest + Eigen::Vector2d(3.0 * tau - 1.5 * tau * tau, 0.0));
    };
    std::uint32_t frame_number = 0;
    double t_fitted = 0.0;
    for (int k = 0; k < 34; ++k) {
        const double t = k / 60.0;
        const double wobble = (k % 2 == 0 ? 1.0 : -1.0) * 0.001;
        vision::DetectionFrame f;
        f.frame_number = frame_number++;
        f.t_capture_s = t;
        f.balls = {{at(t) + Eigen::Vector2d(wobble, -wobble), 0.9}};
        Obstacle o = robot;
        o.t_s = t;
        tracker.process(f, std::span(&o, 1));
        t_fitted = t;
    }
    const auto e = tracker.estimate(t_fitted);
    CHECK(e.has_value());
    const double tau = t_fitted - kKick_s;
    DOUBLES_EQUAL(2.5 * 3.0 * tau, e->spin_vel_mps.x(), 0.03);
    DOUBLES_EQUAL(0.0, e->spin_vel_mps.y(), 0.01);
}

namespace {

// Chips the tracker recognises in a ball lying still at hop.pos_m for 1 s, then seen by
// one camera 4 m above (1, 0) following hop (without noise) for 0.3 s.
std::uint64_t chips_in(const Hop& hop) {
    constexpr double kBallRadius_m = 0.0215;
    constexpr double kFrame_s = 1.0 / 60.0;
    const Eigen::Vector3d camera_m(1.0, 0.0, 4.0);
    vision::CameraInfo camera;
    camera.position_m = camera_m;
    Tracker tracker;
    tracker.set_geometry(vision::FieldGeometry{}, std::nullopt, std::span(&camera, 1));
    for (int k = 0; k < 78; ++k) {
        const double t = k * kFrame_s;
        vision::DetectionFrame frame;
        frame.frame_number = static_cast<std::uint32_t>(k);
        frame.t_capture_s = t;
        const Eigen::Vector2d at = t < hop.t0_s ? seen_from(hop, hop.t0_s, camera_m, kBallRadius_m)
                                                : seen_from(hop, t, camera_m, kBallRadius_m);
        frame.balls = {{at, 0.9}};
        tracker.process(frame);
    }
    return tracker.ball_stats().chips;
}

}  // namespace

// Seen in perspective, a ball rising off the floor fits a hop far better than a roll: a
// chip a robot can kick (2.8 m/s at 45 degrees) is taken for one; the same kind of path
// faster than any kicked ball (15 m/s, as a ball pushed and turned by a robot can look)
// is not.
TEST(BallTracker, OnlyAHopAKickerCanMakeIsAChip) {
    Hop chip;
    chip.t0_s = 1.0;
    chip.pos_m = {-1.0, 0.5, 0.0215};
    chip.vel_mps = {2.0, 0.0, 2.0};
    LONGS_EQUAL(1, chips_in(chip));
    Hop absurd = chip;
    absurd.vel_mps = {2.0, 0.0, 15.0};
    LONGS_EQUAL(0, chips_in(absurd));
}
