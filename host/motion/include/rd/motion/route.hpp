#pragma once
// Route planner: a time-optimal 2-D trajectory to the goal, or through one via point when
// the direct one would hit something: robots (moving ones along their predicted path
// pos + vel * t, up to a horizon), the defense areas the rules forbid, the ball when asked,
// and the field boundary. The goal is first moved to the nearest allowed point (the best
// reachable point) when it lies inside an obstacle, a forbidden area or outside the field.
// One planner per robot remembers the side it passed on, so replanning every frame does
// not flip between two equally good ways.
#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "rd/motion/field_shape.hpp"
#include "rd/motion/trajectory_2d.hpp"

namespace rd::motion {

struct Obstacle {
    Eigen::Vector2d pos{0, 0};
    Eigen::Vector2d vel{0, 0};
    double radius_m = 0.09;
};

struct RouteRequest {
    State2D robot;
    Limits limits;
    Eigen::Vector2d to{0, 0};
    Eigen::Vector2d to_vel{0, 0};         // usually zero
    std::span<const Obstacle> obstacles;  // moving ones by their predicted path pos + vel*t
    FieldShape field;
    bool avoid_our_defense = true;  // the goalkeeper sets false
    bool avoid_their_defense = true;
    bool stay_in_field = true;  // inside the field lines + margin (the boundary area is allowed when false)
    double robot_radius_m = 0.09;
    double period_s = 1.0 / 60.0;
    // Additions.
    bool avoid_ball = false;  // the ball as an obstacle
    Obstacle ball{{0, 0}, {0, 0}, 0.0215};
    double clearance_m = 0.03;          // kept free beyond touching
    double field_margin_m = 0.0;        // stay_in_field: how far past the field lines the centre may go
    double prediction_horizon_s = 2.0;  // moving obstacles go on at their velocity up to this, then stay
};

struct Route {
    bool ok = false;
    std::string reason;                 // when !ok
    std::vector<Eigen::Vector2d> path;  // waypoints, robot position first, `to` (or the best reachable point) last
    double duration_s = 0;              // T
    Eigen::Vector2d command_vel{0, 0};  // velocity to send now (state after one period)
    State2D sample(double t) const;     // the planned motion
    // Additions.
    bool collision_free = true;  // false: every way found hits something (command brakes if soon)
    bool goal_moved = false;     // the goal was not allowed; path ends at the best reachable point
    int side = 0;                // -1 / +1: passed right / left of the direct line via a via point; 0 direct
    Trajectory2D first, second;  // to the via point (or the goal), and on from it
    bool has_via = false;
};

class RoutePlanner {  // one per robot: remembers its last choice (no oscillation)
   public:
    Route plan(const RouteRequest& request);
    void reset();

   private:
    bool has_previous_ = false;
    Eigen::Vector2d previous_via_{0, 0};
    int previous_side_ = 0;
};

}  // namespace rd::motion
