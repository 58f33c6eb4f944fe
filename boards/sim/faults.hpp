#pragma once
// Faults to inject into simulated robots, so the host's handling can be tried, named
// as on the command line:  NAME[=VALUE][@ROBOT]
//
//   ir-emitter-dead[=PAIR]      an IR emitter gives no light (PAIR 0..2 or all; default 1, the middle)
//   booster-not-charging        the booster does nothing when enabled
//   motor-stalled[=WHEEL]       a wheel's gear is jammed (WHEEL 0..3, default 0)
//   link-noise[=LOSS]           the radio loses packets (default 0.05) and flips bytes (LOSS / 50)
//   booster-hot[=CELSIUS]       the booster's surroundings are this hot (default 85 C: over its 80 C limit)
//   battery-low[=VOLTS]         the battery's open-circuit voltage (default 13.0 V)
//   flash-power-cut=N           the power goes during the N-th erase or program of the image
//                               areas from start-up (an update, or its install at the restart):
//                               that range is left undefined, the robot is off 200 ms, then starts
//
// @ROBOT limits a robot fault to the robot with that id; link-noise is the channel's.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "radio_air.hpp"
#include "sim_robot.hpp"

namespace rd::simboard {

enum class FaultKind : std::uint8_t {
    IrEmitterDead,
    BoosterNotCharging,
    MotorStalled,
    LinkNoise,
    BoosterHot,
    BatteryLow,
    FlashPowerCut
};

struct FaultSpec {
    FaultKind kind = FaultKind::IrEmitterDead;
    float value = 0.0f;                 // the parameter, or its default
    bool all_pairs = false;             // ir-emitter-dead=all
    std::optional<std::uint8_t> robot;  // @ROBOT
};

struct FaultParse {
    std::optional<FaultSpec> fault;
    std::string error;  // why not, naming the known faults
};

[[nodiscard]] FaultParse parse_fault(std::string_view text);
[[nodiscard]] const char* fault_name(FaultKind kind);

// Applies a robot fault (false for a channel fault, which goes to the air).
bool apply_fault(const FaultSpec& fault, SimRobot& robot);
void apply_fault(const FaultSpec& fault, RadioAir& air);

}  // namespace rd::simboard
