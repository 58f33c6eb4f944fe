#include "rd/sim/sim_protocol.hpp"

#include <numbers>

#include "rd/proto/wire_bytes.hpp"
#include "remote_checks.hpp"
#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_robot_control.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"

namespace rd::sim {

namespace {

using detail::bad_value;
using detail::finite;
using detail::position;

constexpr double kRpmToRadps = 2.0 * std::numbers::pi / 60.0;
constexpr double kMaxSimulationSpeed = 1000.0;

Result<RemoteCommand, RemoteDecodeError> command(const proto::RobotCommand& c, TeamColor team) {
    const std::string who = "robot " + std::to_string(c.id());
    if (!detail::robot_id(c.id())) return bad_value(who + ": ids are 0..15");
    RemoteCommand out;
    out.team = team;
    out.id = c.id();
    const auto& m = c.move_command();
    switch (m.command_case()) {
        case proto::RobotMoveCommand::kWheelVelocity: {
            const auto& w = m.wheel_velocity();
            out.move =
                WheelVelocity{{w.front_left(), w.back_left(), w.back_right(), w.front_right()}, WheelUnit::FloorMps};
            break;
        }
        case proto::RobotMoveCommand::kLocalVelocity: {
            const auto& v = m.local_velocity();
            out.move = LocalVelocity{v.forward(), v.left(), v.angular()};
            break;
        }
        case proto::RobotMoveCommand::kGlobalVelocity: {
            const auto& v = m.global_velocity();
            out.move = GlobalVelocity{v.x(), v.y(), v.angular()};
            break;
        }
        case proto::RobotMoveCommand::COMMAND_NOT_SET: break;  // stand still
    }
    const bool finite_move = std::visit(
        [](const auto& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, WheelVelocity>) {
                for (const double s : v.speeds)
                    if (!finite(s)) return false;
                return true;
            } else if constexpr (std::is_same_v<T, LocalVelocity>) {
                return finite(v.forward_mps) && finite(v.left_mps) && finite(v.angular_radps);
            } else {
                return finite(v.x_mps) && finite(v.y_mps) && finite(v.angular_radps);
            }
        },
        out.move);
    if (!finite_move || !finite(c.kick_speed()) || !finite(c.kick_angle()) || !finite(c.dribbler_speed()))
        return bad_value(who + ": a value is not a finite number");
    out.kick_speed_mps = std::max(0.0, static_cast<double>(c.kick_speed()));
    out.chip = c.kick_angle() > 0.0f;
    out.dribbler_radps = std::max(0.0, c.dribbler_speed() * kRpmToRadps);
    return out;
}

std::optional<TeamColor> team_of(const proto::RobotId& id) {
    if (id.team() == proto::YELLOW) return TeamColor::Yellow;
    if (id.team() == proto::BLUE) return TeamColor::Blue;
    return std::nullopt;
}

Result<RobotTeleport, RemoteDecodeError> robot(const proto::TeleportRobot& t) {
    const auto team = team_of(t.id());
    if (!team) return bad_value("teleport_robot: the robot's team is neither YELLOW nor BLUE");
    if (!t.id().has_id() || !detail::robot_id(t.id().id())) return bad_value("teleport_robot: ids are 0..15");
    if (!position(t.x()) || !position(t.y()) || !finite(t.orientation()) || !finite(t.v_x()) || !finite(t.v_y()) ||
        !finite(t.v_angular()))
        return bad_value("teleport_robot: a value is not finite or a position is beyond 20 m");
    RobotTeleport out;
    out.team = *team;
    out.id = t.id().id();
    if (t.has_x()) out.x_m = t.x();
    if (t.has_y()) out.y_m = t.y();
    if (t.has_orientation()) out.orientation_rad = t.orientation();
    out.vx_mps = t.v_x();
    out.vy_mps = t.v_y();
    out.angular_radps = t.v_angular();
    if (t.has_present()) out.present = t.present();
    return out;
}

Result<BallTeleport, RemoteDecodeError> ball(const proto::TeleportBall& b) {
    if (!position(b.x()) || !position(b.y()) || !position(b.z()) || !finite(b.vx()) || !finite(b.vy()) ||
        !finite(b.vz()))
        return bad_value("teleport_ball: a value is not finite or a position is beyond 20 m");
    BallTeleport out;
    if (b.has_x()) out.x_m = b.x();
    if (b.has_y()) out.y_m = b.y();
    if (b.has_z()) out.z_m = b.z();
    if (b.has_vx()) out.vx_mps = b.vx();
    if (b.has_vy()) out.vy_mps = b.vy();
    if (b.has_vz()) out.vz_mps = b.vz();
    out.roll = b.roll();
    return out;
}

void add_error(google::protobuf::RepeatedPtrField<proto::SimulatorError>& to, const RemoteIssue& issue) {
    proto::SimulatorError* e = to.Add();
    e->set_code(issue.code);
    e->set_message(issue.message);
}

}  // namespace

Result<std::vector<RemoteCommand>, RemoteDecodeError> decode_robot_control(std::span<const std::uint8_t> bytes,
                                                                           TeamColor team) {
    proto::RobotControl p;
    if (!p.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size())) || !p.IsInitialized())
        return fail(RemoteDecodeError::Malformed, "not a RobotControl (or a required field is missing)");
    std::vector<RemoteCommand> out;
    for (const auto& c : p.robot_commands()) {
        auto r = command(c, team);
        if (!r) return fail(r.error(), r.message());
        out.push_back(r.value());
    }
    return out;
}

Result<SimulatorRequest, RemoteDecodeError> decode_simulator_command(std::span<const std::uint8_t> bytes) {
    proto::SimulatorCommand p;
    if (!p.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size())) || !p.IsInitialized())
        return fail(RemoteDecodeError::Malformed, "not a SimulatorCommand (or a required field is missing)");
    SimulatorRequest out;
    const auto& c = p.control();
    if (c.has_teleport_ball()) {
        auto b = ball(c.teleport_ball());
        if (!b) return fail(b.error(), b.message());
        out.ball = b.value();
        if (c.teleport_ball().by_force())
            out.unsupported.push_back({"UNSUPPORTED", "teleport_ball.by_force: the ball is teleported instead"});
        if (c.teleport_ball().teleport_safely())
            out.unsupported.push_back({"UNSUPPORTED", "teleport_ball.teleport_safely: robots are not moved away"});
    }
    for (const auto& t : c.teleport_robot()) {
        auto r = robot(t);
        if (!r) return fail(r.error(), r.message());
        out.robots.push_back(r.value());
        if (t.by_force()) out.unsupported.push_back({"UNSUPPORTED", "teleport_robot.by_force: teleported instead"});
    }
    if (c.has_simulation_speed()) {
        const double s = c.simulation_speed();
        if (!finite(s) || s < 0.0 || s > kMaxSimulationSpeed) return bad_value("simulation_speed is 0..1000");
        out.speed = s;
    }
    if (p.has_config()) {
        const auto& k = p.config();
        if (k.has_geometry())
            out.unsupported.push_back(
                {"UNSUPPORTED", "config.geometry: the field is chosen at start (rd sim --field)"});
        if (k.robot_specs_size() > 0)
            out.unsupported.push_back({"UNSUPPORTED", "config.robot_specs: the robots are the firmware's model"});
        if (k.has_realism_config())
            out.unsupported.push_back({"UNSUPPORTED", "config.realism_config: set vision noise with rd sim options"});
        if (k.has_vision_port())
            out.unsupported.push_back({"UNSUPPORTED", "config.vision_port: use rd sim --publish-vision"});
    }
    return out;
}

std::vector<std::uint8_t> encode_robot_control_response(const std::vector<RemoteIssue>& errors,
                                                        const std::vector<RobotFeedback>& feedback) {
    proto::RobotControlResponse r;
    for (const RemoteIssue& e : errors) add_error(*r.mutable_errors(), e);
    for (const RobotFeedback& f : feedback) {
        proto::RobotFeedback* out = r.add_feedback();
        out->set_id(f.id);
        out->set_dribbler_ball_contact(f.dribbler_ball_contact);
    }
    return proto::bytes_of(r);
}

std::vector<std::uint8_t> encode_simulator_response(const std::vector<RemoteIssue>& errors) {
    proto::SimulatorResponse r;
    for (const RemoteIssue& e : errors) add_error(*r.mutable_errors(), e);
    return proto::bytes_of(r);
}

}  // namespace rd::sim
