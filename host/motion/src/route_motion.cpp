#include "route_motion.hpp"

#include <algorithm>
#include <cmath>

namespace rd::motion {
namespace {

constexpr double kViaSpeedShare = 0.7;  // of v_max, at most, through a via point
constexpr double kReachShare = 0.8;     // of the speed the leg to a via could reach at full acceleration

}  // namespace

bool RouteMotion::add(const Trajectory2D& leg) {
    if (count_ == kMaxLegs) return false;
    new (store_.data() + slot(count_)) Trajectory2D(leg);
    start_[static_cast<std::size_t>(count_)] = duration_;
    duration_ += leg.duration();
    ++count_;
    return true;
}

void RouteMotion::copy_from(const RouteMotion& other) {
    for (int i = 0; i < other.count_; ++i) new (store_.data() + slot(i)) Trajectory2D(other.leg(i));
    start_ = other.start_;
    count_ = other.count_;
    duration_ = other.duration_;
}

State2D RouteMotion::at(double t) const {
    if (count_ == 0) return {};
    int i = count_ - 1;
    while (i > 0 && start_[static_cast<std::size_t>(i)] > t) --i;
    return leg(i).at(t - start_[static_cast<std::size_t>(i)]);
}

State2D RouteMotion::at(double t, Cursor& cursor) const {
    if (count_ == 0) return {};
    while (cursor.leg + 1 < count_ && start_[static_cast<std::size_t>(cursor.leg + 1)] <= t) {
        ++cursor.leg;
        cursor.inner = {};
    }
    return leg(cursor.leg).at(t - start_[static_cast<std::size_t>(cursor.leg)], cursor.inner);
}

Eigen::Vector2d via_velocity(const State2D& from, const Eigen::Vector2d& via, const Eigen::Vector2d& next,
                             const Limits& limits) {
    const Eigen::Vector2d in = via - from.pos, on = next - via;
    const double l_in = in.norm(), l_on = on.norm();
    if (l_in < 1e-6 || l_on < 1e-6) return {0, 0};
    const Eigen::Vector2d e = in / l_in;
    const double turn_cos = e.dot(on) / l_on;
    if (turn_cos <= 0) return {0, 0};
    const double v0 = std::max(0.0, from.vel.dot(e));
    const double reach = kReachShare * std::sqrt(v0 * v0 + 2 * limits.accel_mps2 * l_in);
    const double stop = std::sqrt(2 * limits.decel_mps2 * l_on);
    return e * (std::min({kViaSpeedShare * limits.v_max_mps, reach, stop}) * turn_cos);
}

bool add_leg(State2D& at, const Eigen::Vector2d& via, const Eigen::Vector2d& next, const Limits& limits,
             RouteMotion& out) {
    if (out.legs() == RouteMotion::kMaxLegs) return false;
    const Eigen::Vector2d pass = via_velocity(at, via, next, limits);
    for (const double share : {1.0, 0.5, 0.0}) {
        const Trajectory2D leg = Trajectory2D::plan(at, via, pass * share, limits);
        if (leg.synchronized()) {
            out.add(leg);
            at = {via, pass * share};
            return true;
        }
    }
    return false;
}

bool chain(const State2D& from, std::span<const Eigen::Vector2d> vias, const Eigen::Vector2d& to,
           const Eigen::Vector2d& to_vel, const Limits& limits, RouteMotion& out) {
    if (out.legs() + static_cast<int>(vias.size()) + 1 > RouteMotion::kMaxLegs) return false;
    State2D at = from;
    for (std::size_t i = 0; i < vias.size(); ++i) {
        if (!add_leg(at, vias[i], i + 1 < vias.size() ? vias[i + 1] : to, limits, out)) return false;
    }
    out.add(Trajectory2D::plan(at, to, to_vel, limits));
    return true;
}

}  // namespace rd::motion
