#include "app/start.hpp"

#include "rd/codec/robot_faults.hpp"

namespace rd::fw {

StartReport start_robot(Robot& robot, const RobotConfig& defaults, const StartInputs& in, hal::Clock& clock,
                        hal::Watchdog& watchdog) {
    using codec::fault_bit;
    using codec::RobotFault;
    StartReport r;
    const auto raise = [&r](RobotFault f) { r.faults = static_cast<std::uint16_t>(r.faults | fault_bit(f)); };
    r.config = defaults;
    robot.set_running_image(in.image);
    watchdog.feed();
    const bool storage = in.param_flash_ready && robot.configure_storage({});
    r.params = storage ? robot.load_params(r.config) : ParamBoot::FlashError;
    watchdog.feed();
    if (r.params == ParamBoot::Corrupt || r.params == ParamBoot::FlashError || in.param_store_lost) {
        raise(RobotFault::ParameterStoreCorrupt);
    }
    if (watchdog.caused_last_reset()) raise(RobotFault::WatchdogReset);
    r.configured = robot.configure(r.config, clock.now_us());
    if (!r.configured) {
        r.config = defaults;
        raise(RobotFault::ParameterStoreCorrupt);
        r.configured = robot.configure(r.config, clock.now_us());
    }
    robot.set_boot_faults(r.faults);
    return r;
}

}  // namespace rd::fw
