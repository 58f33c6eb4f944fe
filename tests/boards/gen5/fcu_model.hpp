#pragma once
// A model of the gen5 board's Flash Control Unit and its data flash, as an FcuBus for the
// desktop tests of FcuDataFlash. It behaves as the RX62N-family FCU is documented to
// (flash_registers.hpp), and is stricter than the chip where the chip's answer is
// "undefined": every access the driver must never make is counted as a violation.
//
//   - The FCU RAM must hold the FCU firmware (copied with FCURAME enabled, FENTRYR = 0)
//     before a command is taken; a command before that sets FSTATR1.FCUERR.
//   - Commands are byte writes (program data: 16-bit writes) to data flash addresses in
//     data flash P/E mode (FENTRYR = 0x0080, entered from 0x0000, key 0xAA). A wrong
//     sequence sets ILGLERR and locks the FCU until a status clear (0x50), which it takes
//     only once FASTAT's access error flags are cleared.
//   - Erase, program, blank check and the clock notification keep FRDY at 0 for a number
//     of FSTATR0 reads (Timing); a command written meanwhile is illegal.
//   - Erased cells read as pseudo-random data, different on every read: only a blank
//     check tells them apart. Programming a unit not erased sets PRGERR (and leaves the
//     unit undefined); a program writes exactly one 8-byte unit.
//   - Erase and program need the clock notified, FWEPROR = 0x01 and the block's DFLWE
//     bit; reading needs read mode and the block's DFLRE bit.
//   - Injected faults: a failing erase or program, a stuck FRDY, an FCU internal error.
//     FRESETR (key 0xCC, held >= 35 us of delay_us) aborts the running operation and
//     leaves its range undefined.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "flash_registers.hpp"

namespace rd::gen5::test {

enum class AccessKind : std::uint8_t { Read8, Read16, Write8, Write16, ReadBytes, Delay };

struct Access {
    AccessKind kind;
    std::uint32_t address;
    std::uint32_t value;    // read or written; ReadBytes: the length; Delay: microseconds
    std::uint16_t fentryr;  // the FCU's mode when the access was made
};

struct FcuTiming {
    std::uint32_t erase_reads = 6;  // FSTATR0 reads with FRDY = 0
    std::uint32_t program_reads = 3;
    std::uint32_t blank_check_reads = 1;
    std::uint32_t notify_reads = 2;
    std::uint32_t fentryr_settle_accesses = 1;  // a FENTRYR write takes effect after this many accesses
};

class FcuModel {
   public:
    explicit FcuModel(std::uint32_t seed = 0x2012u);

    // --- FcuBus ---
    std::uint8_t read8(std::uint32_t address);
    std::uint16_t read16(std::uint32_t address);
    void write8(std::uint32_t address, std::uint8_t value);
    void write16(std::uint32_t address, std::uint16_t value);
    void read_bytes(std::uint32_t address, std::span<std::uint8_t> out);
    void delay_us(std::uint32_t us);

    // --- Inspection ---
    [[nodiscard]] const std::vector<Access>& log() const { return log_; }
    void clear_log() { log_.clear(); }
    [[nodiscard]] std::size_t violations() const { return violations_.size(); }
    [[nodiscard]] std::string violation_report() const;
    [[nodiscard]] bool fcu_ram_holds_firmware() const { return fcu_ram_ == firmware_; }
    [[nodiscard]] bool clock_notified() const { return clock_notified_; }
    [[nodiscard]] std::uint16_t notified_clock_MHz() const { return notified_MHz_; }
    [[nodiscard]] std::uint16_t read_enabled_blocks() const { return dflre_; }
    [[nodiscard]] std::uint16_t pe_enabled_blocks() const { return dflwe_; }
    [[nodiscard]] std::uint16_t fentryr() const { return fentryr_; }
    [[nodiscard]] std::uint8_t fwepror() const { return fwepror_; }
    [[nodiscard]] std::uint8_t fstatr0() const;  // without counting as a read
    [[nodiscard]] bool command_locked() const { return locked_; }
    [[nodiscard]] bool fcu_error() const { return fcu_error_; }
    [[nodiscard]] bool busy() const { return busy_ != Busy::None; }
    [[nodiscard]] unsigned resets() const { return resets_; }
    [[nodiscard]] std::uint32_t time_us() const { return time_us_; }
    [[nodiscard]] std::uint32_t fstatr0_reads() const { return fstatr0_reads_; }
    // The cells' truth, whatever reading them would return (offsets into the data flash).
    [[nodiscard]] bool is_erased(std::uint32_t offset, std::uint32_t length) const;
    [[nodiscard]] bool is_programmed(std::uint32_t offset, std::uint32_t length) const;
    [[nodiscard]] std::uint8_t stored(std::uint32_t offset) const { return cells_[offset]; }

    // --- Faults and back doors ---
    void fail_next_erase() { fail_erase_ = true; }
    void fail_next_program() { fail_program_ = true; }
    void stick_frdy() { stick_ = true; }  // the next operation never ends (until reset)
    void fail_next_with_fcu_error() { fcu_error_next_ = true; }
    void revoke_pe_enable(std::uint16_t blocks) { dflwe_ = static_cast<std::uint16_t>(dflwe_ & ~blocks); }
    void revoke_read_enable(std::uint16_t blocks) { dflre_ = static_cast<std::uint16_t>(dflre_ & ~blocks); }

    FcuTiming timing;

   private:
    enum class Unit : std::uint8_t { Erased, Programmed, Undefined };
    enum class Busy : std::uint8_t { None, Erase, Program, BlankCheck, Notify };
    enum class Sequence : std::uint8_t {
        Idle,
        EraseArmed,
        ProgramCount,
        ProgramData,
        ProgramFinal,
        BlankArmed,
        NotifyCount,
        NotifyData,
        NotifyFinal
    };
    static constexpr std::uint32_t kUnits = fcu::kDataFlashBytes / fcu::kProgramUnitBytes;
    static constexpr std::uint32_t kUnitsPerBlock = fcu::kBlockBytes / fcu::kProgramUnitBytes;

    void record(AccessKind kind, std::uint32_t address, std::uint32_t value);
    void settle();
    void violation(const std::string& what, std::uint32_t address);
    std::uint8_t random_byte();
    [[nodiscard]] static bool in_data_flash(std::uint32_t address) {
        return address >= fcu::kDataFlashBase && address - fcu::kDataFlashBase < fcu::kDataFlashBytes;
    }
    [[nodiscard]] static bool in_fcu_ram(std::uint32_t address) {
        return address >= fcu::kFcuRamBase && address - fcu::kFcuRamBase < fcu::kFcuRamBytes;
    }
    [[nodiscard]] static bool in_firmware(std::uint32_t address) {
        return address >= fcu::kFirmwareBase && address - fcu::kFirmwareBase < fcu::kFcuRamBytes;
    }
    [[nodiscard]] static std::uint32_t block_of(std::uint32_t address) {
        return (address - fcu::kDataFlashBase) / fcu::kBlockBytes;
    }
    [[nodiscard]] bool in_pe_mode() const { return fentryr_ == fcu::kFentryrFentryd; }

    std::uint8_t read_register8(std::uint32_t address);
    std::uint16_t read_register16(std::uint32_t address);
    void write_register8(std::uint32_t address, std::uint8_t value);
    void write_register16(std::uint32_t address, std::uint16_t value);
    bool check_flash_read(std::uint32_t address, std::uint32_t length);
    std::uint8_t flash_byte(std::uint32_t address, bool allowed);
    void write_fcu_ram(std::uint32_t address, std::uint8_t value);
    void command(std::uint32_t address, std::uint16_t value, bool word);
    void illegal(const std::string& why, std::uint32_t address);
    void access_error(std::uint8_t fastat_flag, const std::string& why, std::uint32_t address);
    void start(Busy operation, std::uint32_t address);
    void complete();
    void make_undefined(std::uint32_t first_unit, std::uint32_t units);
    void write_fentryr(std::uint16_t value);
    void write_fresetr(std::uint16_t value);

    std::array<std::uint8_t, fcu::kDataFlashBytes> cells_{};
    std::array<Unit, kUnits> units_{};
    std::array<std::uint8_t, fcu::kFcuRamBytes> firmware_{};
    std::array<std::uint8_t, fcu::kFcuRamBytes> fcu_ram_{};
    std::uint32_t rng_;

    // Registers.
    std::uint8_t fmodr_ = 0;
    std::uint8_t fastat_errors_ = 0;
    std::uint8_t faeint_ = 0x9B;
    std::uint8_t frdyie_ = 0;
    std::uint16_t dflre_ = 0;
    std::uint16_t dflwe_ = 0;
    bool fcu_ram_enabled_ = false;
    std::uint8_t fstatr0_errors_ = 0;
    bool fcu_error_ = false;
    std::uint16_t fentryr_ = 0;
    std::uint16_t fentryr_pending_ = 0;
    std::uint32_t fentryr_settle_ = 0;  // accesses until fentryr_pending_ applies
    bool in_reset_ = false;
    std::uint32_t reset_since_us_ = 0;
    std::uint16_t dflbccnt_ = 0;
    std::uint16_t dflbcstat_ = 0;
    std::uint16_t pckar_ = 0;
    std::uint8_t fwepror_ = fcu::kFweprorDisable;

    // The FCU.
    bool locked_ = false;
    Sequence sequence_ = Sequence::Idle;
    std::uint32_t sequence_address_ = 0;
    std::uint32_t words_ = 0;
    std::array<std::uint8_t, fcu::kProgramUnitBytes> program_data_{};
    std::uint32_t program_address_ = 0;
    Busy busy_ = Busy::None;
    std::uint32_t busy_address_ = 0;
    std::uint32_t busy_reads_left_ = 0;
    bool busy_stuck_ = false;
    bool clock_notified_ = false;
    std::uint16_t notified_MHz_ = 0;

    bool fail_erase_ = false;
    bool fail_program_ = false;
    bool stick_ = false;
    bool fcu_error_next_ = false;

    std::vector<Access> log_;
    std::vector<std::string> violations_;
    unsigned resets_ = 0;
    std::uint32_t time_us_ = 0;
    std::uint32_t fstatr0_reads_ = 0;
};

}  // namespace rd::gen5::test
