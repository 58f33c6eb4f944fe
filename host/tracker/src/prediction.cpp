#include "rd/tracker/prediction.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "rd/tracker/ball_flight.hpp"
#include "rd/tracker/ball_motion.hpp"
#include "rd/tracker/robot_filter.hpp"

namespace rd::tracker {

namespace {

void constant_velocity(RobotEstimate& r, double dt) {
    r.pos_m += r.vel_mps * dt;
    r.theta_rad = wrap_angle(r.theta_rad + r.omega_radps * dt);
}

void follow_commands(RobotEstimate& r, std::uint8_t id, double t0, double t1, const CommandHistory& commands,
                     const LatencyConfig& config) {
    double t = t0;
    // Bounded: the horizon is capped and the step is positive.
    const double step = std::max(config.command_step_s, 1e-4);
    while (t < t1) {
        const double dt = std::min(step, t1 - t);
        const auto cmd = commands.at(id, t - config.command_latency_s);
        if (cmd) {
            const Eigen::Rotation2Dd rot(r.theta_rad);
            r.vel_mps = rot * Eigen::Vector2d(cmd->vx_mps, cmd->vy_mps);
            r.omega_radps = cmd->omega_radps;
        }
        constant_velocity(r, dt);
        t += dt;
    }
}

}  // namespace

Estimates predict_ahead(const Estimates& now, double t_target_s, vision::TeamColor ours, const CommandHistory& commands,
                        const TrackerConfig& config) {
    Estimates out = now;
    const double horizon = std::clamp(t_target_s - now.t_s, 0.0, config.latency.max_horizon_s);
    out.t_s = now.t_s + horizon;
    if (out.ball && out.ball->in_flight) {
        // In flight: the parabola, and the hops after it.
        Hop h;
        h.t0_s = now.t_s;
        h.pos_m << out.ball->pos_m, out.ball->height_m;
        h.vel_mps << out.ball->vel_mps, out.ball->vz_mps;
        const HopDamping d{config.ball.hop_damping_xy_first, config.ball.hop_damping_xy_other,
                           config.ball.hop_damping_z};
        // Bounded: the horizon is at most max_horizon_s, and each hop lasts a while or ends the loop.
        // A hop bounces when it comes down fast enough (it may start on its way down: now).
        for (int i = 0;
             i < 8 && out.t_s > h.landing_s() && -h.vel_at(h.landing_s()).z() >= config.ball.flight_end_vz_mps; ++i)
            h = h.bounced(d, false);
        const Eigen::Vector3d p = h.pos_at(out.t_s);
        const Eigen::Vector3d v = h.vel_at(out.t_s);
        out.ball->pos_m = p.head<2>();
        out.ball->vel_mps = v.head<2>();
        out.ball->spin_vel_mps = out.ball->vel_mps;
        out.ball->height_m = std::max(0.0, p.z());
        out.ball->vz_mps = v.z();
        out.ball->landing_m = h.landing_m();  // of the hop it is on by then
        out.ball->landing_s = h.landing_s();
    } else if (out.ball) {
        // The ball's own model as estimated (slide, switch, roll); no walls this far ahead.
        BallParams p;
        p.roll_decel_mps2 = out.ball->roll_decel_mps2;
        p.slide_decel_mps2 = out.ball->slide_decel_mps2;
        p.k_switch = config.ball.k_switch;
        const BallKinematics b =
            propagate({out.ball->pos_m, out.ball->vel_mps, out.ball->spin_vel_mps}, now.t_s, horizon, p);
        out.ball->pos_m = b.pos_m;
        out.ball->vel_mps = b.vel_mps;
        out.ball->spin_vel_mps = b.spin_vel_mps;
    }
    for (std::size_t team = 0; team < 2; ++team) {
        const bool is_ours = team == static_cast<std::size_t>(ours);
        for (std::size_t id = 0; id < kRobotIds; ++id) {
            auto& r = out.teams[team][id];
            if (!r) continue;
            if (is_ours) {
                follow_commands(*r, static_cast<std::uint8_t>(id), now.t_s, out.t_s, commands, config.latency);
            } else {
                constant_velocity(*r, horizon);
            }
        }
    }
    return out;
}

}  // namespace rd::tracker
