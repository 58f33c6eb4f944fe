#pragma once
// Our robots' commands (the shared codec's command frame, what the robots decode) as
// another simulator's datagram, one for all robots in the frame:
//   grSim (grSim_Packet.commands): veltangent/velnormal/velangular = the frame's body
//     velocity (forward, left, turn); a straight kick of v: kickspeedx = v; a chip of v:
//     (kickspeedx, kickspeedz) = v (cos a, sin a), a the chip angle; spinner = the
//     dribbler turns; wheelsspeed false;
//   SSL simulation protocol (RobotControl): local_velocity = the body velocity;
//     kick_speed v with kick_angle 0 or a [deg]; dribbler_speed in rpm, in every
//     command (ER-Force's simulator stops a dribbler that a command leaves out).
// The simulators kick when the ball meets a robot whose command has a kick speed, so
// our "kick now" and "kick when the ball is at the bar" are the same to them.
#include <cstdint>
#include <vector>

#include "rd/codec/command_frame.hpp"

namespace rd::radio {

[[nodiscard]] std::vector<std::uint8_t> grsim_packet(const codec::CommandFrame& frame, bool yellow,
                                                     double chip_angle_deg, double timestamp_s);
[[nodiscard]] std::vector<std::uint8_t> robot_control(const codec::CommandFrame& frame, double chip_angle_deg);

}  // namespace rd::radio
