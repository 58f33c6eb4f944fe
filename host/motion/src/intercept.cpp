#include "rd/motion/intercept.hpp"

#include <cmath>

#include "intercept_best.hpp"
#include "rd/motion/intercept_paper.hpp"

namespace rd::motion {
namespace {

bool finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

std::string check_request(const InterceptRequest& r) {
    if (!finite(r.robot.pos) || !finite(r.robot.vel) || !finite(r.ball_pos) || !finite(r.ball_vel) || !finite(r.aim) ||
        !std::isfinite(r.offset_m) || !std::isfinite(r.ball_decel_mps2)) {
        return "non-finite input";
    }
    if (!(r.limits.v_max_mps > 0 && r.limits.accel_mps2 > 0 && r.limits.decel_mps2 > 0) ||
        !std::isfinite(r.limits.v_max_mps + r.limits.accel_mps2 + r.limits.decel_mps2)) {
        return "limits must be positive and finite";
    }
    if (!(r.period_s >= 1e-4) || !std::isfinite(r.period_s)) return "period must be at least 0.1 ms";
    if (r.ball_decel_mps2 < 0) return "ball deceleration must not be negative";
    if (r.offset_m < 0) return "offset must not be negative";
    return {};
}

InterceptResult paper(const InterceptRequest& r) {
    InterceptResult out;
    const PaperSolution s = solve_paper(r);
    out.T = s.T;
    out.offset_used_m = r.offset_m;
    if (!s.converged || !s.profile_valid || !s.q_done_by_T) {
        out.reason = "paper: " + s.failure;
        return out;
    }
    out.ok = true;
    out.meet = s.meet;
    out.meet_vel = s.meet_vel;
    out.plan = Trajectory2D::from_axes(r.robot.pos, s.p, s.p_profile, s.q_profile);
    out.command = out.plan.at(r.period_s).vel;
    if (r.sample_trajectory) out.trajectory = sample_every(out.plan, s.T, r.period_s);
    return out;
}

}  // namespace

Eigen::Vector2d meet_point(const Eigen::Vector2d& b, const Eigen::Vector2d& g, double l,
                           const Eigen::Vector2d& fallback_dir) {
    const Eigen::Vector2d gb = b - g;
    const double n = gb.norm();
    return b + l * (n > 0 ? Eigen::Vector2d(gb / n) : fallback_dir);
}

InterceptResult intercept(const InterceptRequest& request) {
    if (std::string problem = check_request(request); !problem.empty()) {
        InterceptResult out;
        out.reason = std::move(problem);
        return out;
    }
    return request.method == Method::Paper ? paper(request) : intercept_best(request);
}

}  // namespace rd::motion
