// The field's physics against hand calculations: the ball's two decelerations, a chip's
// flight and hops, a bounce off a wall, a robot pushed by a force, a robot turning, two
// robots pushed together, the dribbler's hold.
#include <algorithm>
#include <cmath>

#include "rd/sim/physics.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using rd::sim::BallParams;
using rd::sim::Physics;

namespace {

constexpr double kH = 1e-3;

void advance(Physics& p, double seconds) {
    const int steps = static_cast<int>(std::lround(seconds / kH));
    for (int i = 0; i < steps; ++i) p.step(kH);
}

}  // namespace

TEST_GROUP(Physics){};

TEST(Physics, BallSlidesThenRollsAtTheTwoDecelerations) {
    Physics p(rd::sim::division_b(), 0);
    const BallParams b = p.ball_params();
    const double v0 = 2.0;
    p.place_ball({-3.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
    p.kick_ball({v0, 0.0, 0.0});
    // Sliding until k_switch * v0, at slide_decel.
    const double t_slide = v0 * (1.0 - b.k_switch) / b.slide_decel_mps2;
    advance(p, t_slide - 0.02);
    DOUBLES_EQUAL(v0 - b.slide_decel_mps2 * (t_slide - 0.02), p.ball().vel_mps.x(), 0.01);
    advance(p, 0.52);  // then 0.5 s of rolling
    const double v_switch = b.k_switch * v0;
    DOUBLES_EQUAL(v_switch - b.roll_decel_mps2 * 0.5, p.ball().vel_mps.x(), 0.01);
    // Distance: both phases' v^2 / 2a.
    advance(p, 10.0);
    const double d =
        (v0 * v0 - v_switch * v_switch) / (2.0 * b.slide_decel_mps2) + v_switch * v_switch / (2.0 * b.roll_decel_mps2);
    DOUBLES_EQUAL(-3.0 + d, p.ball().pos_m.x(), 0.02);
    DOUBLES_EQUAL(0.0, p.ball().vel_mps.norm(), 1e-9);
}

TEST(Physics, ChipFliesAsABallisticArcAndHopsWithTheFixedLosses) {
    Physics p(rd::sim::division_b(), 0);
    const BallParams b = p.ball_params();
    const double vx = 2.0;
    const double vz = 3.0;
    p.place_ball({-2.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
    p.kick_ball({vx, 0.0, vz});
    double top = 0.0;
    double landed_x = 0.0;
    bool rising = true;
    for (int i = 0; i < 2000 && p.hops() == 0; ++i) {
        p.step(kH);
        top = std::max(top, p.ball().pos_m.z() - b.radius_m);
        if (rising && p.ball().vel_mps.z() < 0.0) rising = false;
        landed_x = p.ball().pos_m.x();
    }
    CHECK_EQUAL(1u, p.hops());
    DOUBLES_EQUAL(vz * vz / (2.0 * 9.81), top, 0.01);            // 0.459 m
    DOUBLES_EQUAL(-2.0 + vx * 2.0 * vz / 9.81, landed_x, 0.03);  // 1.22 m on
    DOUBLES_EQUAL(vx * b.hop_damping_first, p.ball().vel_mps.x(), 0.02);
    // The next hop is lower by the floor's restitution squared.
    double second_top = 0.0;
    for (int i = 0; i < 2000 && p.hops() == 1; ++i) {
        p.step(kH);
        second_top = std::max(second_top, p.ball().pos_m.z() - b.radius_m);
    }
    DOUBLES_EQUAL(top * b.floor_restitution * b.floor_restitution, second_top, 0.03);
}

TEST(Physics, BallBouncesOffTheWallWithItsRestitution) {
    rd::sim::FieldConfig f = rd::sim::division_b();
    Physics p(f, 0);
    const double wall = 0.5 * f.width_m + f.boundary_width_m;
    p.place_ball({0.0, wall - 0.3, 0.0}, {0.0, 0.0, 0.0});
    p.kick_ball({0.0, 2.0, 0.0});
    double before = 0.0;
    for (int i = 0; i < 400 && p.ball().vel_mps.y() > 0.0; ++i) {
        before = p.ball().vel_mps.y();
        p.step(kH);
    }
    CHECK(p.ball().vel_mps.y() < 0.0);
    DOUBLES_EQUAL(-p.ball_params().wall_restitution * before, p.ball().vel_mps.y(), 0.1);
}

TEST(Physics, ARobotPushedByAForceAcceleratesAtFOverM) {
    Physics p(rd::sim::division_b(), 1);
    p.place_robot(0, {1.0, 1.0}, 0.5);
    const double f = 5.0;
    for (int i = 0; i < 200; ++i) {
        p.push_robot(0, {f, 0.0}, 0.0);
        p.step(kH);
    }
    DOUBLES_EQUAL(f / p.robot_body().mass_kg * 0.2, p.robot(0).vel_mps.x(), 1e-3);
    DOUBLES_EQUAL(0.0, p.robot(0).vel_mps.y(), 1e-6);
    DOUBLES_EQUAL(0.5, p.robot(0).theta_rad, 1e-5);
}

// A robot's heading is an angle advanced by its turn rate (kept within [-pi, pi]), and its
// hull turns with it: after turning past pi, a ball rolled at it from where it now faces
// stops at its flat front, not at the round side that faced there before.
TEST(Physics, ARobotTurningPastPiKeepsItsHeadingAndItsFrontTurnsWithIt) {
    Physics p(rd::sim::division_b(), 1);
    p.place_robot(0, {0.0, 1.0}, 3.0);
    p.set_robot_velocity(0, {0.0, 0.0}, 2.0);
    advance(p, 1.0);
    const double theta = 3.0 + 2.0 - 2.0 * 3.14159265358979323846;
    DOUBLES_EQUAL(theta, p.robot(0).theta_rad, 1e-6);
    DOUBLES_EQUAL(std::cos(p.robot(0).theta_rad), p.robot_heading(0).x(), 1e-15);
    DOUBLES_EQUAL(std::sin(p.robot(0).theta_rad), p.robot_heading(0).y(), 1e-15);
    p.set_robot_velocity(0, {0.0, 0.0}, 0.0);
    // 1 cm off the front (inside the round side's reach), rolled gently at it.
    const double front = p.robot_body().front_m + p.ball_params().radius_m;
    const Eigen::Vector2d facing(std::cos(theta), std::sin(theta));
    const Eigen::Vector2d at = p.robot(0).pos_m + (front + 0.01) * facing;
    p.place_ball({at.x(), at.y(), 0.0}, {-0.3 * facing.x(), -0.3 * facing.y(), 0.0});
    advance(p, 0.5);
    const double apart = (p.ball().pos_m.head<2>() - p.robot(0).pos_m).norm();
    CHECK(apart > front - 0.003);
    CHECK(apart < front + 0.01);  // the round side is 26 mm further out
}

TEST(Physics, TheBallStopsAtTheFlatFrontAndTheDribblerHoldsIt) {
    Physics p(rd::sim::division_b(), 1);
    p.place_robot(0, {0.0, 1.0}, 0.0);
    p.place_ball({0.4, 1.0, 0.0}, {0.0, 0.0, 0.0});
    p.kick_ball({-1.0, 0.0, 0.0});
    advance(p, 1.0);
    // Resting against the front (plus Bullet's 2 mm margin), not against the circle.
    const double front = p.robot_body().front_m + p.ball_params().radius_m;
    CHECK(p.ball().pos_m.x() > front - 0.003);
    CHECK(p.ball().pos_m.x() < front + 0.05);
    // Held at the mouth while the robot backs away at 1 m/s.
    for (int i = 0; i < 500; ++i) {
        const auto r = p.robot(0);
        p.push_robot(0, {p.robot_body().mass_kg * (-1.0 - r.vel_mps.x()) / 0.02, 0.0}, 0.0);
        p.hold_ball(0, r.pos_m + Eigen::Vector2d(front, 0.0));
        p.step(kH);
    }
    DOUBLES_EQUAL(p.robot(0).pos_m.x() + front, p.ball().pos_m.x(), 0.01);
}

TEST(Physics, AGoalsBackWallStopsTheBall) {
    const rd::sim::FieldConfig f = rd::sim::division_b();
    Physics p(f, 0);
    p.place_ball({4.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
    p.kick_ball({3.0, 0.0, 0.0});
    double deepest = 0.0;
    double bounced = 0.0;
    for (int i = 0; i < 1000; ++i) {
        p.step(kH);
        deepest = std::max(deepest, p.ball().pos_m.x());
        bounced = std::min(bounced, p.ball().vel_mps.x());
    }
    const double back = 0.5 * f.length_m + f.goal_depth_m;
    DOUBLES_EQUAL(back - p.ball_params().radius_m, deepest, 0.004);
    CHECK(bounced < 0.0);
    CHECK(-bounced < 0.25 * 3.0);  // the goal's damped wall
}

// Two robots driven into each other (the scripted opponent's scrums), one's flat front on
// the other's back: they stand still, apart by their hulls (and Bullet's margins), though
// the contacts' sweeps end each millisecond once they change the velocities by 0.1 mm/s.
TEST(Physics, TwoRobotsPushedTogetherComeToRestAtTheirHulls) {
    Physics p(rd::sim::division_b(), 2);
    p.place_robot(0, {-0.1, 1.0}, 0.0);
    p.place_robot(1, {0.1, 1.0}, 0.0);
    double closest = 1.0;
    for (int i = 0; i < 1000; ++i) {
        p.push_robot(0, {20.0, 0.0}, 0.0);
        p.push_robot(1, {-20.0, 0.0}, 0.0);
        p.step(kH);
        closest = std::min(closest, (p.robot(1).pos_m - p.robot(0).pos_m).norm());
    }
    CHECK(closest > p.robot_body().front_m + p.robot_body().radius_m);
    CHECK(closest < p.robot_body().front_m + p.robot_body().radius_m + 0.005);
    // Sweeps ended too soon (a residual of 1e-2 (m/s)^2) leave them rocking at 0.12 m/s.
    CHECK(p.robot(0).vel_mps.norm() < 1e-3);
    CHECK(p.robot(1).vel_mps.norm() < 1e-3);
}
