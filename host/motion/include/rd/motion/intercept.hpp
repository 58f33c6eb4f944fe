#pragma once
// The paper's §5: a robot meets a moving ball at R' = B' + L (B' - G)/|B' - G| (behind the
// ball as seen from the aim G) at the ball's velocity V'_B, T seconds from now.
//
// Method::Paper is the method as printed: p along V_B, q its left normal; the p profile of
// Fig. 8 (or the saturated Fig. 9 when V_1 > V'_max) reaches |V'_B| after d_R^(p), with
// A'_R = A_R/sqrt2, D'_R = D_R/sqrt2, V'_max = V_max/sqrt2; T by Newton's method from the
// ball's stop time, safeguarded by bisection; the q profile stops after d_R^(q); the
// printed ball formulas are used for every T (also past the moment the ball stops).
//
// Method::Best: the earliest T at which a time-optimal 2-D trajectory (the limits split
// between the axes of the ball's frame by a searched angle, not the fixed 45°) reaches R'(T)
// with V'_B(T) under the real ball model (the ball stops and stays). It handles a ball at
// rest or stopping before T, a ball faster than the robot (the meet waits until the ball has
// slowed to v_max, and a robot that would be early is slowed), any start velocity, and, when
// the ball leaves the field first, returns the best reachable point (intercepted = false).
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "rd/motion/field_shape.hpp"
#include "rd/motion/trajectory_2d.hpp"

namespace rd::motion {

enum class Method { Paper, Best };

struct InterceptRequest {
    State2D robot;
    Limits limits;
    Eigen::Vector2d ball_pos{0, 0}, ball_vel{0, 0};
    double ball_decel_mps2 = 0.4;
    Eigen::Vector2d aim{0, 0};              // G: where the robot will shoot
    double offset_m = 0.09;                 // L
    bool shrink_offset = false;             // Best: L shrinks as the robot gets close (rd plan: constant)
    double offset_shrink_distance_m = 0.5;  // Best: L is full beyond this robot-ball distance, 0 at contact
    FieldShape field;
    double period_s = 1.0 / 60.0;
    Method method = Method::Best;
    bool sample_trajectory = true;  // false: leave InterceptResult::trajectory empty (only the plan is wanted)
};

struct InterceptResult {
    bool ok = false;
    std::string reason;
    double T = 0;
    Eigen::Vector2d meet{0, 0}, meet_vel{0, 0}, command{0, 0};
    std::vector<std::array<double, 5>> trajectory;  // [t,x,y,vx,vy] every period from 0, last exactly at T
    // Best: false when the ball leaves the field (or never slows to v_max) before any meet;
    // the robot then goes to the point of the ball's path it reaches least late and stops
    // there (meet_vel 0); ball_time_s says when the ball passes there.
    bool intercepted = true;
    double ball_time_s = 0;
    double offset_used_m = 0;
    Trajectory2D plan;  // the planned motion (Paper: its p and q profiles)
};

[[nodiscard]] InterceptResult intercept(const InterceptRequest& request);

// The meeting point R' for a ball at b and the aim g with offset l.
[[nodiscard]] Eigen::Vector2d meet_point(const Eigen::Vector2d& b, const Eigen::Vector2d& g, double l,
                                         const Eigen::Vector2d& fallback_dir);

}  // namespace rd::motion
