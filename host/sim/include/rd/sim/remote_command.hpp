#pragma once
// What other teams' software asks of the simulator, whichever protocol carried it
// (grSim's on UDP 20011, the SSL simulation protocol's on 10300-10302): a robot's
// command, and teleports of the ball and robots. SI units, vision frame.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "rd/vision/types.hpp"

namespace rd::sim {

using vision::TeamColor;

// grSim's dribbler is on or off; on, the roller turns this fast (the play book's speed).
inline constexpr double kSpinnerOnRadps = 300.0;

// In the robot's frame (x forward, y left).
struct LocalVelocity {
    double forward_mps = 0.0;
    double left_mps = 0.0;
    double angular_radps = 0.0;
};

// In the field's frame.
struct GlobalVelocity {
    double x_mps = 0.0;
    double y_mps = 0.0;
    double angular_radps = 0.0;
};

enum class WheelUnit : std::uint8_t {
    WheelRadps,  // grSim: the wheel's rad/s
    FloorMps,    // the simulation protocol: the wheel's speed along the floor
};

// Front-left, back-left, back-right, front-right (the firmware's order).
struct WheelVelocity {
    std::array<double, 4> speeds{};
    WheelUnit unit = WheelUnit::WheelRadps;
};

using RemoteMove = std::variant<LocalVelocity, GlobalVelocity, WheelVelocity>;

struct RemoteCommand {
    TeamColor team = TeamColor::Yellow;
    std::uint32_t id = 0;
    RemoteMove move{};
    double kick_speed_mps = 0.0;  // > 0: kick when the ball is at the kick bar
    bool chip = false;
    double dribbler_radps = 0.0;
};

// Unset fields stay as they are.
struct BallTeleport {
    std::optional<double> x_m, y_m, z_m;
    std::optional<double> vx_mps, vy_mps, vz_mps;
    bool roll = false;  // the ball rolls at once (no sliding phase)
};

struct RobotTeleport {
    TeamColor team = TeamColor::Yellow;
    std::uint32_t id = 0;
    std::optional<double> x_m, y_m, orientation_rad;
    double vx_mps = 0.0;
    double vy_mps = 0.0;
    double angular_radps = 0.0;
    std::optional<bool> present;  // false: take it off the field
};

// An answer's error: a code a program can act on, a sentence for people.
struct RemoteIssue {
    std::string code;
    std::string message;
};

}  // namespace rd::sim
