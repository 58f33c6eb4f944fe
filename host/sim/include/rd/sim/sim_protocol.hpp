#pragma once
// The SSL simulation protocol's messages read into RemoteCommand and teleports, and the
// simulator's answers written:
//   RobotControl (10301 blue, 10302 yellow): per robot a local, global or wheel velocity
//     (none: stand still), kick_speed at kick_angle (> 0 deg: a chip; the robot's own
//     chip angle is used, its mechanism has one), dribbler_speed in rpm;
//   SimulatorCommand (10300): teleport_ball, teleport_robot, simulation_speed; the parts
//     this simulator does not do (config, by_force, teleport_safely) come back in
//     `unsupported` for the SimulatorResponse's errors.
// Refused as a whole: bytes that are not the message, robot ids above 15, numbers that
// are not finite, positions beyond 20 m, a negative or absurd speed.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "rd/sim/grsim_decoder.hpp"

namespace rd::sim {

[[nodiscard]] Result<std::vector<RemoteCommand>, RemoteDecodeError> decode_robot_control(
    std::span<const std::uint8_t> bytes, TeamColor team);

struct SimulatorRequest {
    std::optional<BallTeleport> ball;
    std::vector<RobotTeleport> robots;
    std::optional<double> speed;           // simulated seconds per wall second; 0: as fast as possible
    std::vector<RemoteIssue> unsupported;  // what was asked and is not done
};

[[nodiscard]] Result<SimulatorRequest, RemoteDecodeError> decode_simulator_command(std::span<const std::uint8_t> bytes);

struct RobotFeedback {
    std::uint32_t id = 0;
    bool dribbler_ball_contact = false;
};

[[nodiscard]] std::vector<std::uint8_t> encode_robot_control_response(const std::vector<RemoteIssue>& errors,
                                                                      const std::vector<RobotFeedback>& feedback);
[[nodiscard]] std::vector<std::uint8_t> encode_simulator_response(const std::vector<RemoteIssue>& errors);

}  // namespace rd::sim
