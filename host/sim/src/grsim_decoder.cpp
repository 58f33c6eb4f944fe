#include "rd/sim/grsim_decoder.hpp"

#include <cmath>
#include <numbers>

#include "grsim_packet.pb.h"
#include "remote_checks.hpp"

namespace rd::sim {

namespace {

using detail::bad_value;
using detail::finite;
using detail::position;

Result<RemoteCommand, RemoteDecodeError> command(const proto::grSim_Robot_Command& c, TeamColor team) {
    RemoteCommand out;
    out.team = team;
    out.id = c.id();
    if (!detail::robot_id(c.id())) return bad_value("robot id " + std::to_string(c.id()) + " (0..15)");
    if (!finite(c.kickspeedx()) || !finite(c.kickspeedz()) || !finite(c.veltangent()) || !finite(c.velnormal()) ||
        !finite(c.velangular()) || !finite(c.wheel1()) || !finite(c.wheel2()) || !finite(c.wheel3()) ||
        !finite(c.wheel4()))
        return bad_value("robot " + std::to_string(c.id()) + ": a speed is not a finite number");
    if (c.wheelsspeed()) {
        out.move = WheelVelocity{{c.wheel1(), c.wheel2(), c.wheel3(), c.wheel4()}, WheelUnit::WheelRadps};
    } else {
        out.move = LocalVelocity{c.veltangent(), c.velnormal(), c.velangular()};
    }
    out.chip = c.kickspeedz() > 0.0f;
    out.kick_speed_mps = out.chip ? std::hypot(static_cast<double>(c.kickspeedx()), static_cast<double>(c.kickspeedz()))
                                  : std::max(0.0, static_cast<double>(c.kickspeedx()));
    out.dribbler_radps = c.spinner() ? kSpinnerOnRadps : 0.0;
    return out;
}

Result<BallTeleport, RemoteDecodeError> ball(const proto::grSim_BallReplacement& b) {
    BallTeleport out;
    if (b.has_x()) out.x_m = b.x();
    if (b.has_y()) out.y_m = b.y();
    if (b.has_vx()) out.vx_mps = b.vx();
    if (b.has_vy()) out.vy_mps = b.vy();
    if (!position(b.x()) || !position(b.y())) return bad_value("ball replacement: a position beyond 20 m");
    if (!finite(b.vx()) || !finite(b.vy())) return bad_value("ball replacement: a velocity is not finite");
    return out;
}

Result<RobotTeleport, RemoteDecodeError> robot(const proto::grSim_RobotReplacement& r) {
    if (!detail::robot_id(r.id())) return bad_value("robot replacement: id " + std::to_string(r.id()) + " (0..15)");
    if (!position(r.x()) || !position(r.y())) return bad_value("robot replacement: a position beyond 20 m");
    if (!finite(r.dir())) return bad_value("robot replacement: dir is not finite");
    RobotTeleport out;
    out.team = r.yellowteam() ? TeamColor::Yellow : TeamColor::Blue;
    out.id = r.id();
    out.x_m = r.x();
    out.y_m = r.y();
    out.orientation_rad = r.dir() * std::numbers::pi / 180.0;
    if (r.has_turnon()) out.present = r.turnon();
    return out;
}

}  // namespace

Result<GrsimPacket, RemoteDecodeError> decode_grsim_packet(std::span<const std::uint8_t> bytes) {
    proto::grSim_Packet p;
    if (!p.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size())) || !p.IsInitialized())
        return fail(RemoteDecodeError::Malformed, "not a grSim_Packet (or a required field is missing)");
    GrsimPacket out;
    if (p.has_commands()) {
        const TeamColor team = p.commands().isteamyellow() ? TeamColor::Yellow : TeamColor::Blue;
        for (const auto& c : p.commands().robot_commands()) {
            auto r = command(c, team);
            if (!r) return fail(r.error(), r.message());
            out.commands.push_back(r.value());
        }
    }
    if (p.has_replacement()) {
        if (p.replacement().has_ball()) {
            auto b = ball(p.replacement().ball());
            if (!b) return fail(b.error(), b.message());
            out.ball = b.value();
        }
        for (const auto& r : p.replacement().robots()) {
            auto t = robot(r);
            if (!t) return fail(t.error(), t.message());
            out.robots.push_back(t.value());
        }
    }
    return out;
}

}  // namespace rd::sim
