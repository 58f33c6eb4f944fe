// gen5 firmware entry (called by rd_reset; not `main`, which C++ forbids calling): owns the board drivers and the
// robot, loads the per-robot parameters from the data flash, and runs the main loop forever.
#include "app/main_loop.hpp"
#include "app/robot.hpp"
#include "data_flash.hpp"
#include "gen5_hal.hpp"
#include "rd/codec/robot_faults.hpp"

namespace {

rd::gen5::Wheels wheels;
rd::gen5::Dribbler dribbler;
rd::gen5::IrPairs ir;
rd::gen5::Analog analog;
rd::gen5::KickerOutputs kicker;
rd::gen5::ModemUart uart;
rd::gen5::Clock clock;
rd::gen5::Watchdog watchdog;
rd::gen5::MmioBus flash_bus;
rd::gen5::DataFlash param_flash(flash_bus, rd::gen5::kParamFlashConfig);
rd::fw::Robot robot({wheels, dribbler, ir, analog, kicker, kicker, uart, param_flash});
rd::fw::RobotConfig config;

}  // namespace

extern "C" int rd_gen5_main();

extern "C" int rd_gen5_main() {
    using rd::codec::fault_bit;
    using rd::codec::RobotFault;
    std::uint16_t boot_faults = 0;
    // A robot whose stored parameters cannot be read or used runs on the built-in ones and says so.
    // The FCU set-up and the journal's scan take milliseconds: the watchdog is fed around them.
    watchdog.feed();
    const bool flash_ok = param_flash.init() == rd::hal::FlashStatus::Ok && robot.configure_storage({});
    const auto boot = flash_ok ? robot.load_params(config) : rd::fw::ParamBoot::FlashError;
    watchdog.feed();
    if (boot == rd::fw::ParamBoot::Corrupt || boot == rd::fw::ParamBoot::FlashError) {
        boot_faults = static_cast<std::uint16_t>(boot_faults | fault_bit(RobotFault::ParameterStoreCorrupt));
    }
    if (watchdog.caused_last_reset()) {
        boot_faults = static_cast<std::uint16_t>(boot_faults | fault_bit(RobotFault::WatchdogReset));
    }
    if (!robot.configure(config, clock.now_us())) {
        // Stored values each in range but refused together: fall back to the built-in configuration.
        config = rd::fw::RobotConfig{};
        boot_faults = static_cast<std::uint16_t>(boot_faults | fault_bit(RobotFault::ParameterStoreCorrupt));
        // A configuration the modules refuse even then: stay inert and let the watchdog reset.
        if (!robot.configure(config, clock.now_us())) {
            for (;;) {}
        }
    }
    robot.set_boot_faults(boot_faults);
    for (;;) (void)rd::fw::run_one_tick(robot, clock, watchdog);
}
