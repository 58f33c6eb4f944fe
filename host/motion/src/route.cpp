#include "rd/motion/route.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "route_world.hpp"

namespace rd::motion {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSideSwitchPenalty_s = 1.0;  // a way on the other side must be this much faster
constexpr double kBrakeHorizon_s = 0.3;       // hit sooner than this on every way: brake
// A way that hits nothing for this long, and not before its via point, is taken when no way is
// clear to the end (crowded goals): it is replanned every frame, long before the hit.
constexpr double kTolerableHit_s = 1.0;
constexpr double kLateHitPenalty_s = 0.5;
constexpr double kViaSpeedShare = 0.7;  // of v_max, through a via point toward the goal

bool finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

std::string check(const RouteRequest& r) {
    if (!finite(r.robot.pos) || !finite(r.robot.vel) || !finite(r.to) || !finite(r.to_vel)) return "non-finite input";
    if (!(r.limits.v_max_mps > 0 && r.limits.accel_mps2 > 0 && r.limits.decel_mps2 > 0) ||
        !std::isfinite(r.limits.v_max_mps + r.limits.accel_mps2 + r.limits.decel_mps2)) {
        return "limits must be positive and finite";
    }
    if (!(r.period_s >= 1e-4) || !std::isfinite(r.period_s)) return "period must be at least 0.1 ms";
    for (const Obstacle& o : r.obstacles) {
        if (!finite(o.pos) || !finite(o.vel) || !(o.radius_m >= 0) || !std::isfinite(o.radius_m)) {
            return "bad obstacle";
        }
    }
    return {};
}

struct Candidate {
    Trajectory2D first, second;
    bool has_via = false;
    Eigen::Vector2d via{0, 0};
    int side = 0;
    double cost = kInf;  // duration plus the side-switch penalty
    double hit = kInf;   // first hit time
};

// A quick estimate of a trajectory's time: the 1-D profile along the straight line (the
// velocities projected on it), to rank the ways before planning them.
double straight_time(const State2D& from, const Eigen::Vector2d& to, const Eigen::Vector2d& to_vel, const Limits& l) {
    const Eigen::Vector2d d = to - from.pos;
    const double n = d.norm();
    if (n == 0) return 0;
    const Eigen::Vector2d e = d / n;
    return Profile1D::min_time(0, from.vel.dot(e), n, to_vel.dot(e), l.v_max_mps, l.accel_mps2, l.decel_mps2);
}

int side_of(const Eigen::Vector2d& from, const Eigen::Vector2d& to, const Eigen::Vector2d& p) {
    const Eigen::Vector2d a = to - from, b = p - from;
    return a.x() * b.y() - a.y() * b.x() >= 0 ? 1 : -1;
}

}  // namespace

State2D Route::sample(double t) const {
    if (!has_via || t <= first.duration()) return first.at(t);
    return second.at(t - first.duration());
}

void RoutePlanner::reset() {
    has_previous_ = false;
    previous_side_ = 0;
}

Route RoutePlanner::plan(const RouteRequest& r) {
    Route route;
    if (std::string problem = check(r); !problem.empty()) {
        route.reason = std::move(problem);
        return route;
    }
    const RouteWorld world(r);
    const Trajectory2D rough = Trajectory2D::plan(r.robot, r.to, r.to_vel, r.limits);
    const Eigen::Vector2d goal = world.nearest_allowed(r.to, rough.duration());
    route.goal_moved = goal != r.to;
    const Eigen::Vector2d goal_vel = route.goal_moved ? Eigen::Vector2d(0, 0) : r.to_vel;

    Candidate best;
    best.first = route.goal_moved ? Trajectory2D::plan(r.robot, goal, goal_vel, r.limits) : rough;
    best.hit = world.first_hit(best.first, nullptr);
    best.cost = best.first.duration();
    Candidate least_bad = best;  // the latest first hit, when every way hits something
    Candidate tolerable;         // the cheapest way that hits only late
    if (std::isfinite(best.hit) && best.hit >= kTolerableHit_s) {
        tolerable = best;
        tolerable.cost += kLateHitPenalty_s;
    }

    if (std::isfinite(best.hit)) {
        best.cost = kInf;
        std::vector<Eigen::Vector2d> vias;
        const Eigen::Vector2d hit_point = best.first.at(best.hit).pos;
        const RouteWorld::Hit what = world.what_is_hit(hit_point, best.hit);
        Eigen::Vector2d across = goal - r.robot.pos;
        across =
            across.norm() > 1e-9 ? Eigen::Vector2d(-across.y(), across.x()) / across.norm() : Eigen::Vector2d(0, 1);
        for (double k : {1.0, 1.6, 2.5}) {
            for (int s : {1, -1}) vias.push_back(what.centre + s * across * (k * what.radius + 0.05));
        }
        // Wide ways round a crowd: beside the middle of the way.
        const Eigen::Vector2d middle = 0.5 * (r.robot.pos + goal);
        for (double k : {1.0, 2.0}) {
            for (int s : {1, -1}) vias.push_back(middle + s * across * k);
        }
        if (has_previous_) vias.push_back(previous_via_);
        const double area_margin = r.robot_radius_m + r.clearance_m + 0.08;
        const double hx = 0.5 * r.field.length_m, inner = hx - r.field.defense_depth_m - area_margin;
        const double hy = 0.5 * r.field.defense_width_m + area_margin;
        for (double sx : {-1.0, 1.0}) {  // around a defense area: its corners
            if (!what.area || (sx < 0 && !r.avoid_our_defense) || (sx > 0 && !r.avoid_their_defense)) continue;
            for (double sy : {-1.0, 1.0}) vias.emplace_back(sx * inner, sy * hy);
        }
        // Cheapest first by the plans' durations alone; the first way that hits nothing wins.
        struct Option {
            Eigen::Vector2d via, onward;
            int side;
            double estimate;
        };
        std::vector<Option> options;
        options.reserve(vias.size());
        for (const Eigen::Vector2d& via : vias) {
            if (!world.allowed(via, 0)) continue;
            Eigen::Vector2d onward = goal - via;
            const double onward_speed =
                std::min(kViaSpeedShare * r.limits.v_max_mps, std::sqrt(2 * r.limits.decel_mps2 * onward.norm()));
            onward = onward.norm() > 1e-9 ? Eigen::Vector2d(onward.normalized() * onward_speed) : Eigen::Vector2d(0, 0);
            const int side = side_of(r.robot.pos, goal, via);
            double estimate =
                straight_time(r.robot, via, onward, r.limits) + straight_time({via, onward}, goal, goal_vel, r.limits);
            if (previous_side_ != 0 && side != previous_side_) estimate += kSideSwitchPenalty_s;
            options.push_back({via, onward, side, estimate});
        }
        std::sort(options.begin(), options.end(),
                  [](const Option& a, const Option& b) { return a.estimate < b.estimate; });
        for (const Option& o : options) {
            Candidate c;
            c.has_via = true;
            c.via = o.via;
            c.side = o.side;
            c.first = Trajectory2D::plan(r.robot, o.via, o.onward, r.limits);
            c.second = Trajectory2D::plan({o.via, o.onward}, goal, goal_vel, r.limits);
            c.cost = o.estimate;
            c.hit = world.first_hit(c.first, &c.second);
            if (!std::isfinite(c.hit)) {
                best = c;
                break;
            }
            if (c.hit >= std::max(kTolerableHit_s, c.first.duration()) && c.cost + kLateHitPenalty_s < tolerable.cost) {
                tolerable = c;
                tolerable.cost += kLateHitPenalty_s;
            }
            // Latest hit, the side taken last frame first unless the other hits much later.
            const double bonus = (previous_side_ != 0 && c.side == previous_side_) ? kSideSwitchPenalty_s : 0.0;
            if (c.hit + bonus > least_bad.hit) least_bad = c;
        }
    }
    route.collision_free = std::isfinite(best.cost);
    const Candidate& chosen = route.collision_free ? best : std::isfinite(tolerable.cost) ? tolerable : least_bad;
    route.first = chosen.first;
    route.second = chosen.second;
    route.has_via = chosen.has_via;
    route.side = chosen.side;
    route.duration_s = chosen.first.duration() + (chosen.has_via ? chosen.second.duration() : 0.0);
    route.path = {r.robot.pos};
    if (chosen.has_via) route.path.push_back(chosen.via);
    route.path.push_back(goal);
    route.command_vel = route.sample(r.period_s).vel;
    if (!route.collision_free && chosen.hit < kBrakeHorizon_s) {
        const double v = r.robot.vel.norm(), dv = r.limits.decel_mps2 * r.period_s;
        route.command_vel = v > dv ? Eigen::Vector2d(r.robot.vel * ((v - dv) / v)) : Eigen::Vector2d(0, 0);
    }
    has_previous_ = chosen.has_via;
    previous_via_ = chosen.via;
    previous_side_ = chosen.has_via ? chosen.side : 0;
    route.ok = true;
    return route;
}

}  // namespace rd::motion
