#pragma once
// Other teams' commands on our firmware-in-the-loop robots. A command becomes the
// robot's radio command through the shared codec (a command frame with the robot's
// entry, codec::encode_command) and goes to the robot's modem as a packet from the air:
// the firmware decodes it after its bytes cross the modem's serial line and runs its
// wheel control, kicker, dribbler and failsafe as it does for our own host.
//   - a local velocity goes as it is; a global one is turned into the robot's frame at
//     its heading when the command arrives;
//   - wheel speeds go through our robot's forward kinematics (the firmware's wheel
//     geometry) to the body velocity the frame carries; the firmware's inverse
//     kinematics turns that back into its wheels' targets (the same speeds when they fit
//     our wheels' geometry, the least-squares fit when they do not);
//   - a kick is armed for 0.25 s and fires when the ball reaches the kick bar (a chip
//     at the robot's own chip angle); the capacitor charges while commands come;
//   - a command holds until the next one, or until the firmware's failsafe (250 ms
//     without one) brakes the robot.
// The frame skips the air (no radio loss or air time). Only the teams marked external
// take commands: our host pipeline drives the others, and two senders would fight over
// a robot. Teleports work on every robot.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "rd/sim/remote_command.hpp"
#include "rd/sim/sim_world.hpp"

namespace rd::sim {

struct RemoteStats {
    std::uint64_t commands = 0;  // delivered to a robot
    std::uint64_t refused = 0;   // commands and teleports refused (the issue says why)
    std::uint64_t teleports = 0;
};

class RemoteDriver {
   public:
    // external: by TeamColor (yellow, blue).
    RemoteDriver(SimWorld& world, std::array<bool, 2> external);

    [[nodiscard]] std::optional<RemoteIssue> command(const RemoteCommand& c);
    void teleport_ball(const BallTeleport& t);
    [[nodiscard]] std::optional<RemoteIssue> teleport_robot(const RobotTeleport& t);
    // The ball touches the robot's dribbler (at its kick bar, or held).
    [[nodiscard]] bool ball_contact(TeamColor team, std::uint32_t id) const;
    [[nodiscard]] std::size_t robots_per_team() const { return world_.robots_per_team(); }
    [[nodiscard]] bool external(TeamColor team) const { return external_[static_cast<std::size_t>(team)]; }
    [[nodiscard]] const RemoteStats& stats() const { return stats_; }

   private:
    [[nodiscard]] std::optional<RemoteIssue> robot_known(TeamColor team, std::uint32_t id) const;

    SimWorld& world_;
    std::array<bool, 2> external_;
    std::vector<std::uint16_t> next_sequence_;  // per robot, team-major
    RemoteStats stats_;
};

}  // namespace rd::sim
