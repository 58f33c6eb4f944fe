#pragma once
// How the tracker expects a ball to move: the league's two-phase model with the spin
// that decides the switch. While its contact point slips the ball slides: kinetic
// friction decelerates it along the slip and spins it up; once the slip is gone it
// rolls against a small rolling deceleration. For a kick without spin the switch comes
// at k_switch times the kick speed (5/7 for a solid sphere). Off walls and robots it
// bounces with restitution; the bounce leaves its spin as it was, so it slides again.
#include <Eigen/Core>
#include <optional>
#include <span>

namespace rd::tracker {

struct BallParams {
    double slide_decel_mps2 = 3.0;
    double roll_decel_mps2 = 0.5;
    double k_switch = 5.0 / 7.0;
    double wall_restitution = 0.55;
    double robot_restitution = 0.4;
    double radius_m = 0.0215;
};

struct BallKinematics {
    Eigen::Vector2d pos_m{0.0, 0.0};
    Eigen::Vector2d vel_mps{0.0, 0.0};
    // The velocity the ball's spin would roll it at: equal to vel while it rolls, zero
    // right after a kick from rest.
    Eigen::Vector2d spin_vel_mps{0.0, 0.0};
    [[nodiscard]] bool sliding() const;
};

// The boundary walls (|x| = x_m, |y| = y_m) and the goals' back walls. Absent (x_m = 0): no walls.
struct Walls {
    double x_m = 0.0;
    double y_m = 0.0;
    double goal_line_x_m = 0.0;
    double goal_half_width_m = 0.0;
    double goal_back_x_m = 0.0;
};

// A robot, at pos_m at time t_s, driving on at vel_mps; facing heading_rad when known (its
// kicker drives the ball that way). Its outline is a circle cut by its flat front, front_m
// from the centre along the heading, where the dribbler is: a ball in front of the kicker
// lies inside the circle. Without a heading or a front it is round.
struct Obstacle {
    Eigen::Vector2d pos_m{0.0, 0.0};
    Eigen::Vector2d vel_mps{0.0, 0.0};
    double radius_m = 0.09;
    double t_s = 0.0;
    std::optional<double> heading_rad;
    std::optional<double> front_m;
};

// How far a point is outside a robot's outline (negative: inside), and the outline's normal
// (unit, outwards) where the point is nearest: where a ball touching it is pushed out.
struct OutlineGap {
    double gap_m = 0.0;
    Eigen::Vector2d normal{1.0, 0.0};
};
[[nodiscard]] OutlineGap outline_gap(const Obstacle& robot, const Eigen::Vector2d& robot_at,
                                     const Eigen::Vector2d& point_m);

struct MotionReport {
    bool bounced = false;
    // The last bounce: its contact normal (unit, into the free space) and how fast the ball
    // came in along it (relative to the surface).
    Eigen::Vector2d bounce_normal{0.0, 0.0};
    double bounce_in_mps = 0.0;
    bool started_rolling = false;
};

// The ball at t0_s + dt_s (dt_s >= 0) from where it is at t0_s, in steps of at most 2 ms.
[[nodiscard]] BallKinematics propagate(const BallKinematics& b, double t0_s, double dt_s, const BallParams& params,
                                       const Walls& walls = {}, std::span<const Obstacle> obstacles = {},
                                       MotionReport* report = nullptr);

// Rolling only, no walls: where a ball rolling at constant deceleration is after dt.
struct BallMotion {
    Eigen::Vector2d pos_m;
    Eigen::Vector2d vel_mps;
};
[[nodiscard]] BallMotion roll_ball(const Eigen::Vector2d& pos_m, const Eigen::Vector2d& vel_mps, double dt_s,
                                   double decel_mps2);

}  // namespace rd::tracker
