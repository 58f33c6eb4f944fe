#include "rd/radio/simulator_commands.hpp"

#include <cmath>
#include <numbers>

#include "grsim_packet.pb.h"
#include "rd/proto/wire_bytes.hpp"
#include "ssl_simulation_robot_control.pb.h"

namespace rd::radio {

namespace {

constexpr double kRadpsToRpm = 60.0 / (2.0 * std::numbers::pi);

}  // namespace

std::vector<std::uint8_t> grsim_packet(const codec::CommandFrame& frame, bool yellow, double chip_angle_deg,
                                       double timestamp_s) {
    const double a = chip_angle_deg * std::numbers::pi / 180.0;
    proto::grSim_Packet p;
    proto::grSim_Commands* cs = p.mutable_commands();
    cs->set_timestamp(timestamp_s);
    cs->set_isteamyellow(yellow);
    for (const codec::RobotCommand& r : frame.active()) {
        proto::grSim_Robot_Command* c = cs->add_robot_commands();
        c->set_id(r.robot_id);
        const double v = r.kick.kind == codec::KickKind::None ? 0.0 : r.kick.speed_mps;
        const bool chip = r.kick.kind == codec::KickKind::Chip;
        c->set_kickspeedx(static_cast<float>(chip ? v * std::cos(a) : v));
        c->set_kickspeedz(static_cast<float>(chip ? v * std::sin(a) : 0.0));
        c->set_veltangent(r.vx_mps);
        c->set_velnormal(r.vy_mps);
        c->set_velangular(r.omega_radps);
        c->set_spinner(r.dribbler_radps > 0.0f);
        c->set_wheelsspeed(false);
    }
    return proto::bytes_of(p);
}

std::vector<std::uint8_t> robot_control(const codec::CommandFrame& frame, double chip_angle_deg) {
    proto::RobotControl p;
    for (const codec::RobotCommand& r : frame.active()) {
        proto::RobotCommand* c = p.add_robot_commands();
        c->set_id(r.robot_id);
        proto::MoveLocalVelocity* v = c->mutable_move_command()->mutable_local_velocity();
        v->set_forward(r.vx_mps);
        v->set_left(r.vy_mps);
        v->set_angular(r.omega_radps);
        const bool kick = r.kick.kind != codec::KickKind::None && r.kick.speed_mps > 0.0f;
        c->set_kick_speed(kick ? r.kick.speed_mps : 0.0f);
        c->set_kick_angle(kick && r.kick.kind == codec::KickKind::Chip ? static_cast<float>(chip_angle_deg) : 0.0f);
        c->set_dribbler_speed(static_cast<float>(r.dribbler_radps * kRadpsToRpm));
    }
    return proto::bytes_of(p);
}

}  // namespace rd::radio
