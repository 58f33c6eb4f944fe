// gen5 firmware entry (called by rd_reset; not `main`, which C++ forbids calling): owns the board drivers and the
// robot, and runs the main loop forever.
#include "app/main_loop.hpp"
#include "app/robot.hpp"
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
rd::fw::Robot robot({wheels, dribbler, ir, analog, kicker, kicker, uart});
rd::fw::RobotConfig config;

}  // namespace

extern "C" int rd_gen5_main();

extern "C" int rd_gen5_main() {
    using rd::codec::fault_bit;
    using rd::codec::RobotFault;
    std::uint16_t boot_faults = 0;
    // Parameters are loaded by the flash journal (hal/param_flash.hpp), not wired in yet: defaults until then.
    if (watchdog.caused_last_reset()) {
        boot_faults = static_cast<std::uint16_t>(boot_faults | fault_bit(RobotFault::WatchdogReset));
    }
    if (!robot.configure(config, clock.now_us())) {
        // A configuration the modules refuse: stay inert and let the watchdog reset.
        for (;;) {}
    }
    robot.set_boot_faults(boot_faults);
    for (;;) (void)rd::fw::run_one_tick(robot, clock, watchdog);
}
