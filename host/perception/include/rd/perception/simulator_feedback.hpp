#pragma once
// What another simulator tells us about our robots when rd plays on it (the radio's
// grsim: and simctl: transports), decoded from its bytes as it sent them:
//   grSim's Robots_Status (to the sender's address, UDP 30011 blue / 30012 yellow): the
//     robots whose ball contact (infrared) or kick changed in a step, and only those;
//   the SSL simulation protocol's RobotControlResponse: its feedback, one per commanded
//     robot, with dribbler_ball_contact (optional on the wire). Its errors are the radio's.
// Neither sends battery, capacitor, kicker state, wheel speeds, faults or link quality.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "rd/codec/command_frame.hpp"
#include "rd/result.hpp"

namespace rd::perception {

struct SimulatorReport {
    std::uint8_t robot_id = 0;
    std::optional<bool> ball_contact;     // absent: the message did not say
    std::optional<codec::KickKind> kick;  // grSim: a straight or chip kick in this step
};

enum class SimulatorFeedbackError : std::uint8_t {
    Malformed,  // not the message (a required field missing, bytes that do not parse)
    RobotId,    // a robot id beyond 0..15
};

[[nodiscard]] Result<std::vector<SimulatorReport>, SimulatorFeedbackError> decode_grsim_status(
    std::span<const std::uint8_t> bytes);
[[nodiscard]] Result<std::vector<SimulatorReport>, SimulatorFeedbackError> decode_robot_feedback(
    std::span<const std::uint8_t> bytes);

}  // namespace rd::perception
