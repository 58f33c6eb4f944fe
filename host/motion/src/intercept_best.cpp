#include "intercept_best.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "rd/motion/ball_roll.hpp"

namespace rd::motion {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRootTolerance_s = 1e-6;  // the plans synchronise to 1 us too
constexpr double kHorizon_s = 60;          // meets later than this are not looked for

// Time at which the ball (on its straight path) first leaves the field; infinite if it
// stops inside; 0 if it is outside already.
double exit_time(const BallRoll& ball, const FieldShape& field) {
    if (!field.inside_field(ball.pos())) return 0;
    const double speed = ball.speed();
    if (speed == 0) return kInf;
    const Eigen::Vector2d dir = ball.vel() / speed;
    double s = kInf;  // distance along dir to the field line
    const double hx = 0.5 * field.length_m, hy = 0.5 * field.width_m;
    if (dir.x() != 0) s = std::min(s, ((dir.x() > 0 ? hx : -hx) - ball.pos().x()) / dir.x());
    if (dir.y() != 0) s = std::min(s, ((dir.y() > 0 ? hy : -hy) - ball.pos().y()) / dir.y());
    if (ball.decel_mps2() <= 0) return s / speed;
    const double disc = speed * speed - 2 * ball.decel_mps2() * s;
    if (disc < 0) return kInf;
    return (speed - std::sqrt(disc)) / ball.decel_mps2();
}

struct Model {
    const InterceptRequest& r;
    BallRoll ball;
    double offset;
    Eigen::Vector2d ball_dir;
    double frame;

    // The target at T and the best splits of both frames tried for it (the ball's and the
    // one along the way to the goal), kept for the last few T: the exact plan at the root
    // that lateness() found would search them again.
    struct Splits {
        double T = -1;
        State2D goal;
        Trajectory2D::Split in_frame, direct;
        double direct_frame = 0;
    };
    mutable std::array<Splits, 4> recent{};
    mutable std::size_t next_recent = 0;

    // The frame along the way to the goal (the other frame tried besides the ball's).
    [[nodiscard]] double direct_frame(const State2D& goal) const {
        const Eigen::Vector2d d = goal.pos - r.robot.pos;
        return d.norm() > 0 ? std::atan2(d.y(), d.x()) : frame;
    }
    [[nodiscard]] State2D target(double T) const {
        return {meet_point(ball.position(T), r.aim, offset, ball_dir), ball.velocity(T)};
    }
    [[nodiscard]] const Splits& splits(double T, const State2D& goal) const {
        for (const Splits& s : recent) {
            if (s.T == T) return s;
        }
        Splits& s = recent[next_recent++ % recent.size()];
        s.T = T;
        s.goal = goal;
        s.direct_frame = direct_frame(goal);
        const auto both = Trajectory2D::search_both(r.robot, goal.pos, goal.vel, r.limits, frame, s.direct_frame);
        s.in_frame = both[0];
        s.direct = both[1];
        return s;
    }
    [[nodiscard]] Trajectory2D plan_to(const State2D& goal, double scale) const {
        const Limits l{r.limits.v_max_mps * scale, r.limits.accel_mps2 * scale, r.limits.decel_mps2 * scale};
        return Trajectory2D::plan_in_frame(r.robot, goal.pos, goal.vel, l, frame);
    }
    // How much later than the ball the robot can be at R'(T) with V'_B(T) (infinite when it
    // cannot match that velocity); the final plan checks that the axes can be synchronised.
    [[nodiscard]] double lateness(double T) const {
        const State2D goal = target(T);
        if (goal.vel.norm() > r.limits.v_max_mps) return kInf;
        const Splits& s = splits(T, goal);
        return std::min(s.in_frame.slower(), s.direct.slower()) - T;
    }
    // A lower bound of lateness(): the 1-D time along the line to R'(T) (a projection of the
    // 2-D problem, so no 2-D plan is faster), at a small part of the cost.
    [[nodiscard]] double lateness_bound(double T) const {
        const State2D goal = target(T);
        const Eigen::Vector2d d = goal.pos - r.robot.pos;
        const double dist = d.norm();
        if (dist == 0) return -T;
        const Eigen::Vector2d e = d / dist;
        return Profile1D::min_time(0, r.robot.vel.dot(e), dist, goal.vel.dot(e), r.limits.v_max_mps,
                                   r.limits.accel_mps2, r.limits.decel_mps2) -
               T;
    }
    // A plan that reaches R'(T) with V'_B(T) exactly at T (false: none).
    [[nodiscard]] bool exact_plan(double T, State2D& goal, Trajectory2D& plan) const {
        goal = target(T);
        if (goal.vel.norm() > r.limits.v_max_mps) return false;
        const Splits& s = splits(T, goal);
        const bool direct_faster = s.direct.slower() < s.in_frame.slower();
        const auto plan_in = [&](const Trajectory2D::Split& split) {
            return Trajectory2D::plan_with_duration(r.robot, goal.pos, goal.vel, r.limits, split, T, plan);
        };
        return plan_in(direct_faster ? s.direct : s.in_frame) || plan_in(direct_faster ? s.in_frame : s.direct);
    }
};

// Illinois regula falsi for f(a) > 0 >= f(b) (or the reverse), a < b.
template <typename F>
double first_root(const F& f, double a, double fa, double b, double fb) {
    int side = 0;
    for (int i = 0; i < 60 && b - a > kRootTolerance_s; ++i) {
        double t = (std::isfinite(fa) && std::isfinite(fb)) ? (a * fb - b * fa) / (fb - fa) : 0.5 * (a + b);
        if (!(t > a && t < b) || i % 6 == 5) t = 0.5 * (a + b);
        const double ft = f(t);
        if ((ft > 0) == (fa > 0)) {
            a = t, fa = ft;
            if (side == -1) fb *= 0.5;
            side = -1;
        } else {
            b = t, fb = ft;
            if (side == 1) fa *= 0.5;
            side = 1;
        }
        if (ft == 0) return t;
    }
    return b;  // the side where the condition holds
}

InterceptResult finish(const InterceptRequest& r, const Model& m, double T, const State2D& goal,
                       const Trajectory2D& plan, bool intercepted, double ball_time) {
    InterceptResult out;
    out.ok = true;
    out.T = T;
    out.meet = goal.pos;
    out.meet_vel = goal.vel;
    out.plan = plan;
    out.command = plan.at(r.period_s).vel;
    if (r.sample_trajectory) out.trajectory = sample_every(plan, T, r.period_s);
    out.intercepted = intercepted;
    out.ball_time_s = ball_time;
    out.offset_used_m = m.offset;
    return out;
}

// The first T in (a, b] at which an exact plan exists, given one at b and none at a (or the
// robot early at a): bisection on that. False when there is none at b after all.
bool meet_in(const Model& m, double a, double b, double& T, State2D& goal, Trajectory2D& plan) {
    State2D mid_goal;
    Trajectory2D mid_plan;
    bool planned_at_b = false;
    for (int i = 0; i < 50 && b - a > kRootTolerance_s; ++i) {
        const double mid = 0.5 * (a + b);
        if (m.exact_plan(mid, mid_goal, mid_plan)) {
            b = mid;
            goal = mid_goal;
            plan = mid_plan;
            planned_at_b = true;
        } else {
            a = mid;
        }
    }
    T = b;
    return planned_at_b || m.exact_plan(b, goal, plan);
}

// From t on, the first T at which the robot can arrive exactly then; the robot may be early
// at t (a ball faster than the robot that it could wait for), so scan for an exact plan.
bool first_exact(const Model& m, double t, double t_end, double& T, State2D& goal, Trajectory2D& plan) {
    for (double prev = t; t <= t_end; prev = t, t += 0.02) {
        if (m.exact_plan(t, goal, plan)) {
            if (t == prev) {
                T = t;
                return true;
            }
            return meet_in(m, prev, t, T, goal, plan);
        }
    }
    return false;
}

// No meet before the ball leaves the field: the point of its in-field path that the robot
// reaches least late, arriving at rest (the ball will have gone, so there is no velocity to
// match). Lateness is judged by the 1-D time along the straight line there (cheap; the
// 2-D plan is made once, to the point chosen).
InterceptResult best_reachable(const InterceptRequest& r, const Model& m, double t_exit) {
    const auto at_rest = [&](double T) { return State2D{m.target(T).pos, {0, 0}}; };
    const auto late = [&](double T) {
        const Eigen::Vector2d d = at_rest(T).pos - r.robot.pos;
        const double dist = d.norm();
        const double v0 = dist > 0 ? r.robot.vel.dot(d / dist) : 0.0;
        return Profile1D::min_time(0, v0, dist, 0, r.limits.v_max_mps, r.limits.accel_mps2, r.limits.decel_mps2) - T;
    };
    constexpr int kSamples = 24;
    double best_t = 0, best = kInf;
    for (int i = 0; i <= kSamples; ++i) {
        const double T = t_exit * i / kSamples;
        if (const double l = late(T); l < best) best = l, best_t = T;
    }
    double a = std::max(0.0, best_t - t_exit / kSamples), b = std::min(t_exit, best_t + t_exit / kSamples);
    constexpr double kGolden = 0.6180339887498949;
    double c = b - kGolden * (b - a), d = a + kGolden * (b - a);
    double fc = late(c), fd = late(d);
    for (int i = 0; i < 20; ++i) {  // golden-section refinement, one new point a step
        if (fc < fd) {
            b = d, d = c, fd = fc;
            c = b - kGolden * (b - a);
            fc = late(c);
        } else {
            a = c, c = d, fc = fd;
            d = a + kGolden * (b - a);
            fd = late(d);
        }
    }
    const double ball_time = 0.5 * (a + b);
    const State2D goal = at_rest(ball_time);
    const Trajectory2D plan = m.plan_to(goal, 1.0);
    return finish(r, m, plan.duration(), goal, plan, false, ball_time);
}

}  // namespace

InterceptResult intercept_best(const InterceptRequest& r) {
    const BallRoll ball{r.ball_pos, r.ball_vel, r.ball_decel_mps2};
    const double speed = ball.speed();
    double offset = r.offset_m;
    if (r.shrink_offset && r.offset_shrink_distance_m > 0) {
        offset *= std::clamp((r.ball_pos - r.robot.pos).norm() / r.offset_shrink_distance_m, 0.0, 1.0);
    }
    const Eigen::Vector2d away = r.ball_pos - r.aim;
    const Eigen::Vector2d ball_dir = speed > 0         ? Eigen::Vector2d(r.ball_vel / speed)
                                     : away.norm() > 0 ? Eigen::Vector2d(away / away.norm())
                                                       : Eigen::Vector2d(1, 0);
    const Model m{r, ball, offset, ball_dir, std::atan2(ball_dir.y(), ball_dir.x())};

    const double t_exit = exit_time(ball, r.field);
    if (t_exit == 0) {
        InterceptResult out;
        out.reason = "the ball is outside the field";
        return out;
    }
    const double t_stop = ball.stop_time();
    const double t_end = std::min({t_exit, t_stop, kHorizon_s});
    // The meet velocity is the ball's: wait until it has slowed below v_max.
    double t = 0;
    if (speed > r.limits.v_max_mps) {
        t = r.ball_decel_mps2 > 0 ? (speed - 0.999 * r.limits.v_max_mps) / r.ball_decel_mps2 : kInf;
        if (t >= t_end) return best_reachable(r, m, std::min(t_exit, kHorizon_s));
    }
    double g = m.lateness(t);
    double T = 0;
    State2D goal;
    Trajectory2D plan;
    if (g <= 0) {
        if (t == 0) return finish(r, m, 0, m.target(0), m.plan_to(m.target(0), 1.0), true, 0);
        if (first_exact(m, t, t_end, T, goal, plan)) return finish(r, m, T, goal, plan, true, T);
    }
    const auto lateness = [&](double at) { return m.lateness(at); };
    while (t < t_end) {
        // Clearly late by the cheap bound: step on without planning.
        const double step = std::isfinite(g) ? std::clamp(0.3 * g, 0.02, 0.2) : 0.1;
        const double next = std::min(t + step, t_end);
        const double b = m.lateness_bound(next);
        const double g_next = b > 0.05 && next < t_end ? b : m.lateness(next);
        if (g_next <= 0) {
            T = first_root(lateness, t, g, next, g_next);
            if (m.exact_plan(T, goal, plan) || meet_in(m, t, next, T, goal, plan)) {
                return finish(r, m, T, goal, plan, true, T);
            }
        }
        t = next, g = g_next;
    }
    if (t_stop <= t_exit && t_stop <= kHorizon_s) {  // the ball stops on the field: meet it at rest
        goal = m.target(t_stop);
        plan = m.plan_to(goal, 1.0);
        return finish(r, m, plan.duration(), goal, plan, true, t_stop);
    }
    return best_reachable(r, m, std::min(t_exit, kHorizon_s));
}

}  // namespace rd::motion
