#include "rd/perception/simulator_feedback.hpp"

#include <string>

#include "rd/proto/grsim_robotstatus.pb.h"
#include "rd/proto/ssl_simulation_robot_feedback.pb.h"
#include "rd/vision/types.hpp"

namespace rd::perception {

namespace {

template <typename Message>
bool parse(Message& m, std::span<const std::uint8_t> bytes) {
    return m.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size())) && m.IsInitialized();
}

Result<std::uint8_t, SimulatorFeedbackError> robot_id(std::int64_t id) {
    if (id < 0 || id > static_cast<std::int64_t>(vision::kMaxRobotId))
        return fail(SimulatorFeedbackError::RobotId, "robot id " + std::to_string(id) + " beyond 0..15");
    return static_cast<std::uint8_t>(id);
}

}  // namespace

Result<std::vector<SimulatorReport>, SimulatorFeedbackError> decode_grsim_status(std::span<const std::uint8_t> bytes) {
    proto::Robots_Status m;
    if (!parse(m, bytes)) return fail(SimulatorFeedbackError::Malformed, "not a grSim Robots_Status");
    std::vector<SimulatorReport> out;
    out.reserve(static_cast<std::size_t>(m.robots_status_size()));
    for (const proto::Robot_Status& s : m.robots_status()) {
        auto id = robot_id(s.robot_id());
        if (!id) return fail(id.error(), "grSim Robots_Status: " + id.message());
        SimulatorReport r;
        r.robot_id = id.value();
        r.ball_contact = s.infrared();
        if (s.chip_kick()) {
            r.kick = codec::KickKind::Chip;
        } else if (s.flat_kick()) {
            r.kick = codec::KickKind::Straight;
        }
        out.push_back(r);
    }
    return out;
}

Result<std::vector<SimulatorReport>, SimulatorFeedbackError> decode_robot_feedback(
    std::span<const std::uint8_t> bytes) {
    proto::RobotControlResponse m;
    if (!parse(m, bytes)) return fail(SimulatorFeedbackError::Malformed, "not a RobotControlResponse");
    std::vector<SimulatorReport> out;
    out.reserve(static_cast<std::size_t>(m.feedback_size()));
    for (const proto::RobotFeedback& f : m.feedback()) {
        auto id = robot_id(f.id());
        if (!id) return fail(id.error(), "RobotControlResponse: " + id.message());
        SimulatorReport r;
        r.robot_id = id.value();
        if (f.has_dribbler_ball_contact()) r.ball_contact = f.dribbler_ball_contact();
        out.push_back(r);
    }
    return out;
}

}  // namespace rd::perception
