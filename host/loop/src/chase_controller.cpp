#include "rd/loop/chase_controller.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace rd::loop {

namespace {

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

soccer::Decision ChaseController::tick(const world::Snapshot& snapshot) {
    soccer::Decision d;
    d.debug.play = "chase";
    d.debug.play_reason = "scripted";
    for (const world::Robot& r : snapshot.ours) {
        if (d.commands.size() == codec::kMaxRobotsPerCommand) break;
        codec::RobotCommand c;
        c.robot_id = r.id;
        c.charge_enable = true;
        soccer::RobotDebug debug;
        debug.id = r.id;
        debug.skill = "chase";
        if (snapshot.ball) {
            const Eigen::Vector2d to_ball = snapshot.ball->pos_m - r.pos_m;
            const double distance = to_ball.norm();
            const double speed = std::min(config_.v_max_mps, config_.gain_per_s * distance);
            const Eigen::Vector2d v_team =
                distance > 1e-9 ? Eigen::Vector2d(to_ball / distance * speed) : Eigen::Vector2d::Zero();
            const Eigen::Vector2d v_robot = Eigen::Rotation2Dd(-r.theta_rad) * v_team;
            const double heading_error = wrap(std::atan2(to_ball.y(), to_ball.x()) - r.theta_rad);
            c.vx_mps = static_cast<float>(v_robot.x());
            c.vy_mps = static_cast<float>(v_robot.y());
            c.omega_radps = static_cast<float>(
                std::clamp(config_.turn_gain_per_s * heading_error, -config_.omega_max_radps, config_.omega_max_radps));
            if (distance < config_.kick_distance_m) {
                c.dribbler_radps = 300.0f;
                c.kick = {codec::KickKind::Straight, static_cast<float>(config_.kick_speed_mps),
                          codec::KickTrigger::WhenBallSensed, 0.5f};
            }
            debug.target_m = snapshot.ball->pos_m;
            debug.route_m = {r.pos_m, snapshot.ball->pos_m};
        }
        d.commands.push_back(c);
        d.debug.robots.push_back(std::move(debug));
    }
    return d;
}

}  // namespace rd::loop
