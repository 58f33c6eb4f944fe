#include "rd/codec/robot_faults.hpp"

namespace rd::codec {

const char* to_string(RobotFault fault) {
    switch (fault) {
        case RobotFault::ChargeTimeout: return "charge-timeout";
        case RobotFault::NoVoltageRise: return "no-voltage-rise";
        case RobotFault::OverVoltage: return "over-voltage";
        case RobotFault::BoosterOverTemperature: return "booster-over-temperature";
        case RobotFault::IrEmitterDead: return "ir-emitter-dead";
        case RobotFault::IrReceiverDead: return "ir-receiver-dead";
        case RobotFault::WheelMotorFault: return "wheel-motor-fault";
        case RobotFault::DribblerFault: return "dribbler-fault";
        case RobotFault::BatteryLow: return "battery-low";
        case RobotFault::LinkLost: return "link-lost";
        case RobotFault::WatchdogReset: return "watchdog-reset";
        case RobotFault::ParameterStoreCorrupt: return "parameter-store-corrupt";
        case RobotFault::ParameterStoreFailed: return "parameter-store-failed";
        case RobotFault::Count: break;
    }
    return "unknown-fault";
}

}  // namespace rd::codec
