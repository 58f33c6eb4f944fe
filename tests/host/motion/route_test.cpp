// Routes: what they avoid, where they end when the goal is not allowed, and a closed loop
// through a crowd (60 Hz, replanned every frame).
#include <cmath>
#include <vector>

#include "rd/motion/route.hpp"

// CppUTest last: its leak-detecting new must not reach the standard headers.
#include <CppUTest/TestHarness.h>

using rd::motion::Obstacle;
using rd::motion::Route;
using rd::motion::RoutePlanner;
using rd::motion::RouteRequest;

namespace {

RouteRequest request(const Eigen::Vector2d& from, const Eigen::Vector2d& to, const std::vector<Obstacle>& obstacles) {
    RouteRequest r;
    r.robot = {from, {0, 0}};
    r.to = to;
    r.obstacles = obstacles;
    return r;
}

// The closest the planned motion comes to any obstacle (centre distance minus radii).
double closest_approach(const Route& route, const std::vector<Obstacle>& obstacles, double robot_radius) {
    double closest = 1e9;
    for (double t = 0; t <= route.duration_s; t += 0.005) {
        const Eigen::Vector2d p = route.sample(t).pos;
        for (const Obstacle& o : obstacles) {
            closest = std::min(closest, (p - (o.pos + o.vel * t)).norm() - o.radius_m - robot_radius);
        }
    }
    return closest;
}

struct LoopResult {
    bool reached = false;
    double closest = 1e9;
    int side_flips = 0;
    double time = 0;
};

// The robot follows the command (its velocity moves toward it by at most accel * dt).
LoopResult drive(RouteRequest r, std::vector<Obstacle> obstacles, double seconds) {
    RoutePlanner planner;
    LoopResult out;
    int last_side = 0;
    const double dt = 1.0 / 60;
    for (double t = 0; t < seconds; t += dt) {
        r.obstacles = obstacles;
        const Route route = planner.plan(r);
        CHECK(route.ok);
        if (route.side != 0 && last_side != 0 && route.side != last_side) ++out.side_flips;
        if (route.side != 0) last_side = route.side;
        Eigen::Vector2d dv = route.command_vel - r.robot.vel;
        if (dv.norm() > r.limits.accel_mps2 * dt) dv *= r.limits.accel_mps2 * dt / dv.norm();
        const Eigen::Vector2d v = r.robot.vel + dv;
        r.robot.pos += 0.5 * (r.robot.vel + v) * dt;
        r.robot.vel = v;
        for (Obstacle& o : obstacles) o.pos += o.vel * dt;
        for (const Obstacle& o : obstacles) {
            out.closest = std::min(out.closest, (r.robot.pos - o.pos).norm() - o.radius_m - r.robot_radius_m);
        }
        if ((r.robot.pos - r.to).norm() < 0.02 && r.robot.vel.norm() < 0.05) {
            out.reached = true;
            out.time = t;
            return out;
        }
    }
    return out;
}

}  // namespace

TEST_GROUP(Route){};

TEST(Route, StraightWhenNothingIsInTheWay) {
    RoutePlanner planner;
    const Route route = planner.plan(request({-2, 0}, {2, 1}, {}));
    CHECK(route.ok && route.collision_free && !route.has_via);
    CHECK_EQUAL(2u, route.path.size());
    DOUBLES_EQUAL(rd::motion::Trajectory2D::plan({{-2, 0}, {0, 0}}, {2, 1}, {0, 0}, {}).duration(), route.duration_s,
                  1e-12);
    CHECK((route.command_vel - route.sample(1.0 / 60).vel).norm() < 1e-12);
}

TEST(Route, GoesAroundARobotOnTheLine) {
    const std::vector<Obstacle> obstacles{{{0, 0.02}, {0, 0}, 0.09}};
    RoutePlanner planner;
    const Route route = planner.plan(request({-2, 0}, {2, 0}, obstacles));
    CHECK(route.collision_free && route.has_via);
    CHECK(closest_approach(route, obstacles, 0.09) > 0.02);
    CHECK((route.sample(route.duration_s).pos - Eigen::Vector2d(2, 0)).norm() < 1e-5);
}

TEST(Route, AvoidsAMovingRobotAlongItsPredictedPath) {
    // A robot crossing at 1.5 m/s meets the straight line where the robot would be.
    const std::vector<Obstacle> obstacles{{{0, -2.0}, {0, 1.5}, 0.09}};
    RoutePlanner planner;
    const RouteRequest r = request({-2, 0}, {2, 0}, obstacles);
    const Route direct = planner.plan(request({-2, 0}, {2, 0}, {}));
    CHECK(closest_approach(direct, obstacles, 0.09) < 0);
    planner.reset();
    const Route route = planner.plan(r);
    CHECK(route.collision_free);
    CHECK(closest_approach(route, obstacles, 0.09) > 0.02);
}

TEST(Route, KeepsOutOfTheDefenseAreaUnlessGoalkeeper) {
    RouteRequest r = request({-4.2, 1.5}, {-4.2, -1.5}, {});
    RoutePlanner planner;
    const Route route = planner.plan(r);
    CHECK(route.collision_free && route.has_via);
    for (double t = 0; t <= route.duration_s; t += 0.005) {
        CHECK_FALSE(r.field.in_our_defense(route.sample(t).pos, r.robot_radius_m));
    }
    r.avoid_our_defense = false;
    planner.reset();
    CHECK_FALSE(planner.plan(r).has_via);
}

TEST(Route, GoalInsideARobotEndsAtTheNearestFreePoint) {
    const std::vector<Obstacle> obstacles{{{1, 0}, {0, 0}, 0.09}};
    RoutePlanner planner;
    const Route route = planner.plan(request({-2, 0}, {1.05, 0}, obstacles));
    CHECK(route.goal_moved);
    const Eigen::Vector2d end = route.path.back();
    CHECK((end - Eigen::Vector2d(1, 0)).norm() >= 0.09 + 0.09 + 0.03 - 1e-9);
    CHECK((end - Eigen::Vector2d(1, 0)).norm() < 0.25);
}

TEST(Route, GoalOutsideTheFieldIsBroughtIn) {
    RoutePlanner planner;
    const Route route = planner.plan(request({0, 0}, {2, 3.8}, {}));
    CHECK(route.goal_moved);
    DOUBLES_EQUAL(3.0, route.path.back().y(), 1e-5);
    RouteRequest r = request({0, 0}, {2, 3.2}, {});
    r.stay_in_field = false;  // the boundary area is allowed
    planner.reset();
    CHECK_FALSE(planner.plan(r).goal_moved);
}

TEST(Route, AvoidsTheBallOnlyWhenAsked) {
    RouteRequest r = request({-1, 0}, {1, 0}, {});
    r.ball.pos = {0, 0.01};
    RoutePlanner planner;
    CHECK_FALSE(planner.plan(r).has_via);
    r.avoid_ball = true;
    planner.reset();
    const Route route = planner.plan(r);
    CHECK(route.has_via);
    CHECK(closest_approach(route, {r.ball}, 0.09) > 0.02);
}

TEST(Route, RefusesBadInput) {
    RouteRequest r = request({0, 0}, {1, 0}, {});
    r.limits.accel_mps2 = -1;
    RoutePlanner planner;
    CHECK_FALSE(planner.plan(r).ok);
    r = request({0, 0}, {std::nan(""), 0}, {});
    CHECK_FALSE(planner.plan(r).ok);
}

TEST_GROUP(RouteClosedLoop){};

TEST(RouteClosedLoop, ThroughAStandingCrowd) {
    const std::vector<Obstacle> crowd{{{-1.5, 0.05}, {0, 0}, 0.09}, {{0, -0.3}, {0, 0}, 0.09},
                                      {{0.2, 0.35}, {0, 0}, 0.09},  {{1.5, 0.0}, {0, 0}, 0.09},
                                      {{2.5, -0.5}, {0, 0}, 0.09},  {{-0.6, -0.1}, {0, 0}, 0.09},
                                      {{2.6, 0.4}, {0, 0}, 0.09},   {{2.9, 0.0}, {0, 0}, 0.09}};
    const LoopResult res = drive(request({-3.2, 0}, {3.2, 0.1}, crowd), crowd, 15);
    CHECK(res.reached);
    CHECK(res.closest > 0);
    CHECK_EQUAL(0, res.side_flips);
}

TEST(RouteClosedLoop, ThroughCrossingRobots) {
    std::vector<Obstacle> crowd{{{-2, -2}, {0, 1.2}, 0.09},  {{-0.5, 2}, {0, -1.0}, 0.09},
                                {{1, -2.5}, {0, 1.5}, 0.09}, {{2.2, 2.5}, {0, -1.2}, 0.09},
                                {{0.3, 0.2}, {0, 0}, 0.09},  {{-1.2, 0.1}, {0.3, 0}, 0.09}};
    const LoopResult res = drive(request({-3.2, 0}, {3.2, 0}, crowd), crowd, 15);
    CHECK(res.reached);
    CHECK(res.closest > 0);
    CHECK_EQUAL(0, res.side_flips);
}
