#pragma once
// The bootloader's decision at every reset, board-agnostic (each board runs it before
// its application, over two hal::ImageFlash areas: the one the application runs from and
// the inactive one updates are written to; see image_slot.hpp for their layout):
//
//   1. A committed image in the inactive area (its header, its commit mark and its
//      CRC-32 all check) is installed when the running area does not already hold it
//      intact: the running area's blocks are erased, the image copied unit by unit and
//      verified, and then the inactive area gets its installed mark (if that fails the
//      image runs all the same; the next reset finds it in place and tries the mark again).
//   2. The running area's image is run if its header and CRC-32 check.
//
// Every step can be cut by a power loss. Before the commit mark nothing is installed
// (the previous image runs); after it, the copy is repeated at the next reset until the
// running area verifies, so a cut during the copy costs a restart, never the robot. An
// image is installed again only if the running area does not hold it intact.
#include <cstdint>

#include "boot/image_slot.hpp"

namespace rd::fw {

enum class BootAction : std::uint8_t {
    Run = 0,     // the running area's image, as it was
    Installed,   // a committed image was copied in first, and is run
    NoImage,     // nothing bootable: no valid image anywhere (stay in the bootloader)
    FlashError,  // the flash failed while installing (the next reset tries again)
};
[[nodiscard]] const char* to_string(BootAction action);

struct BootResult {
    BootAction action = BootAction::NoImage;
    codec::ImageHeader image{};                     // what runs (Run, Installed)
    hal::FlashStatus flash = hal::FlashStatus::Ok;  // the failure (FlashError)
    bool inactive_committed = false;                // the inactive area holds a committed image
};

struct BootConfig {
    std::uint8_t board = 0;                    // images for other boards are never run or installed
    std::uint32_t max_polls_per_op = 5000000;  // one erase or program may not take longer
};

[[nodiscard]] BootResult run_bootloader(hal::ImageFlash& running, hal::ImageFlash& inactive, const BootConfig& config,
                                        FlashIdle& idle);

}  // namespace rd::fw
