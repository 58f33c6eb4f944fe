#pragma once
// The gen5 board's parameter flash: FcuDataFlash over the CPU's own bus, on the first
// two data flash blocks (2 x 2 KiB; the journal alternates between them).
#include <cstdint>
#include <span>

#include "fcu_data_flash.hpp"
#include "fcu_rom_flash.hpp"
#include "fpga_registers.hpp"

namespace rd::gen5 {

// Volatile accesses of exactly the width asked (the SH2A is big-endian, as FcuBus
// expects); delays count the FPGA's free-running microsecond timer; keep_alive kicks the
// FPGA's watchdog. All inline: the ROM driver's RAM-resident code must not call into ROM.
struct MmioBus {
    [[nodiscard]] std::uint8_t read8(std::uint32_t address) {
        return *reinterpret_cast<volatile std::uint8_t*>(at(address));
    }
    [[nodiscard]] std::uint16_t read16(std::uint32_t address) {
        return *reinterpret_cast<volatile std::uint16_t*>(at(address));
    }
    void write8(std::uint32_t address, std::uint8_t value) {
        *reinterpret_cast<volatile std::uint8_t*>(at(address)) = value;
    }
    void write16(std::uint32_t address, std::uint16_t value) {
        *reinterpret_cast<volatile std::uint16_t*>(at(address)) = value;
    }
    void read_bytes(std::uint32_t address, std::span<std::uint8_t> out) {
        const volatile std::uint8_t* from = reinterpret_cast<const volatile std::uint8_t*>(at(address));
        for (auto& byte : out) byte = *from++;
    }
    void delay_us(std::uint32_t us) {
        const std::uint32_t start = fpga::reg(fpga::kTimerUs);
        // More than us ticks: the first may come at once.
        while (fpga::reg(fpga::kTimerUs) - start <= us) {}
    }
    void keep_alive() { fpga::reg(fpga::kWatchdogKick) = fpga::kWatchdogKey; }

   private:
    static std::uintptr_t at(std::uint32_t address) { return std::uintptr_t{address}; }
};
static_assert(FcuRomBus<MmioBus>);

// ASSUMPTION (flash_registers.hpp): the FCU's clock is the SH7216's peripheral clock,
// taken as 50 MHz (no clock set-up in this repository says otherwise yet).
inline constexpr FcuDataFlashConfig kParamFlashConfig{
    .first_block = 0, .block_count = 2, .peripheral_clock_MHz = 50, .ready_timeout_us = 2000};
static_assert(is_valid(kParamFlashConfig));

using DataFlash = FcuDataFlash<MmioBus>;
extern template class FcuDataFlash<MmioBus>;

// The ROM's image areas (memory_map.h): the running image and the update area. The
// bootloader's two blocks lie before both and are in neither.
inline constexpr RomArea kRunningArea{RD_GEN5_RUN_AREA_ORIGIN, {8192, 8192, 8192, 8192, 8192, 8192, 65536}};
inline constexpr RomArea kUpdateArea{RD_GEN5_UPDATE_AREA_ORIGIN, {131072}};
static_assert(area_bytes(kRunningArea) == RD_GEN5_RUN_AREA_LENGTH &&
              area_bytes(kUpdateArea) == RD_GEN5_UPDATE_AREA_LENGTH);
static_assert(kRunningArea.origin >= RD_GEN5_BOOT_ORIGIN + RD_GEN5_BOOT_LENGTH, "the bootloader is in no area");
static_assert(kUpdateArea.origin >= kRunningArea.origin + area_bytes(kRunningArea), "the areas do not overlap");

using RomFlash = FcuRomFlash<MmioBus>;
extern template class FcuRomFlash<MmioBus>;

}  // namespace rd::gen5
