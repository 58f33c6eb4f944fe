// The gen5 bootloader (its own image in the protected first 16 KiB of the ROM, entered at
// reset): the board-agnostic decision of firmware/boot over the two ROM areas (install a
// committed update, check the running image), then into the application. Without a
// bootable image it waits for the watchdog, which resets and so tries again.
#include "boot/boot_loader.hpp"
#include "data_flash.hpp"
#include "gen5_hal.hpp"

namespace {

rd::gen5::Watchdog watchdog;
rd::gen5::MmioBus flash_bus;
rd::gen5::DataFlash fcu(flash_bus, rd::gen5::kParamFlashConfig);  // sets the FCU up; no data flash is written
rd::gen5::RomFlash running_area(flash_bus, rd::gen5::kRunningArea);
rd::gen5::RomFlash update_area(flash_bus, rd::gen5::kUpdateArea);

class FeedWatchdog final : public rd::fw::FlashIdle {
   public:
    void wait() override { watchdog.feed(); }
};

}  // namespace

extern "C" int rd_gen5_main();

extern "C" int rd_gen5_main() {
    watchdog.feed();
    if (fcu.init() != rd::hal::FlashStatus::Ok) {
        for (;;) {}  // no FCU, no install: the watchdog resets and tries again
    }
    FeedWatchdog idle;
    const rd::fw::BootResult boot =
        rd::fw::run_bootloader(running_area, update_area, {static_cast<std::uint8_t>(rd::codec::BoardId::Gen5)}, idle);
    if (boot.action != rd::fw::BootAction::Run && boot.action != rd::fw::BootAction::Installed) {
        for (;;) {}
    }
    watchdog.feed();
    rd::gen5::jump_to(RD_GEN5_FLASH_ORIGIN);
}
