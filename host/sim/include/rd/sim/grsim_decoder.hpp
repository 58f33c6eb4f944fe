#pragma once
// grSim's command protocol (grSim_Packet, UDP 20011) read into RemoteCommand and
// teleports. Refused: bytes that are no grSim_Packet (or miss a required field), robot
// ids above 15, numbers that are not finite, positions beyond 20 m.
//   commands     veltangent/velnormal/velangular as a local velocity, or wheel1..4
//                (wheelsspeed set) as wheel rad/s, wheel1 front-left (60 deg), wheel2
//                back-left, wheel3 back-right, wheel4 front-right (grSim's robot);
//                kickspeedz > 0 is a chip of speed |(kickspeedx, kickspeedz)|, else a
//                straight kick of kickspeedx; spinner turns the dribbler at kSpinnerOnRadps.
//   replacement  the ball (x, y, vx, vy: each unchanged when unset) and robots (x, y,
//                dir in degrees; turnon false takes a robot off the field).
#include <cstdint>
#include <span>
#include <vector>

#include "rd/result.hpp"
#include "rd/sim/remote_command.hpp"

namespace rd::sim {

struct GrsimPacket {
    std::vector<RemoteCommand> commands;
    std::optional<BallTeleport> ball;
    std::vector<RobotTeleport> robots;
};

enum class RemoteDecodeError : std::uint8_t { Malformed, BadValue };

[[nodiscard]] Result<GrsimPacket, RemoteDecodeError> decode_grsim_packet(std::span<const std::uint8_t> bytes);

}  // namespace rd::sim
