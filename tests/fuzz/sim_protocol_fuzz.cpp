// The SSL simulation protocol's requests (RobotControl on 10301/10302, SimulatorCommand
// on 10300) over arbitrary bytes, and the answers made from what they produce. Beyond
// "no crash, no UB": accepted commands and teleports are safe to act on (ids 0..15,
// finite numbers, positions within 20 m, a speed 0..1000), and the answers' bytes
// parse back with as many errors as were put in.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "rd/sim/sim_protocol.hpp"
#include "ssl_simulation_control.pb.h"

namespace {

using namespace rd::sim;

void check_position(const std::optional<double>& v) {
    if (v && (!std::isfinite(*v) || std::abs(*v) > 20.0)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    // The first byte picks the message (and the robot control's team).
    const std::span<const std::uint8_t> bytes(data + 1, size - 1);
    std::vector<RemoteIssue> issues;
    if (data[0] % 3 != 2) {
        const TeamColor team = data[0] % 3 == 0 ? TeamColor::Yellow : TeamColor::Blue;
        const auto r = decode_robot_control(bytes, team);
        if (!r.ok()) {
            issues.push_back({"DECODE", r.message()});
        } else {
            for (const RemoteCommand& c : r.value()) {
                if (c.team != team || c.id > 15 || !(c.kick_speed_mps >= 0.0) || !std::isfinite(c.kick_speed_mps) ||
                    !(c.dribbler_radps >= 0.0) || !std::isfinite(c.dribbler_radps))
                    std::abort();
            }
        }
    } else {
        const auto r = decode_simulator_command(bytes);
        if (!r.ok()) {
            issues.push_back({"DECODE", r.message()});
        } else {
            const SimulatorRequest& q = r.value();
            if (q.speed && !(*q.speed >= 0.0 && *q.speed <= 1000.0)) std::abort();
            if (q.ball) {
                check_position(q.ball->x_m);
                check_position(q.ball->y_m);
                check_position(q.ball->z_m);
            }
            for (const RobotTeleport& t : q.robots) {
                if (t.id > 15 || !std::isfinite(t.vx_mps + t.vy_mps + t.angular_radps)) std::abort();
                check_position(t.x_m);
                check_position(t.y_m);
            }
            issues = q.unsupported;
        }
    }
    const auto answer = encode_simulator_response(issues);
    rd::proto::SimulatorResponse parsed;
    if (!parsed.ParseFromArray(answer.data(), static_cast<int>(answer.size())) ||
        parsed.errors_size() != static_cast<int>(issues.size()))
        std::abort();
    return 0;
}
