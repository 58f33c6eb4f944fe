#pragma once
// How every board starts its robot once the bootloader has chosen the image: the one
// start-up policy, so gen5, sh2a-sim and the desk's sim board cannot drift apart.
//
//   - the stored parameters are loaded over the board's defaults if they check; a store
//     that is corrupt, or a flash that cannot be read, leaves the defaults in force and
//     raises ParameterStoreCorrupt;
//   - stored values each in range but refused together by the modules: the defaults,
//     and ParameterStoreCorrupt;
//   - a reset caused by the watchdog raises WatchdogReset;
//   - a robot that refuses even the defaults stays inert (configured false): the board
//     lets its watchdog reset it.
// The watchdog is fed around the parameter load (a journal scan takes milliseconds).
#include <cstdint>

#include "app/robot.hpp"
#include "rd/hal/clock.hpp"
#include "rd/hal/watchdog.hpp"

namespace rd::fw {

struct StartInputs {
    bool param_flash_ready = true;  // the board brought its parameter flash up
    bool param_store_lost = false;  // the board knows the stored parameters are gone (a model's unreadable file)
    RunningImage image{};           // what the bootloader runs
};

struct StartReport {
    ParamBoot params = ParamBoot::Defaults;
    bool configured = false;
    std::uint16_t faults = 0;  // RobotFault bits known at start-up
    RobotConfig config{};      // in effect
};

[[nodiscard]] StartReport start_robot(Robot& robot, const RobotConfig& defaults, const StartInputs& inputs,
                                      hal::Clock& clock, hal::Watchdog& watchdog);

}  // namespace rd::fw
