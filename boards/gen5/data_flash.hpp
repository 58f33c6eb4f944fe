#pragma once
// The gen5 board's parameter flash: FcuDataFlash over the CPU's own bus, on the first
// two data flash blocks (2 x 2 KiB; the journal alternates between them).
#include <cstdint>
#include <span>

#include "fcu_data_flash.hpp"

namespace rd::gen5 {

// Volatile accesses of exactly the width asked (the SH2A is big-endian, as FcuBus
// expects); delays count the FPGA's free-running microsecond timer.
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
    void delay_us(std::uint32_t us);

   private:
    static std::uintptr_t at(std::uint32_t address) { return std::uintptr_t{address}; }
};
static_assert(FcuBus<MmioBus>);

// ASSUMPTION (flash_registers.hpp): the FCU's clock is the SH7216's peripheral clock,
// taken as 50 MHz (no clock set-up in this repository says otherwise yet).
inline constexpr FcuDataFlashConfig kParamFlashConfig{
    .first_block = 0, .block_count = 2, .peripheral_clock_MHz = 50, .ready_timeout_us = 2000};
static_assert(is_valid(kParamFlashConfig));

using DataFlash = FcuDataFlash<MmioBus>;
extern template class FcuDataFlash<MmioBus>;

}  // namespace rd::gen5
