#pragma once
// Robot fault bits carried in telemetry. Each bit is derived from the enum
// (1 << fault), so two faults can never share a bit; the names sit beside it.
#include <cstdint>

namespace rd::codec {

enum class RobotFault : std::uint8_t {
    ChargeTimeout = 0,  // booster did not reach its target in time
    NoVoltageRise,      // capacitor voltage did not rise while charging
    OverVoltage,        // capacitor above its maximum: booster cut off
    BoosterOverTemperature,
    IrEmitterDead,    // an IR pair never sees its own emitter
    IrReceiverDead,   // an IR receiver is stuck: the same reading with emitter on and off
    WheelMotorFault,  // a wheel does not follow its command
    DribblerFault,
    BatteryLow,
    LinkLost,               // failsafe active: no valid command within the timeout
    WatchdogReset,          // the last reset was caused by the watchdog
    ParameterStoreCorrupt,  // non-volatile parameters failed their check; defaults in use
    ParameterStoreFailed,   // a changed parameter could not be stored: it is lost at the next restart
    Count
};

static_assert(static_cast<unsigned>(RobotFault::Count) <= 16, "faults travel in a u16");

[[nodiscard]] constexpr std::uint16_t fault_bit(RobotFault fault) {
    return static_cast<std::uint16_t>(1u << static_cast<unsigned>(fault));
}

[[nodiscard]] const char* to_string(RobotFault fault);

}  // namespace rd::codec
