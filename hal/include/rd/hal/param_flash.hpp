#pragma once
// Non-volatile parameter storage, as the flash it is on a robot: a few erase sectors,
// programmed one fixed-size unit at a time onto erased cells, an erase or a program
// taking milliseconds. Erase and program only start the operation and poll() reports
// its end, so the 1 kHz loop never waits on flash. The firmware keeps a power-loss-safe
// journal on top (firmware/params/param_journal.hpp).
//
// Erased cells may read as anything (Renesas data flash returns undefined values after
// an erase): blank_check, not read, says whether a range is erased.
#include <cstdint>
#include <span>

#include "rd/hal/flash_status.hpp"

namespace rd::hal {

struct FlashGeometry {
    std::uint32_t sector_bytes = 0;  // erase unit
    std::uint8_t sector_count = 0;
    std::uint32_t program_unit = 0;  // bytes per start_program; sector_bytes is a multiple of it
};

class ParamFlash {
   public:
    [[nodiscard]] virtual FlashGeometry geometry() = 0;

    // Synchronous and fast (microseconds). Refused with Busy while an operation runs.
    [[nodiscard]] virtual FlashStatus read(std::uint32_t offset, std::span<std::uint8_t> out) = 0;
    [[nodiscard]] virtual FlashStatus blank_check(std::uint32_t offset, std::uint32_t length, bool& blank) = 0;

    // Start an operation; Ok means it is running. data is consumed before the call returns.
    [[nodiscard]] virtual FlashStatus start_erase(std::uint8_t sector) = 0;
    [[nodiscard]] virtual FlashStatus start_program(std::uint32_t offset, std::span<const std::uint8_t> data) = 0;
    // Busy while the operation runs; then its result (Ok or the error), and Ok while idle.
    [[nodiscard]] virtual FlashStatus poll() = 0;
    // Stops a running operation (used on timeout); the range it touched is undefined.
    virtual void abort() = 0;

   protected:
    ~ParamFlash() = default;
};

}  // namespace rd::hal
