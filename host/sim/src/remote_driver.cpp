#include "rd/sim/remote_driver.hpp"

#include <cmath>

#include "motion/kinematics.hpp"
#include "rd/codec/command_frame.hpp"

namespace rd::sim {

namespace {

constexpr float kArmTimeout_s = 0.25f;
constexpr std::uint16_t kHostAddress = 0;

const char* color(TeamColor t) { return t == TeamColor::Yellow ? "yellow" : "blue"; }

struct Body {
    double vx = 0.0, vy = 0.0, omega = 0.0;
};

Body body_of(const RemoteMove& move, double heading_rad, const fw::OmniGeometry& geometry) {
    return std::visit(
        [&](const auto& m) -> Body {
            using T = std::decay_t<decltype(m)>;
            if constexpr (std::is_same_v<T, LocalVelocity>) {
                return {m.forward_mps, m.left_mps, m.angular_radps};
            } else if constexpr (std::is_same_v<T, GlobalVelocity>) {
                const double c = std::cos(heading_rad);
                const double s = std::sin(heading_rad);
                return {c * m.x_mps + s * m.y_mps, -s * m.x_mps + c * m.y_mps, m.angular_radps};
            } else {
                fw::OmniKinematics k;
                (void)k.configure(geometry);  // the robot's own geometry configured it already
                fw::WheelSpeeds w{};
                const double per = m.unit == WheelUnit::FloorMps ? 1.0 / geometry.wheel_radius_m : 1.0;
                for (std::size_t i = 0; i < w.size(); ++i) w[i] = static_cast<float>(m.speeds[i] * per);
                const fw::BodyVelocity b = k.to_body(w);
                return {b.vx_mps, b.vy_mps, b.omega_radps};
            }
        },
        move);
}

}  // namespace

RemoteDriver::RemoteDriver(SimWorld& world, std::array<bool, 2> external)
    : world_(world), external_(external), next_sequence_(2 * world.robots_per_team(), 0) {}

std::optional<RemoteIssue> RemoteDriver::robot_known(TeamColor team, std::uint32_t id) const {
    if (id < world_.robots_per_team()) return std::nullopt;
    return RemoteIssue{"UNKNOWN_ROBOT", std::string(color(team)) + " robot " + std::to_string(id) +
                                            ": the field has robots 0.." +
                                            std::to_string(world_.robots_per_team() - 1) + " a side"};
}

std::optional<RemoteIssue> RemoteDriver::command(const RemoteCommand& c) {
    auto refuse = [&](RemoteIssue issue) {
        ++stats_.refused;
        return std::optional<RemoteIssue>(std::move(issue));
    };
    if (auto unknown = robot_known(c.team, c.id)) return refuse(*unknown);
    const std::string who = std::string(color(c.team)) + " robot " + std::to_string(c.id);
    if (!external(c.team))
        return refuse({"NOT_EXTERNAL", who + ": its team is played by rd's own host (rd sim --opponent external)"});
    simboard::SimRobot& robot = world_.robot(c.team, c.id);
    if (!robot.powered()) return refuse({"ROBOT_OFF", who + ": the robot is off"});

    const Body b = body_of(c.move, world_.robot_state(c.team, c.id).theta_rad, robot.boot().config.motion.geometry);
    codec::CommandFrame frame;
    frame.team_id = robot.config().team_id;
    std::uint16_t& next = next_sequence_[static_cast<std::size_t>(c.team) * world_.robots_per_team() + c.id];
    const std::uint16_t last = robot.firmware().link().status().last_sequence;
    if (!codec::sequence_newer(next, last)) next = static_cast<std::uint16_t>(last + 1);
    frame.sequence = next++;
    frame.robot_count = 1;
    codec::RobotCommand& r = frame.robots[0];
    r.robot_id = static_cast<std::uint8_t>(c.id);
    r.vx_mps = static_cast<float>(b.vx);
    r.vy_mps = static_cast<float>(b.vy);
    r.omega_radps = static_cast<float>(b.omega);
    r.dribbler_radps = static_cast<float>(c.dribbler_radps);
    if (c.kick_speed_mps > 0.0) {
        r.kick.kind = c.chip ? codec::KickKind::Chip : codec::KickKind::Straight;
        r.kick.speed_mps = static_cast<float>(c.kick_speed_mps);
        r.kick.trigger = codec::KickTrigger::WhenBallSensed;
        r.kick.arm_timeout_s = kArmTimeout_s;
    }
    r.charge_enable = true;
    std::array<std::uint8_t, codec::kMaxCommandFrameBytes> bytes{};
    const codec::EncodeResult e = codec::encode_command(frame, bytes);
    if (e.error != codec::EncodeError::Ok) return refuse({"ENCODE", who + ": the command frame could not be made"});
    if (!robot.modem().deliver(kHostAddress, std::span(bytes).first(e.size),
                               static_cast<simboard::Nanos>(world_.now_ns())))
        return refuse({"BUSY", who + ": its modem's buffer is full (commands come faster than its serial line)"});
    ++stats_.commands;
    return std::nullopt;
}

void RemoteDriver::teleport_ball(const BallTeleport& t) {
    const BallState now = world_.physics().ball();
    const Eigen::Vector3d pos(t.x_m.value_or(now.pos_m.x()), t.y_m.value_or(now.pos_m.y()),
                              t.z_m.value_or(now.pos_m.z()));
    const Eigen::Vector3d vel(t.vx_mps.value_or(now.vel_mps.x()), t.vy_mps.value_or(now.vel_mps.y()),
                              t.vz_mps.value_or(now.vel_mps.z()));
    world_.teleport_ball(pos, vel, t.roll);
    ++stats_.teleports;
}

std::optional<RemoteIssue> RemoteDriver::teleport_robot(const RobotTeleport& t) {
    if (auto unknown = robot_known(t.team, t.id)) {
        ++stats_.refused;
        return unknown;
    }
    if (t.present && !*t.present) {
        ++stats_.refused;
        return RemoteIssue{"UNSUPPORTED", std::string(color(t.team)) + " robot " + std::to_string(t.id) +
                                              ": robots stay on the field here (present/turnon false)"};
    }
    const PlanarState now = world_.robot_state(t.team, t.id);
    const Eigen::Vector2d pos(t.x_m.value_or(now.pos_m.x()), t.y_m.value_or(now.pos_m.y()));
    world_.place_robot(t.team, t.id, pos, t.orientation_rad.value_or(now.theta_rad));
    world_.set_robot_velocity(t.team, t.id, {t.vx_mps, t.vy_mps}, t.angular_radps);
    ++stats_.teleports;
    return std::nullopt;
}

bool RemoteDriver::ball_contact(TeamColor team, std::uint32_t id) const {
    if (id >= world_.robots_per_team()) return false;
    return world_.holding(team, id) || world_.robot(team, id).ball_at_kick_bar();
}

}  // namespace rd::sim
