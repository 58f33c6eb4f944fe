#include "route_world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rd::motion {
namespace {

constexpr double kDepthSlack_m = 1e-3;
constexpr double kCheckHorizon_s = 60;  // motion further ahead is replanned before it matters
// Samples are as far apart as no zone can be reached in between (the robot's fastest speed
// plus the zone's, against the margin left), within these bounds.
constexpr double kMinStep_s = 0.02;
constexpr double kMaxStep_s = 0.25;
constexpr double kSoftStep_s = 0.05;   // inside a soft zone: samples this far apart, for how deep
constexpr double kBrakeSlack_s = 0.3;  // after the braking stop, how long its depth in a zone stays allowed
constexpr double kQuietEnds_m = 0.3;   // Check::margin leaves out the samples this near the ends

}  // namespace

bool RouteWorld::Start::leaves_any() const {
    return std::any_of(leaving.begin(), leaving.end(), [](unsigned char l) { return l != 0; });
}

RouteWorld::RouteWorld(const RouteRequest& request)
    : r_(request),
      area_margin_(request.robot_radius_m + request.clearance_m),
      field_margin_(request.stay_in_field ? request.field_margin_m : request.field.boundary_m - request.robot_radius_m),
      speed_bound_(std::max(request.limits.v_max_mps, request.robot.vel.norm()) * (1 + 1e-6) + 1e-9) {
    const auto add = [&](const Obstacle& o) {
        zones_.push_back(
            {Kind::Disc, o.soft, o.pos, o.vel, o.radius_m + r_.robot_radius_m + r_.clearance_m, o.vel.norm()});
    };
    zones_.reserve(request.obstacles.size() + 4);
    for (const Obstacle& o : request.obstacles) add(o);
    if (request.avoid_ball) add(request.ball);
    // The field lines (plus margin) are a rule; the wall beyond the boundary area is not.
    zones_.push_back({Kind::Field, request.stay_in_field});
    if (request.avoid_our_defense) zones_.push_back({Kind::OurArea, true});
    if (request.avoid_their_defense) zones_.push_back({Kind::TheirArea, true});
}

Eigen::Vector2d RouteWorld::centre(int zone, double t) const {
    const Zone& z = zones_[static_cast<std::size_t>(zone)];
    return z.pos + z.vel * std::clamp(t, 0.0, r_.prediction_horizon_s);
}

double RouteWorld::depth(int zone, const Eigen::Vector2d& p, double t) const {
    const Zone& z = zones_[static_cast<std::size_t>(zone)];
    switch (z.kind) {
        case Kind::Disc: return z.radius - (p - (z.pos + z.vel * std::clamp(t, 0.0, r_.prediction_horizon_s))).norm();
        case Kind::Field: return r_.field.outside_field_depth(p, field_margin_);
        case Kind::OurArea: return r_.field.our_defense_depth(p, area_margin_);
        case Kind::TheirArea: return r_.field.their_defense_depth(p, area_margin_);
    }
    return 0;
}

bool RouteWorld::allowed(const Eigen::Vector2d& p, double t) const {
    for (int z = 0; z < zone_count(); ++z) {
        if (depth(z, p, t) > 0) return false;
    }
    return true;
}

Eigen::Vector2d RouteWorld::nearest_allowed(const Eigen::Vector2d& goal, double t, double gap) const {
    if (allowed(goal, t)) return goal;
    Eigen::Vector2d p = goal;
    for (int pass = 0; pass < 4 && !allowed(p, t); ++pass) {  // push out of what holds it, in turn
        for (int z = 0; z < zone_count(); ++z) {
            const Zone& zone = zones_[static_cast<std::size_t>(z)];
            switch (zone.kind) {
                case Kind::Field: p = r_.field.clamp_to_field(p, field_margin_ - gap); break;
                case Kind::OurArea: p = r_.field.push_out_of_our_defense(p, area_margin_ + gap); break;
                case Kind::TheirArea: p = r_.field.push_out_of_their_defense(p, area_margin_ + gap); break;
                case Kind::Disc: {
                    const Eigen::Vector2d c = centre(z, t), away = p - c;
                    if (away.norm() >= zone.radius) break;
                    const Eigen::Vector2d from_robot = r_.robot.pos - c;
                    const Eigen::Vector2d dir = away.norm() > 1e-9         ? Eigen::Vector2d(away.normalized())
                                                : from_robot.norm() > 1e-9 ? Eigen::Vector2d(from_robot.normalized())
                                                                           : Eigen::Vector2d(1, 0);
                    p = c + dir * (zone.radius + gap);
                    break;
                }
            }
        }
    }
    if (allowed(p, t)) return p;
    // Crowded: the nearest allowed point lies on the edge of a disc near the goal (or where two
    // meet): points round each, the nearest allowed one.
    constexpr int kAround = 24;
    double best = kNever;
    Eigen::Vector2d best_point = goal;
    for (int z = 0; z < zone_count(); ++z) {
        if (!is_disc(z)) continue;
        const Eigen::Vector2d c = centre(z, t);
        const double rim = radius(z) + gap;
        if ((c - goal).norm() > rim + 1.5) continue;
        for (int i = 0; i < kAround; ++i) {
            const double a = 2 * std::numbers::pi * i / kAround;
            const Eigen::Vector2d q = c + rim * Eigen::Vector2d(std::cos(a), std::sin(a));
            const double d = (q - goal).norm();
            if (d < best && allowed(q, t)) best = d, best_point = q;
        }
    }
    if (std::isfinite(best)) return best_point;
    // Nothing near: rings round the goal.
    for (int ring = 1; ring <= 60; ++ring) {
        for (int i = 0; i < kAround; ++i) {
            const double a = 2 * std::numbers::pi * i / kAround;
            const Eigen::Vector2d q = goal + 0.05 * ring * Eigen::Vector2d(std::cos(a), std::sin(a));
            if (allowed(q, t)) return q;
        }
    }
    return r_.field.clamp_to_field(goal, field_margin_);
}

void RouteWorld::allow_braking(Start& start, const State2D& robot, const Limits& limits) const {
    const double v = robot.vel.norm();
    if (v < 1e-6) return;
    // Braking at once runs straight to the stop, the fraction f of the way at t = T (1 - sqrt(1 - f)).
    const double stop_time = v / limits.decel_mps2, reach = 0.5 * v * stop_time;
    const Eigen::Vector2d way = robot.vel * (0.5 * stop_time);
    constexpr int kSamples = 8;
    for (int z = 0; z < zone_count(); ++z) {
        const auto i = static_cast<std::size_t>(z);
        if (!zones_[i].soft || start.leaving[i] || depth(z, robot.pos, 0) < -reach - 0.1) continue;
        double deepest = 0;
        for (int k = 1; k <= kSamples; ++k) {
            const double f = static_cast<double>(k) / kSamples;
            deepest = std::max(deepest, depth(z, robot.pos + way * f, stop_time * (1 - std::sqrt(1 - f))));
        }
        if (deepest <= start.allowance[i]) continue;
        start.allowance[i] = deepest + kDepthSlack_m;
        start.until[i] = stop_time + kBrakeSlack_s;
    }
}

bool RouteWorld::crosses_standing_disc(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double slack_m) const {
    const Eigen::Vector2d ab = b - a;
    const double n = ab.squaredNorm();
    for (const Zone& z : zones_) {
        if (z.kind != Kind::Disc || z.speed != 0) continue;
        const double r = z.radius - slack_m;
        if (r <= 0 || (a - z.pos).squaredNorm() < z.radius * z.radius ||
            (b - z.pos).squaredNorm() < z.radius * z.radius) {
            continue;
        }
        const double s = n > 0 ? std::clamp((z.pos - a).dot(ab) / n, 0.0, 1.0) : 0.0;
        if ((a + s * ab - z.pos).squaredNorm() < r * r) return true;
    }
    return false;
}

RouteWorld::Start RouteWorld::start_at(const Eigen::Vector2d& p, double t, bool leave, double deadline) const {
    Start s;
    s.allowance.resize(zones_.size(), kDepthSlack_m);
    s.until.resize(zones_.size(), kNever);
    s.leaving.resize(zones_.size(), 0);
    s.deadline = deadline;
    for (int z = 0; z < zone_count(); ++z) {
        const double d = depth(z, p, t);
        if (d <= kDepthSlack_m) continue;
        if (leave) {
            s.leaving[static_cast<std::size_t>(z)] = 1;
        } else {
            s.allowance[static_cast<std::size_t>(z)] = d + kDepthSlack_m;
        }
    }
    return s;
}

bool RouteWorld::may_touch(int zone, const std::array<Eigen::Vector2d, 2>& box, double t_begin, double t_end,
                           double allowance) const {
    const Zone& z = zones_[static_cast<std::size_t>(zone)];
    const auto overlaps = [&](const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
        return box[0].x() < hi.x() && lo.x() < box[1].x() && box[0].y() < hi.y() && lo.y() < box[1].y();
    };
    const double hx = 0.5 * r_.field.length_m, hw = 0.5 * r_.field.defense_width_m;
    const double inner = r_.field.defense_depth_m + area_margin_;
    switch (z.kind) {
        case Kind::Disc: {
            const Eigen::Vector2d a = centre(zone, t_begin), b = centre(zone, t_end);
            const double reach = z.radius - allowance;
            return overlaps(a.cwiseMin(b).array() - reach, a.cwiseMax(b).array() + reach);
        }
        case Kind::Field: {
            const double fx = hx + field_margin_ + allowance, fy = 0.5 * r_.field.width_m + field_margin_ + allowance;
            return !(box[0].x() > -fx && box[1].x() < fx && box[0].y() > -fy && box[1].y() < fy);
        }
        case Kind::OurArea: return overlaps({-hx - area_margin_, -hw - area_margin_}, {-hx + inner, hw + area_margin_});
        case Kind::TheirArea: return overlaps({hx - inner, -hw - area_margin_}, {hx + area_margin_, hw + area_margin_});
    }
    return true;
}

RouteWorld::Checker::Checker(const RouteWorld& world, double t0, const Start& start, bool full,
                             const std::array<Eigen::Vector2d, 2>& ends)
    : w_(world), t0_(t0), start_(start), full_(full), ends_(ends) {
    w_.left_.assign(w_.zones_.size(), 0);
}

bool RouteWorld::Checker::hit(int z, double t, double excess) {
    if (t < out_.first_time) out_.first_time = t, out_.first_zone = z;
    if (w_.zones_[static_cast<std::size_t>(z)].soft) {
        out_.soft_hit = std::min(out_.soft_hit, t);
        out_.soft_depth = std::max(out_.soft_depth, excess);
        return !full_;
    }
    out_.hard_hit = t;
    return true;
}

bool RouteWorld::Checker::extend(const RouteMotion& motion) {
    if (stopped_) return false;
    const double end = std::min(motion.duration(), kCheckHorizon_s);
    const auto& zones = w_.zones_;
    std::vector<unsigned char>& left = w_.left_;
    std::vector<int>& active = w_.active_;
    for (;;) {
        // Each leg checks only the zones its box can meet (the way-out zones always).
        while (tau_ >= leg_end_ && leg_ + 1 < motion.legs()) {
            ++leg_;
            const double begin = motion.leg_start(leg_);
            leg_end_ = begin + motion.leg(leg_).duration();
            const std::array<Eigen::Vector2d, 2> box = motion.leg(leg_).extent();
            active.clear();
            for (int z = 0; z < w_.zone_count(); ++z) {
                const auto i = static_cast<std::size_t>(z);
                if ((start_.leaving[i] && !left[i]) ||
                    w_.may_touch(z, box, t0_ + begin, t0_ + leg_end_, start_.allowance[i])) {
                    active.push_back(z);
                }
            }
        }
        const Eigen::Vector2d p = motion.at(tau_, cursor_).pos;
        const double t = t0_ + tau_;
        const bool moving = t < w_.r_.prediction_horizon_s;
        const bool counts = (p - ends_[0]).squaredNorm() > kQuietEnds_m * kQuietEnds_m &&
                            (p - ends_[1]).squaredNorm() > kQuietEnds_m * kQuietEnds_m;
        double step = kMaxStep_s;
        for (const int z : active) {
            const auto i = static_cast<std::size_t>(z);
            const Zone& zone = zones[i];
            const double closing = w_.speed_bound_ + (moving ? zone.speed : 0.0);
            const double d = w_.depth(z, p, t);
            if (start_.leaving[i] && !left[i]) {
                if (d <= 0) {
                    left[i] = 1;
                } else if (t > start_.deadline) {
                    if (hit(z, t, d)) return !(stopped_ = true);
                    step = std::min(step, kSoftStep_s);
                    continue;
                } else {
                    continue;  // on its way out
                }
            }
            const double excess = d - (t <= start_.until[i] ? start_.allowance[i] : kDepthSlack_m);
            if (excess > 0) {
                if (hit(z, t, excess)) return !(stopped_ = true);
                step = std::min(step, kSoftStep_s);  // how deep it goes
                continue;
            }
            if (counts) out_.margin = std::min(out_.margin, -excess);
            step = std::min(step, -excess / closing);
        }
        if (tau_ >= end) return true;
        // Not past the end of the leg: the next one may meet zones this one cannot.
        const double next = tau_ + std::clamp(step, kMinStep_s, kMaxStep_s);
        tau_ = std::min(next, leg_ + 1 < motion.legs() ? leg_end_ : end);
    }
}

RouteWorld::Check RouteWorld::check(const RouteMotion& motion, double t0, const Start& start, bool full) const {
    Checker checker(*this, t0, start, full);
    checker.extend(motion);
    return checker.result();
}

RouteWorld::Hit RouteWorld::what_is_hit(int zone, const Eigen::Vector2d& p, double t) const {
    switch (zones_[static_cast<std::size_t>(zone)].kind) {
        case Kind::Disc: return {centre(zone, t), radius(zone), false};
        case Kind::OurArea:  // pass round a disc the size of the area's half width
            return {{-0.5 * r_.field.length_m, 0}, 0.5 * r_.field.defense_width_m + area_margin_ + 0.1, true};
        case Kind::TheirArea:
            return {{0.5 * r_.field.length_m, 0}, 0.5 * r_.field.defense_width_m + area_margin_ + 0.1, true};
        case Kind::Field: break;
    }
    return {p, 0.3, true};
}

}  // namespace rd::motion
