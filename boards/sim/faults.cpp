#include "faults.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace rd::simboard {
namespace {

struct FaultName {
    FaultKind kind;
    const char* name;
    float default_value;
};

constexpr std::array<FaultName, 7> kFaults{{
    {FaultKind::IrEmitterDead, "ir-emitter-dead", 1.0f},
    {FaultKind::BoosterNotCharging, "booster-not-charging", 0.0f},
    {FaultKind::MotorStalled, "motor-stalled", 0.0f},
    {FaultKind::LinkNoise, "link-noise", 0.05f},
    {FaultKind::BoosterHot, "booster-hot", 85.0f},
    {FaultKind::BatteryLow, "battery-low", 13.0f},
    {FaultKind::FlashPowerCut, "flash-power-cut", 1.0f},
}};

std::string known() {
    std::string s;
    for (const auto& f : kFaults) s += (s.empty() ? "" : ", ") + std::string(f.name);
    return s;
}

std::optional<float> number(std::string_view text) {
    float v = 0.0f;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc{} || end != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

bool whole_in(float v, float lo, float hi) { return v >= lo && v <= hi && std::floor(v) == v; }

// The value's range per fault; empty when it is fine.
std::string check(const FaultSpec& f) {
    switch (f.kind) {
        case FaultKind::IrEmitterDead:
            return f.all_pairs || whole_in(f.value, 0, 2) ? "" : "PAIR must be 0, 1, 2 or all";
        case FaultKind::BoosterNotCharging: return "";
        case FaultKind::MotorStalled: return whole_in(f.value, 0, 3) ? "" : "WHEEL must be 0..3";
        case FaultKind::LinkNoise: return f.value >= 0.0f && f.value <= 1.0f ? "" : "LOSS must be in [0, 1]";
        case FaultKind::BoosterHot:
            return f.value >= -40.0f && f.value <= 150.0f ? "" : "CELSIUS must be in [-40, 150]";
        case FaultKind::BatteryLow: return f.value >= 0.0f && f.value <= 20.0f ? "" : "VOLTS must be in [0, 20]";
        case FaultKind::FlashPowerCut: return whole_in(f.value, 1, 1e6f) ? "" : "N must be 1..1000000";
    }
    return "";
}

}  // namespace

const char* fault_name(FaultKind kind) {
    for (const auto& f : kFaults)
        if (f.kind == kind) return f.name;
    return "?";
}

FaultParse parse_fault(std::string_view text) {
    const std::string quoted = "'" + std::string(text) + "'";
    std::optional<std::uint8_t> robot;
    if (const auto at = text.find('@'); at != std::string_view::npos) {
        const auto id = number(text.substr(at + 1));
        if (!id || !whole_in(*id, 0, 15)) return {std::nullopt, quoted + ": @ROBOT must be a robot id 0..15"};
        robot = static_cast<std::uint8_t>(*id);
        text = text.substr(0, at);
    }
    std::string_view value_text;
    bool has_value = false;
    if (const auto eq = text.find('='); eq != std::string_view::npos) {
        value_text = text.substr(eq + 1);
        has_value = true;
        text = text.substr(0, eq);
    }
    for (const auto& f : kFaults) {
        if (text != f.name) continue;
        FaultSpec spec{f.kind, f.default_value, false, robot};
        if (has_value) {
            if (f.kind == FaultKind::BoosterNotCharging) return {std::nullopt, quoted + ": takes no value"};
            if (f.kind == FaultKind::IrEmitterDead && value_text == "all") {
                spec.all_pairs = true;
            } else if (const auto v = number(value_text)) {
                spec.value = *v;
            } else {
                return {std::nullopt, quoted + ": '" + std::string(value_text) + "' is not a number"};
            }
        }
        if (f.kind == FaultKind::LinkNoise && robot)
            return {std::nullopt, quoted + ": link-noise is the channel's, not one robot's"};
        if (const std::string problem = check(spec); !problem.empty()) return {std::nullopt, quoted + ": " + problem};
        return {spec, ""};
    }
    return {std::nullopt, quoted + ": unknown fault (known: " + known() + ")"};
}

bool apply_fault(const FaultSpec& fault, SimRobot& robot) {
    if (fault.robot && *fault.robot != robot.config().robot_id) return true;
    switch (fault.kind) {
        case FaultKind::IrEmitterDead:
            for (std::size_t pair = 0; pair < hal::kIrPairCount; ++pair)
                if (fault.all_pairs || pair == static_cast<std::size_t>(fault.value))
                    robot.set_emitter_dead(pair, true);
            return true;
        case FaultKind::BoosterNotCharging: robot.set_booster_dead(true); return true;
        case FaultKind::MotorStalled: robot.set_wheel_jammed(static_cast<std::size_t>(fault.value), true); return true;
        case FaultKind::BoosterHot: robot.set_booster_ambient_C(fault.value); return true;
        case FaultKind::BatteryLow: robot.set_battery_V(fault.value); return true;
        case FaultKind::FlashPowerCut:
            robot.cut_power_at_flash_operation(static_cast<std::uint32_t>(fault.value));
            return true;
        case FaultKind::LinkNoise: return false;
    }
    return false;
}

void apply_fault(const FaultSpec& fault, RadioAir& air) {
    if (fault.kind != FaultKind::LinkNoise) return;
    air.set_loss_probability(fault.value);
    air.set_byte_error_probability(fault.value / 50.0f);
}

}  // namespace rd::simboard
