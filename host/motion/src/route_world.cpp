#include "route_world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rd::motion {
namespace {

constexpr double kSampleStep_s = 0.04;
constexpr double kDepthSlack_m = 1e-3;
constexpr double kCheckHorizon_s = 60;  // motion further ahead is replanned before it matters

// A constraint the robot starts `start_depth` inside is hit where it goes deeper than this.
double hit_depth(double start_depth) { return std::max(0.0, start_depth) + kDepthSlack_m; }

}  // namespace

RouteWorld::RouteWorld(const RouteRequest& request)
    : r_(request), area_margin_(request.robot_radius_m + request.clearance_m) {
    const auto add = [&](const Obstacle& o) {
        const double radius = o.radius_m + r_.robot_radius_m + r_.clearance_m;
        const double depth = hit_depth(radius - (r_.robot.pos - o.pos).norm());
        const double within = radius - depth;
        discs_.push_back({o.pos, o.vel, radius, depth, within > 0.0 ? within * within : -1.0});
    };
    discs_.reserve(request.obstacles.size() + 1);
    for (const Obstacle& o : request.obstacles) add(o);
    if (request.avoid_ball) add(request.ball);
    field_hit_depth_ = hit_depth(field_depth(r_.robot.pos));
    our_hit_depth_ = hit_depth(r_.field.our_defense_depth(r_.robot.pos, area_margin_));
    their_hit_depth_ = hit_depth(r_.field.their_defense_depth(r_.robot.pos, area_margin_));
}

Eigen::Vector2d RouteWorld::disc_at(const Disc& d, double t) const {
    return d.pos + d.vel * std::min(t, r_.prediction_horizon_s);
}

double RouteWorld::field_depth(const Eigen::Vector2d& p) const {
    const double margin = r_.stay_in_field ? r_.field_margin_m : r_.field.boundary_m - r_.robot_radius_m;
    return r_.field.outside_field_depth(p, margin);
}

bool RouteWorld::hits(const Eigen::Vector2d& p, double t) const {
    if (field_depth(p) > field_hit_depth_) return true;
    if (r_.avoid_our_defense && r_.field.our_defense_depth(p, area_margin_) > our_hit_depth_) return true;
    if (r_.avoid_their_defense && r_.field.their_defense_depth(p, area_margin_) > their_hit_depth_) return true;
    // Squared distances: no square root per disc and sample (the test runs for every robot's
    // every candidate route, every 40 ms along it).
    for (const Disc& d : discs_)
        if ((p - disc_at(d, t)).squaredNorm() < d.hit_within_sq) return true;
    return false;
}

bool RouteWorld::allowed(const Eigen::Vector2d& p, double t) const {
    if (field_depth(p) > 0) return false;
    if (r_.avoid_our_defense && r_.field.in_our_defense(p, area_margin_)) return false;
    if (r_.avoid_their_defense && r_.field.in_their_defense(p, area_margin_)) return false;
    return std::none_of(discs_.begin(), discs_.end(),
                        [&](const Disc& d) { return (p - disc_at(d, t)).norm() < d.radius; });
}

Eigen::Vector2d RouteWorld::nearest_allowed(const Eigen::Vector2d& goal, double t) const {
    if (allowed(goal, t)) return goal;
    const double margin = r_.stay_in_field ? r_.field_margin_m : r_.field.boundary_m - r_.robot_radius_m;
    Eigen::Vector2d p = goal;
    for (int pass = 0; pass < 4 && !allowed(p, t); ++pass) {  // push out of what holds it, in turn
        p = r_.field.clamp_to_field(p, margin - 1e-6);
        if (r_.avoid_our_defense) p = r_.field.push_out_of_our_defense(p, area_margin_ + 1e-6);
        if (r_.avoid_their_defense) p = r_.field.push_out_of_their_defense(p, area_margin_ + 1e-6);
        for (const Disc& d : discs_) {
            const Eigen::Vector2d c = disc_at(d, t);
            const Eigen::Vector2d away = p - c;
            if (away.norm() >= d.radius) continue;
            const Eigen::Vector2d dir = away.norm() > 1e-9 ? Eigen::Vector2d(away.normalized())
                                                           : Eigen::Vector2d((r_.robot.pos - c).normalized());
            p = c + dir * (d.radius + 1e-6);
        }
    }
    if (allowed(p, t)) return p;
    // Crowded: the nearest allowed point on rings around the goal.
    constexpr int kAngles = 24;
    for (int ring = 1; ring <= 60; ++ring) {
        const double radius = 0.05 * ring;
        for (int i = 0; i < kAngles; ++i) {
            const double a = 2 * std::numbers::pi * i / kAngles;
            const Eigen::Vector2d q = goal + radius * Eigen::Vector2d(std::cos(a), std::sin(a));
            if (allowed(q, t)) return q;
        }
    }
    return r_.field.clamp_to_field(goal, margin);
}

double RouteWorld::first_hit(const Trajectory2D& first, const Trajectory2D* second) const {
    const double t1 = first.duration();
    const double total = std::min(kCheckHorizon_s, t1 + (second ? second->duration() : 0.0));
    const auto at = [&](double t) { return (second && t > t1) ? second->at(t - t1).pos : first.at(t).pos; };
    for (double t = kSampleStep_s; t < total + kSampleStep_s; t += kSampleStep_s) {
        const double tt = std::min(t, total);
        if (hits(at(tt), tt)) return tt;
    }
    return std::numeric_limits<double>::infinity();
}

RouteWorld::Hit RouteWorld::what_is_hit(const Eigen::Vector2d& p, double t) const {
    Hit best{p, 0.3, true};
    double deepest = -1e9;
    for (const Disc& d : discs_) {
        const Eigen::Vector2d c = disc_at(d, t);
        const double depth = d.radius - (p - c).norm();
        if (depth > deepest) deepest = depth, best = {c, d.radius, false};
    }
    if (deepest > 0) return best;
    // A defense area or the field edge: pass around a disc the size of the area's half width.
    if (r_.avoid_our_defense && r_.field.in_our_defense(p, area_margin_)) {
        return {{-0.5 * r_.field.length_m, 0}, 0.5 * r_.field.defense_width_m + area_margin_ + 0.1, true};
    }
    if (r_.avoid_their_defense && r_.field.in_their_defense(p, area_margin_)) {
        return {{0.5 * r_.field.length_m, 0}, 0.5 * r_.field.defense_width_m + area_margin_ + 0.1, true};
    }
    return {p, 0.3, true};
}

}  // namespace rd::motion
