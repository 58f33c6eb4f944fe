#include "rd/sim/scripted_opponent.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace rd::sim {

namespace {

using referee::Phase;

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// A velocity towards `target`, team frame, capped.
Eigen::Vector2d towards(const Eigen::Vector2d& from, const Eigen::Vector2d& target, double gain, double v_max) {
    const Eigen::Vector2d d = target - from;
    const double n = d.norm();
    if (n < 1e-9) return Eigen::Vector2d::Zero();
    return d / n * std::min(v_max, gain * n);
}

}  // namespace

soccer::Decision ScriptedOpponent::tick(const world::Snapshot& snapshot) {
    soccer::Decision d;
    d.debug.play = "scripted";
    d.debug.play_reason = "baseline";
    const referee::GameState& game = snapshot.referee.game;
    const bool ours = snapshot.referee.ours;
    const bool play =
        game.phase == Phase::Running ||
        (ours && (game.phase == Phase::Kickoff || game.phase == Phase::FreeKick || game.phase == Phase::Penalty));
    const Eigen::Vector2d goal(0.5 * snapshot.field.length_m, 0.0);
    for (const world::Robot& r : snapshot.ours) {
        if (d.commands.size() == codec::kMaxRobotsPerCommand) break;
        codec::RobotCommand c;
        c.robot_id = r.id;
        c.charge_enable = true;
        Eigen::Vector2d v = Eigen::Vector2d::Zero();
        double heading = r.theta_rad;
        if (game.phase != Phase::Halt && snapshot.ball) {
            const Eigen::Vector2d ball = snapshot.ball->pos_m;
            const Eigen::Vector2d u = (goal - ball).normalized();
            heading = std::atan2(u.y(), u.x());
            if (play) {
                const Eigen::Vector2d behind = ball - config_.behind_m * u;
                const Eigen::Vector2d rel = r.pos_m - ball;
                const double along = rel.dot(u);  // < 0: behind the ball
                const double across = std::abs(rel.x() * u.y() - rel.y() * u.x());
                const bool lined_up = along < 0.0 && across < config_.aligned_m;
                v = towards(r.pos_m, lined_up ? Eigen::Vector2d(ball + 0.1 * u) : behind, config_.gain_per_s,
                            config_.v_max_mps);
                if (lined_up || rel.norm() < 0.2) {
                    c.dribbler_radps = 200.0f;
                    c.kick = {codec::KickKind::Straight, static_cast<float>(config_.kick_speed_mps),
                              codec::KickTrigger::WhenBallSensed, 0.5f};
                }
            } else {
                // Out of play: back off from the ball, slowly; our half for a kickoff.
                const Eigen::Vector2d away = r.pos_m - ball;
                if (away.norm() < config_.stop_clearance_m) v = away.normalized() * 1.0;
                const bool kickoff = game.phase == Phase::PrepareKickoff || game.phase == Phase::Kickoff;
                if (kickoff && r.pos_m.x() > -0.3) v.x() = std::min(v.x(), -1.0);
                heading = std::atan2(-away.y(), -away.x());
            }
        }
        const Eigen::Vector2d v_robot = Eigen::Rotation2Dd(-r.theta_rad) * v;
        c.vx_mps = static_cast<float>(v_robot.x());
        c.vy_mps = static_cast<float>(v_robot.y());
        c.omega_radps = game.phase == Phase::Halt
                            ? 0.0f
                            : static_cast<float>(std::clamp(config_.turn_gain_per_s * wrap(heading - r.theta_rad),
                                                            -config_.omega_max_radps, config_.omega_max_radps));
        d.commands.push_back(c);
    }
    return d;
}

}  // namespace rd::sim
