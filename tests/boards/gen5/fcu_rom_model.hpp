#pragma once
// A model of the gen5 FCU's ROM (code flash) P/E mode, as an FcuRomBus for the desktop
// tests of FcuRomFlash (fcu_rom_flash.hpp). As flash_registers.hpp assumes the chip to be:
//
//   - FENTRYR (key 0xAA) goes from read mode (0) to ROM P/E mode (FENTRY0) and back; in
//     ROM P/E mode the ROM cannot be read: any read of a ROM address then is a violation
//     (on the chip the CPU would fetch garbage instructions).
//   - Commands are byte writes (program data: 16-bit writes) to ROM addresses in ROM P/E
//     mode with FWEPROR = 0x01: erase 0x20 0xD0 at a block's first address; program 0xE8
//     0x80, 128 data words, 0xD0 at a 256-byte unit (programming a unit not erased sets
//     PRGERR and leaves it undefined); status clear 0x50. Anything else is illegal (ILGLERR).
//   - Erase and program keep FRDY at 0 for a number of FSTATR0 reads; FRESETR aborts.
//   - The watchdog must be fed while waiting (keep_alive counts).
// Blocks: 8 KiB over the first 64 KiB, then 64 KiB, then 128 KiB (memory_map.h).
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "flash_registers.hpp"

namespace rd::gen5::test {

class FcuRomModel {
   public:
    static constexpr std::uint32_t kRomBytes = 0x40000;  // 256 KiB: the bootloader and both areas
    static constexpr std::uint32_t kUnit = fcu::kRomProgramUnitBytes;

    FcuRomModel() { cells_.fill(0xFF); }

    // --- FcuRomBus ---
    std::uint8_t read8(std::uint32_t address);
    std::uint16_t read16(std::uint32_t address);
    void write8(std::uint32_t address, std::uint8_t value);
    void write16(std::uint32_t address, std::uint16_t value);
    void read_bytes(std::uint32_t address, std::span<std::uint8_t> out);
    void delay_us(std::uint32_t us) { time_us_ += us; }
    void keep_alive() { ++keep_alives_; }

    // --- Inspection and faults ---
    [[nodiscard]] const std::vector<std::string>& violations() const { return violations_; }
    [[nodiscard]] std::uint16_t fentryr() const { return fentryr_; }
    [[nodiscard]] std::uint8_t fwepror() const { return fwepror_; }
    [[nodiscard]] std::uint32_t keep_alives() const { return keep_alives_; }
    [[nodiscard]] std::uint32_t writes() const { return writes_; }
    [[nodiscard]] std::uint32_t erases() const { return erases_; }
    [[nodiscard]] std::uint32_t programs() const { return programs_; }
    [[nodiscard]] std::uint8_t cell(std::uint32_t address) const { return cells_[address]; }
    void fail_next_erase() { fail_erase_ = true; }
    void stick_frdy() { stuck_ = true; }
    void enter_data_flash_pe() { fentryr_ = fcu::kFentryrFentryd; }  // another driver's operation under way

    std::uint32_t erase_reads = 20;  // FSTATR0 reads with FRDY = 0
    std::uint32_t program_reads = 4;

   private:
    enum class Seq : std::uint8_t { Idle, EraseArmed, ProgramCount, ProgramData, ProgramFinal };

    [[nodiscard]] static bool in_rom(std::uint32_t a) { return a < kRomBytes; }
    [[nodiscard]] static std::uint32_t block_start(std::uint32_t a);
    void violation(const std::string& what, std::uint32_t address);
    void illegal(const std::string& why, std::uint32_t address);
    void command(std::uint32_t address, std::uint16_t value, bool word);
    void finish();

    std::array<std::uint8_t, kRomBytes> cells_{};
    std::array<bool, kRomBytes / kUnit> programmed_{};
    std::uint16_t fentryr_ = 0;
    std::uint8_t fwepror_ = fcu::kFweprorDisable;
    std::uint8_t fstatr0_errors_ = 0;
    bool locked_ = false;
    Seq seq_ = Seq::Idle;
    std::uint32_t seq_address_ = 0;
    std::uint32_t words_ = 0;
    std::array<std::uint8_t, kUnit> data_{};
    std::uint32_t busy_reads_ = 0;
    bool busy_ = false;
    bool busy_erase_ = false;
    std::uint32_t busy_address_ = 0;
    bool fail_erase_ = false;
    bool stuck_ = false;
    bool in_reset_ = false;
    std::uint32_t time_us_ = 0;
    std::uint32_t keep_alives_ = 0;
    std::uint32_t writes_ = 0;
    std::uint32_t erases_ = 0;
    std::uint32_t programs_ = 0;
    std::vector<std::string> violations_;
};

}  // namespace rd::gen5::test
