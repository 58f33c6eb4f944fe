// gen5 firmware entry (called by rd_reset; not `main`, which C++ forbids calling), entered
// from the bootloader (boot_main.cpp): owns the board drivers and the robot, starts it
// with the start-up policy every board follows (app/start.hpp), and runs the main loop.
#include "app/main_loop.hpp"
#include "app/start.hpp"
#include "boot/image_slot.hpp"
#include "data_flash.hpp"
#include "gen5_hal.hpp"

namespace {

rd::gen5::Wheels wheels;
rd::gen5::Dribbler dribbler;
rd::gen5::IrPairs ir;
rd::gen5::Analog analog;
rd::gen5::KickerOutputs kicker;
rd::gen5::ModemUart uart;
rd::gen5::Clock clock;
rd::gen5::Watchdog watchdog;
rd::gen5::Restart restart;
rd::gen5::MmioBus flash_bus;
rd::gen5::DataFlash param_flash(flash_bus, rd::gen5::kParamFlashConfig);
rd::gen5::RomFlash running_area(flash_bus, rd::gen5::kRunningArea);
rd::gen5::RomFlash update_area(flash_bus, rd::gen5::kUpdateArea);  // the only ROM the firmware writes
rd::fw::Robot robot({wheels, dribbler, ir, analog, kicker, kicker, uart, param_flash, update_area, restart});

}  // namespace

extern "C" int rd_gen5_main();

extern "C" int rd_gen5_main() {
    // The FCU set-up takes milliseconds: the watchdog is fed around it.
    watchdog.feed();
    rd::fw::StartInputs inputs;
    inputs.param_flash_ready = param_flash.init() == rd::hal::FlashStatus::Ok;
    watchdog.feed();
    // The bootloader checked this image before entering it; its header says what it is.
    rd::fw::SlotImage image;
    if (rd::fw::read_slot_header(running_area, static_cast<std::uint8_t>(rd::codec::BoardId::Gen5), image) ==
            rd::hal::FlashStatus::Ok &&
        image.present) {
        inputs.image = {image.header.board, image.header.version};
    }
    const rd::fw::StartReport started = rd::fw::start_robot(robot, rd::fw::RobotConfig{}, inputs, clock, watchdog);
    // A configuration the modules refuse even as built in: stay inert and let the watchdog reset.
    if (!started.configured) {
        for (;;) {}
    }
    for (;;) (void)rd::fw::run_one_tick(robot, clock, watchdog);
}
