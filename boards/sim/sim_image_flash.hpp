#pragma once
// The robot's two image areas on the desk (the area its image runs from, and the one
// updates are written to), each a file standing in for the code flash with the part's
// rules (boards/common/ram_image_flash.hpp). The firmware's bootloader and updater run
// on them unchanged; the code the robot runs stays native, so the images' payloads are
// only stored, checked and reported (their version is what the robot says it runs).
//
// Geometry: gen5's, an ASSUMPTION until checked on the chip (boards/gen5/memory_map.h):
// the running area 6 x 8 KiB + 64 KiB blocks, the update area one 128 KiB block,
// 256-byte program units. ASSUMED timing: erase 1 ms per KiB, program 2 ms a unit.
//
// Each operation is written through to the file as it happens (the units it changed and
// their map entries), so a robot that is stopped or killed restarts from the flash as it
// was; a power cut armed by the fault injection leaves the range it hit undefined, as
// on the part. File layout (little-endian): "RDSIMIM1" | area bytes u32 | program unit
// u32 | one byte per unit (1 programmed, 0 erased) | the cells. An empty path keeps the
// area in RAM.
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>

#include "file_param_flash.hpp"
#include "ram_image_flash.hpp"

namespace rd::simboard {

inline constexpr std::uint32_t kImageUnitBytes = 256;
inline constexpr std::uint32_t kImageAreaCapacity = 128 * 1024;
inline constexpr std::uint32_t kRunningAreaBlocks[] = {8192, 8192, 8192, 8192, 8192, 8192, 65536};
inline constexpr std::uint32_t kUpdateAreaBlocks[] = {131072};

class SimImageFlash final : public boards::RamImageFlash<kImageAreaCapacity, kImageUnitBytes> {
   public:
    static constexpr std::uint32_t kErasePollsPerKib = 1;
    static constexpr std::uint32_t kProgramPolls = 2;

    SimImageFlash(std::span<const std::uint32_t> blocks, std::string path, std::uint32_t noise_seed);
    ~SimImageFlash();
    SimImageFlash(const SimImageFlash&) = delete;
    SimImageFlash& operator=(const SimImageFlash&) = delete;

    // Reads the file (Created: none yet, an erased area; Unreadable: not an area of this
    // geometry, an erased area, and problem() says why; the file is rewritten then).
    FlashFile open();
    [[nodiscard]] const std::string& problem() const { return problem_; }
    [[nodiscard]] const std::string& path() const { return path_; }

   private:
    void changed(std::uint32_t offset, std::uint32_t length) override;
    bool write_whole();

    std::string path_;
    std::string problem_;
    std::FILE* file_ = nullptr;
};

}  // namespace rd::simboard
