#pragma once
// One area of the code flash that holds a firmware image (a slot): the area the robot
// runs from, or the inactive one a new image is written into. Erase blocks may differ in
// size within an area (a chip's small and large blocks); programming is one fixed-size
// unit at a time onto erased cells. As with the parameter flash, erase and program only
// start the operation and poll() reports its end (a board whose part cannot do that in
// the background finishes inside start_*: the contract holds either way). Erased cells
// may read as anything: blank_check says whether a range is erased.
//
// Offsets are from the start of the area; the board maps them to addresses and refuses
// (OutOfRange) anything outside the area, so the firmware cannot touch the bootloader
// or the other area through it.
#include <cstdint>
#include <span>

#include "rd/hal/flash_status.hpp"

namespace rd::hal {

struct ImageFlashGeometry {
    std::uint32_t size_bytes = 0;    // the area; a multiple of program_unit
    std::uint32_t program_unit = 0;  // bytes per start_program
};

struct FlashBlock {
    std::uint32_t offset = 0;  // first byte, in the area
    std::uint32_t bytes = 0;   // 0: no block there (offset outside the area)
};

class ImageFlash {
   public:
    [[nodiscard]] virtual ImageFlashGeometry geometry() = 0;
    // The erase block holding `offset`.
    [[nodiscard]] virtual FlashBlock block_at(std::uint32_t offset) = 0;

    [[nodiscard]] virtual FlashStatus read(std::uint32_t offset, std::span<std::uint8_t> out) = 0;
    [[nodiscard]] virtual FlashStatus blank_check(std::uint32_t offset, std::uint32_t length, bool& blank) = 0;
    // `block_offset` must be a block's first byte (block_at(...).offset).
    [[nodiscard]] virtual FlashStatus start_erase(std::uint32_t block_offset) = 0;
    [[nodiscard]] virtual FlashStatus start_program(std::uint32_t offset, std::span<const std::uint8_t> data) = 0;
    [[nodiscard]] virtual FlashStatus poll() = 0;
    virtual void abort() = 0;

   protected:
    ~ImageFlash() = default;
};

}  // namespace rd::hal
