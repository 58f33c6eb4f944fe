// grSim's command protocol (what comes in on the simulator's UDP 20011) over arbitrary
// bytes. Beyond "no crash, no UB" (ASan/UBSan), what the decoder accepts is safe to act
// on: robot ids 0..15, every number finite, positions within 20 m, kick and dribbler
// speeds not negative.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "rd/sim/grsim_decoder.hpp"

namespace {

using namespace rd::sim;

void check_finite(double v) {
    if (!std::isfinite(v)) std::abort();
}

void check_position(const std::optional<double>& v) {
    if (v && (!std::isfinite(*v) || std::abs(*v) > 20.0)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto r = decode_grsim_packet(std::span<const std::uint8_t>(data, size));
    if (!r.ok()) {
        if (r.message().empty()) std::abort();
        return 0;
    }
    for (const RemoteCommand& c : r.value().commands) {
        if (c.id > 15 || !(c.kick_speed_mps >= 0.0) || !(c.dribbler_radps >= 0.0)) std::abort();
        check_finite(c.kick_speed_mps);
        std::visit(
            [](const auto& m) {
                using T = std::decay_t<decltype(m)>;
                if constexpr (std::is_same_v<T, WheelVelocity>) {
                    for (const double s : m.speeds) check_finite(s);
                } else if constexpr (std::is_same_v<T, LocalVelocity>) {
                    check_finite(m.forward_mps + m.left_mps + m.angular_radps);
                } else {
                    std::abort();  // grSim has no global velocity
                }
            },
            c.move);
    }
    if (const auto& b = r.value().ball) {
        check_position(b->x_m);
        check_position(b->y_m);
        if ((b->vx_mps && !std::isfinite(*b->vx_mps)) || (b->vy_mps && !std::isfinite(*b->vy_mps))) std::abort();
    }
    for (const RobotTeleport& t : r.value().robots) {
        if (t.id > 15 || !t.x_m || !t.y_m || !t.orientation_rad) std::abort();  // grSim's are required
        check_position(t.x_m);
        check_position(t.y_m);
        check_finite(*t.orientation_rad);
    }
    return 0;
}
