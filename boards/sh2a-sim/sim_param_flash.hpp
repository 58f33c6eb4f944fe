#pragma once
// Parameter flash of the sh2a-sim board: two 1 KiB sectors in RAM with the data
// flash's rules (program units of 8 bytes onto erased cells only, erased cells
// read as noise, erase and program busy for a few polls). It outlives a Scenario,
// so a test can "restart" the robot over the same flash.
#include <array>
#include <cstdint>

#include "rd/hal/param_flash.hpp"

namespace rd::sim {

class SimParamFlash final : public hal::ParamFlash {
   public:
    static constexpr hal::FlashGeometry kGeometry{1024, 2, 8};
    static constexpr std::uint32_t kBytes = kGeometry.sector_bytes * kGeometry.sector_count;
    static constexpr std::uint32_t kUnits = kBytes / kGeometry.program_unit;
    static constexpr std::uint32_t kErasePolls = 25;  // 25 ms at the 1 kHz loop
    static constexpr std::uint32_t kProgramPolls = 1;

    hal::FlashGeometry geometry() override { return kGeometry; }
    hal::FlashStatus read(std::uint32_t offset, std::span<std::uint8_t> out) override;
    hal::FlashStatus blank_check(std::uint32_t offset, std::uint32_t length, bool& blank) override;
    hal::FlashStatus start_erase(std::uint8_t sector) override;
    hal::FlashStatus start_program(std::uint32_t offset, std::span<const std::uint8_t> data) override;
    hal::FlashStatus poll() override;
    void abort() override { busy_polls_ = 0; }

    std::uint32_t erases = 0;
    std::uint32_t programs = 0;

   private:
    [[nodiscard]] static bool in_range(std::uint32_t offset, std::uint32_t length) {
        return length > 0 && offset <= kBytes && length <= kBytes - offset;
    }

    std::array<std::uint8_t, kBytes> cells_{};
    std::array<bool, kUnits> programmed_{};  // false: erased (flash as delivered)
    std::uint32_t busy_polls_ = 0;
    hal::FlashStatus result_ = hal::FlashStatus::Ok;
    std::uint32_t noise_ = 0x12345679u;
};

}  // namespace rd::sim
