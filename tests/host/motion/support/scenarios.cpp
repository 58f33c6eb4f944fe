#include "scenarios.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rd/motion/ball_roll.hpp"
#include "reach_reference.hpp"

namespace rd::motion::testing {

std::uint64_t Random::next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

double Random::uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }

InterceptRequest random_scenario(Random& random, Method method) {
    InterceptRequest r;
    r.method = method;
    r.limits = {2.0, 3.0, 3.0};
    r.ball_decel_mps2 = 0.4;
    r.offset_m = 0.09;
    r.aim = {4.5, 0.0};
    // One draw a statement: a call's arguments are drawn in the compiler's order (GCC the last
    // first, clang the first), and the scenarios must be the same with both (GCC's kept).
    const auto point = [&] {
        const double y = random.uniform(-3.0, 3.0);
        const double x = random.uniform(-4.5, 4.5);
        return Eigen::Vector2d(x, y);
    };
    const auto vector = [&](double lo, double hi) {
        const double a = random.uniform(-std::numbers::pi, std::numbers::pi), s = random.uniform(lo, hi);
        return Eigen::Vector2d(s * std::cos(a), s * std::sin(a));
    };
    r.ball_pos = point();
    r.ball_vel = vector(0.5, 5.0);
    r.robot.pos = point();
    r.robot.vel = vector(0.0, 1.5);
    return r;
}

bool ball_stays_on_field(const InterceptRequest& r) {
    const BallRoll ball{r.ball_pos, r.ball_vel, r.ball_decel_mps2};
    return r.field.inside_field(ball.position(ball.stop_time()));
}

std::string check_feasible(const InterceptRequest& r, const InterceptResult& res) {
    if (!res.ok) return "not ok: " + res.reason;
    const double v_lim = std::max(r.limits.v_max_mps, r.robot.vel.norm()) * (1 + 1e-6) + 1e-9;
    const double a_lim = std::max(r.limits.accel_mps2, r.limits.decel_mps2) * (1 + 1e-6) + 1e-9;
    for (double t = 0; t <= res.T; t += 1e-3) {
        const State2D s = res.plan.at(t);
        if (s.vel.norm() > v_lim) return "speed " + std::to_string(s.vel.norm()) + " at t=" + std::to_string(t);
        if (res.plan.accel_at(t).norm() > a_lim) return "acceleration too high at t=" + std::to_string(t);
    }
    const State2D end = res.plan.at(res.T);
    if ((end.pos - res.meet).norm() > 1e-4) return "does not end at meet";
    if ((end.vel - res.meet_vel).norm() > 1e-4) return "does not end at meet_vel";
    if (res.trajectory.empty() || res.trajectory.back()[0] != res.T) return "samples do not end at T";
    for (std::size_t i = 0; i + 1 < res.trajectory.size(); ++i) {
        if (std::abs(res.trajectory[i][0] - static_cast<double>(i) * r.period_s) > 1e-12) return "sample times";
    }
    return {};
}

double reference_meet_time(const InterceptRequest& r, int steps) {
    const BallRoll ball{r.ball_pos, r.ball_vel, r.ball_decel_mps2};
    const double speed = ball.speed();
    const Eigen::Vector2d dir = speed > 0 ? Eigen::Vector2d(r.ball_vel / speed) : Eigen::Vector2d(1, 0);
    MovingTarget target;
    target.at = [&](double T) {
        ReachProblem p;
        p.p0 = r.robot.pos;
        p.v0 = r.robot.vel;
        p.p1 = meet_point(ball.position(T), r.aim, r.offset_m, dir);
        p.v1 = ball.velocity(T);
        p.v_max = r.limits.v_max_mps;
        p.accel = r.limits.accel_mps2;
        return p;
    };
    target.allowed = [&](double T) { return r.field.inside_field(ball.position(T)); };
    const double t_stop = ball.stop_time();
    return earliest_reach(target, 0.0, std::min(t_stop, 30.0) + 15.0, steps);
}

}  // namespace rd::motion::testing
