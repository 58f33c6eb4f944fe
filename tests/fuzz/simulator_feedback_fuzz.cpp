// What another simulator sends back about our robots (grSim's Robots_Status, the SSL
// simulation protocol's RobotControlResponse) over arbitrary bytes, and the reports into
// the pipeline. Beyond "no crash, no UB": accepted reports name robots
// 0..15, grSim's always say the ball contact and the protocol's never a kick, and the
// pipeline takes every one.
#include <cstdint>
#include <cstdlib>
#include <span>

#include "rd/perception/pipeline.hpp"
#include "rd/perception/simulator_feedback.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    // The first byte picks the decoder.
    const bool grsim = data[0] % 2 == 0;
    const std::span<const std::uint8_t> bytes(data + 1, size - 1);
    const auto r = grsim ? rd::perception::decode_grsim_status(bytes) : rd::perception::decode_robot_feedback(bytes);
    if (!r.ok()) return 0;
    for (const rd::perception::SimulatorReport& s : r.value()) {
        if (s.robot_id > 15) std::abort();
        if (grsim && !s.ball_contact) std::abort();
        if (!grsim && s.kick) std::abort();
    }
    rd::perception::Pipeline pipeline;
    pipeline.on_simulator_reports(1'000, r.value());
    if (pipeline.stats().simulator_reports_accepted != r.value().size()) std::abort();
    return 0;
}
