#include "fcu_model.hpp"

#include <algorithm>
#include <cstdio>

namespace rd::gen5::test {

FcuModel::FcuModel(std::uint32_t seed) : rng_(seed == 0 ? 1u : seed) {
    for (auto& byte : firmware_) byte = random_byte();
    for (auto& byte : cells_) byte = random_byte();
    units_.fill(Unit::Erased);
}

std::uint8_t FcuModel::random_byte() {
    rng_ ^= rng_ << 13;  // xorshift32
    rng_ ^= rng_ >> 17;
    rng_ ^= rng_ << 5;
    return static_cast<std::uint8_t>(rng_ >> 24);
}

void FcuModel::record(AccessKind kind, std::uint32_t address, std::uint32_t value) {
    log_.push_back({kind, address, value, fentryr_});
}

void FcuModel::settle() {
    if (fentryr_settle_ > 0 && --fentryr_settle_ == 0) fentryr_ = fentryr_pending_;
}

void FcuModel::violation(const std::string& what, std::uint32_t address) {
    char where[32];
    std::snprintf(where, sizeof where, " (at 0x%08X)", static_cast<unsigned>(address));
    violations_.push_back(what + where);
}

std::string FcuModel::violation_report() const {
    std::string report;
    for (const auto& v : violations_) report += v + "\n";
    return report;
}

std::uint8_t FcuModel::fstatr0() const {
    return static_cast<std::uint8_t>(fstatr0_errors_ | (busy_ == Busy::None ? fcu::kFstatr0Frdy : 0));
}

bool FcuModel::is_erased(std::uint32_t offset, std::uint32_t length) const {
    for (std::uint32_t u = offset / fcu::kProgramUnitBytes; u * fcu::kProgramUnitBytes < offset + length; ++u) {
        if (units_[u] != Unit::Erased) return false;
    }
    return true;
}

bool FcuModel::is_programmed(std::uint32_t offset, std::uint32_t length) const {
    for (std::uint32_t u = offset / fcu::kProgramUnitBytes; u * fcu::kProgramUnitBytes < offset + length; ++u) {
        if (units_[u] != Unit::Programmed) return false;
    }
    return true;
}

// --- Bus ----------------------------------------------------------------------------------

std::uint8_t FcuModel::read8(std::uint32_t address) {
    settle();
    std::uint8_t value = 0;
    if (in_data_flash(address)) {
        value = flash_byte(address, check_flash_read(address, 1));
    } else if (in_fcu_ram(address)) {
        value = fcu_ram_[address - fcu::kFcuRamBase];
    } else if (in_firmware(address)) {
        value = firmware_[address - fcu::kFirmwareBase];
    } else {
        value = read_register8(address);
    }
    record(AccessKind::Read8, address, value);
    return value;
}

std::uint16_t FcuModel::read16(std::uint32_t address) {
    settle();
    if (address % 2 != 0) violation("misaligned 16-bit read", address);
    std::uint16_t value = 0;
    auto pair = [](std::uint8_t high, std::uint8_t low) { return static_cast<std::uint16_t>((high << 8) | low); };
    if (in_data_flash(address)) {
        const bool allowed = check_flash_read(address, 2);
        const std::uint8_t high = flash_byte(address, allowed);
        value = pair(high, flash_byte(address + 1, allowed));
    } else if (in_fcu_ram(address)) {
        value = pair(fcu_ram_[address - fcu::kFcuRamBase], fcu_ram_[address + 1 - fcu::kFcuRamBase]);
    } else if (in_firmware(address)) {
        value = pair(firmware_[address - fcu::kFirmwareBase], firmware_[address + 1 - fcu::kFirmwareBase]);
    } else {
        value = read_register16(address);
    }
    record(AccessKind::Read16, address, value);
    return value;
}

void FcuModel::read_bytes(std::uint32_t address, std::span<std::uint8_t> out) {
    settle();
    record(AccessKind::ReadBytes, address, static_cast<std::uint32_t>(out.size()));
    if (out.empty()) return;
    if (!in_data_flash(address) || !in_data_flash(address + static_cast<std::uint32_t>(out.size()) - 1)) {
        violation("read_bytes outside the data flash", address);
        for (auto& byte : out) byte = random_byte();
        return;
    }
    const bool allowed = check_flash_read(address, static_cast<std::uint32_t>(out.size()));
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = flash_byte(address + static_cast<std::uint32_t>(i), allowed);
}

void FcuModel::write8(std::uint32_t address, std::uint8_t value) {
    settle();
    record(AccessKind::Write8, address, value);
    if (in_data_flash(address)) {
        command(address, value, false);
    } else if (in_fcu_ram(address)) {
        write_fcu_ram(address, value);
    } else if (in_firmware(address)) {
        violation("write to the FCU firmware area", address);
    } else {
        write_register8(address, value);
    }
}

void FcuModel::write16(std::uint32_t address, std::uint16_t value) {
    settle();
    record(AccessKind::Write16, address, value);
    if (address % 2 != 0) violation("misaligned 16-bit write", address);
    if (in_data_flash(address)) {
        command(address, value, true);
    } else if (in_fcu_ram(address)) {
        write_fcu_ram(address, static_cast<std::uint8_t>(value >> 8));  // big-endian
        write_fcu_ram(address + 1, static_cast<std::uint8_t>(value));
    } else if (in_firmware(address)) {
        violation("write to the FCU firmware area", address);
    } else {
        write_register16(address, value);
    }
}

void FcuModel::delay_us(std::uint32_t us) {
    time_us_ += us;
    record(AccessKind::Delay, 0, us);
}

// --- Data flash reads ---------------------------------------------------------------------

bool FcuModel::check_flash_read(std::uint32_t address, std::uint32_t length) {
    if ((fentryr_ & fcu::kFentryrFentryd) != 0) {
        violation("data flash read in P/E mode", address);
        return false;
    }
    for (std::uint32_t block = block_of(address); block <= block_of(address + length - 1); ++block) {
        if ((dflre_ & (1u << block)) == 0) {
            access_error(fcu::kFastatDflrpe, "read of a block not enabled in DFLRE", address);
            return false;
        }
    }
    return true;
}

std::uint8_t FcuModel::flash_byte(std::uint32_t address, bool allowed) {
    const std::uint32_t offset = address - fcu::kDataFlashBase;
    if (!allowed || units_[offset / fcu::kProgramUnitBytes] == Unit::Erased) return random_byte();
    return cells_[offset];
}

void FcuModel::write_fcu_ram(std::uint32_t address, std::uint8_t value) {
    if (!fcu_ram_enabled_) {
        violation("FCU RAM written without FCURAME.FCRME", address);
    } else if (fentryr_ != 0 || fentryr_settle_ != 0) {
        violation("FCU RAM written while the FCU runs (FENTRYR != 0)", address);
    } else {
        fcu_ram_[address - fcu::kFcuRamBase] = value;
    }
}

// --- Registers ----------------------------------------------------------------------------

std::uint8_t FcuModel::read_register8(std::uint32_t address) {
    switch (address) {
        case fcu::kFstatr0:
            ++fstatr0_reads_;
            if (busy_ != Busy::None && !busy_stuck_) {
                if (busy_reads_left_ > 0) {
                    --busy_reads_left_;
                } else {
                    complete();
                }
            }
            return fstatr0();
        case fcu::kFstatr1: return fcu_error_ ? fcu::kFstatr1Fcuerr : 0;
        case fcu::kFastat: return static_cast<std::uint8_t>(fastat_errors_ | (locked_ ? fcu::kFastatCmdlk : 0));
        case fcu::kFmodr: return fmodr_;
        case fcu::kFaeint: return faeint_;
        case fcu::kFrdyie: return frdyie_;
        case fcu::kFwepror: return fwepror_;
        default: violation("8-bit read of no 8-bit register", address); return 0;
    }
}

std::uint16_t FcuModel::read_register16(std::uint32_t address) {
    switch (address) {
        case fcu::kFentryr: return fentryr_;  // the key byte reads as 0
        case fcu::kFresetr: return in_reset_ ? fcu::kFresetrFreset : 0;
        case fcu::kFcurame: return fcu_ram_enabled_ ? fcu::kFcurameFcrme : 0;
        case fcu::kDflre0: return static_cast<std::uint16_t>(dflre_ & 0xFFu);
        case fcu::kDflre1: return static_cast<std::uint16_t>(dflre_ >> 8);
        case fcu::kDflwe0: return static_cast<std::uint16_t>(dflwe_ & 0xFFu);
        case fcu::kDflwe1: return static_cast<std::uint16_t>(dflwe_ >> 8);
        case fcu::kDflbccnt: return dflbccnt_;
        case fcu::kDflbcstat: return dflbcstat_;
        case fcu::kPckar: return pckar_;
        default: violation("16-bit read of no 16-bit register", address); return 0;
    }
}

void FcuModel::write_register8(std::uint32_t address, std::uint8_t value) {
    switch (address) {
        case fcu::kFastat:  // writing 0 clears an access error flag; CMDLK is read-only
            fastat_errors_ = static_cast<std::uint8_t>(fastat_errors_ & value);
            break;
        case fcu::kFmodr:
            if (busy_ != Busy::None) violation("FMODR changed while the FCU is busy", address);
            fmodr_ = static_cast<std::uint8_t>(value & fcu::kFmodrFrdmd);
            break;
        case fcu::kFaeint: faeint_ = value; break;
        case fcu::kFrdyie: frdyie_ = value; break;
        case fcu::kFwepror: fwepror_ = static_cast<std::uint8_t>(value & 0x03u); break;
        case fcu::kFstatr0:
        case fcu::kFstatr1: violation("write to a read-only status register", address); break;
        default: violation("8-bit write to no 8-bit register", address); break;
    }
}

void FcuModel::write_register16(std::uint32_t address, std::uint16_t value) {
    const auto key = static_cast<std::uint16_t>(value & fcu::kKeyMask);
    const auto low = static_cast<std::uint16_t>(value & 0x00FFu);
    auto keyed = [&](std::uint16_t expected) {
        if (key == expected) return true;
        violation("keyed register written without its key", address);
        return false;
    };
    switch (address) {
        case fcu::kFentryr: write_fentryr(value); break;
        case fcu::kFresetr: write_fresetr(value); break;
        case fcu::kFcurame:
            if (keyed(fcu::kFcurameKey)) fcu_ram_enabled_ = (value & fcu::kFcurameFcrme) != 0;
            break;
        case fcu::kDflre0:
            if (keyed(fcu::kDflre0Key)) dflre_ = static_cast<std::uint16_t>((dflre_ & 0xFF00u) | low);
            break;
        case fcu::kDflre1:
            if (keyed(fcu::kDflre1Key))
                dflre_ = static_cast<std::uint16_t>((dflre_ & 0x00FFu) | (std::uint32_t{low} << 8));
            break;
        case fcu::kDflwe0:
            if (keyed(fcu::kDflwe0Key)) dflwe_ = static_cast<std::uint16_t>((dflwe_ & 0xFF00u) | low);
            break;
        case fcu::kDflwe1:
            if (keyed(fcu::kDflwe1Key))
                dflwe_ = static_cast<std::uint16_t>((dflwe_ & 0x00FFu) | (std::uint32_t{low} << 8));
            break;
        case fcu::kDflbccnt:
            if (busy_ != Busy::None) violation("DFLBCCNT changed while the FCU is busy", address);
            dflbccnt_ = static_cast<std::uint16_t>(value & (fcu::kDflbccntBcsize | fcu::kDflbccntBcadr));
            break;
        case fcu::kPckar:
            if (busy_ != Busy::None) violation("PCKAR changed while the FCU is busy", address);
            pckar_ = low;
            break;
        default: violation("16-bit write to no 16-bit register", address); break;
    }
}

void FcuModel::write_fentryr(std::uint16_t value) {
    if ((value & fcu::kKeyMask) != fcu::kFentryrKey) {
        violation("FENTRYR written without its key", fcu::kFentryr);
        return;
    }
    if (busy_ != Busy::None) {
        violation("FENTRYR written while the FCU is busy", fcu::kFentryr);
        return;
    }
    const auto mode = static_cast<std::uint16_t>(value & 0x00FFu);
    if (mode != fcu::kFentryrReadMode && mode != fcu::kFentryrFentryd) {
        violation("FENTRYR: only read mode or data flash P/E mode is expected", fcu::kFentryr);
        return;
    }
    const std::uint16_t current = fentryr_settle_ != 0 ? fentryr_pending_ : fentryr_;
    if (mode != fcu::kFentryrReadMode && current != fcu::kFentryrReadMode) {
        violation("FENTRYR: P/E mode entered from a P/E mode (clear it to 0 first)", fcu::kFentryr);
        return;
    }
    if (mode == current && fentryr_settle_ == 0) return;            // already there
    if (mode == fcu::kFentryrReadMode) sequence_ = Sequence::Idle;  // an unfinished command is dropped
    fentryr_pending_ = mode;
    fentryr_settle_ = timing.fentryr_settle_accesses;
    if (fentryr_settle_ == 0) fentryr_ = mode;
}

void FcuModel::write_fresetr(std::uint16_t value) {
    if ((value & fcu::kKeyMask) != fcu::kFresetrKey) {
        violation("FRESETR written without its key", fcu::kFresetr);
        return;
    }
    if ((value & fcu::kFresetrFreset) != 0) {
        if (in_reset_) return;
        in_reset_ = true;
        reset_since_us_ = time_us_;
        ++resets_;
        const std::uint32_t offset = busy_address_ - fcu::kDataFlashBase;
        if (busy_ == Busy::Erase) make_undefined(block_of(busy_address_) * kUnitsPerBlock, kUnitsPerBlock);
        if (busy_ == Busy::Program) make_undefined(offset / fcu::kProgramUnitBytes, 1);
        busy_ = Busy::None;
        busy_stuck_ = false;
        fstatr0_errors_ = 0;
        fcu_error_ = false;
        fastat_errors_ = 0;
        locked_ = false;
        sequence_ = Sequence::Idle;
    } else if (in_reset_) {
        if (time_us_ - reset_since_us_ < fcu::kResetHold_us) violation("FRESET released before tRESW", fcu::kFresetr);
        in_reset_ = false;
    }
}

// --- The FCU's command state machine ---------------------------------------------------------

void FcuModel::access_error(std::uint8_t fastat_flag, const std::string& why, std::uint32_t address) {
    fastat_errors_ = static_cast<std::uint8_t>(fastat_errors_ | fastat_flag);
    fstatr0_errors_ = static_cast<std::uint8_t>(fstatr0_errors_ | fcu::kFstatr0Ilglerr);
    locked_ = true;
    sequence_ = Sequence::Idle;
    violation(why, address);
}

void FcuModel::illegal(const std::string& why, std::uint32_t address) {
    fstatr0_errors_ = static_cast<std::uint8_t>(fstatr0_errors_ | fcu::kFstatr0Ilglerr);
    locked_ = true;
    sequence_ = Sequence::Idle;
    violation(why, address);
}

void FcuModel::command(std::uint32_t address, std::uint16_t value, bool word) {
    if (in_reset_) {
        violation("FCU command while the FCU is held in reset", address);
        return;
    }
    if (!in_pe_mode()) {
        access_error(fcu::kFastatDflae, "FCU command outside data flash P/E mode", address);
        return;
    }
    if (!fcu_ram_holds_firmware()) {
        fcu_error_ = true;
        violation("FCU command before the FCU firmware is in the FCU RAM", address);
        return;
    }
    if (busy_ != Busy::None) {
        illegal("FCU command while the FCU is busy", address);
        return;
    }
    const auto byte = static_cast<std::uint8_t>(value);
    if (locked_) {
        if (!word && byte == fcu::kCmdStatusClear && fastat_errors_ == 0) {
            locked_ = false;
            fstatr0_errors_ = 0;
        } else {
            violation("FCU command while command-locked (ignored)", address);
        }
        return;
    }
    const bool same_block = block_of(address) == block_of(sequence_address_);
    switch (sequence_) {
        case Sequence::Idle:
            if (word) return illegal("data word outside a program command", address);
            sequence_address_ = address;
            switch (byte) {
                case fcu::kCmdStatusClear: fstatr0_errors_ = 0; return;
                case fcu::kCmdErase: sequence_ = Sequence::EraseArmed; return;
                case fcu::kCmdProgram: sequence_ = Sequence::ProgramCount; return;
                case fcu::kCmdBlankCheck: sequence_ = Sequence::BlankArmed; return;
                case fcu::kCmdClockNotify: sequence_ = Sequence::NotifyCount; return;
                default: return illegal("unknown FCU command", address);
            }
        case Sequence::EraseArmed:
            if (word || byte != fcu::kCmdFinal || !same_block)
                return illegal("erase not confirmed at its block", address);
            return start(Busy::Erase, sequence_address_);
        case Sequence::ProgramCount:
            if (word || byte != fcu::kProgramWords) return illegal("program word count is not 4", address);
            sequence_ = Sequence::ProgramData;
            words_ = 0;
            return;
        case Sequence::ProgramData:
            if (!word) return illegal("program data must be 16-bit writes", address);
            if (words_ == 0) {
                if ((address - fcu::kDataFlashBase) % fcu::kProgramUnitBytes != 0) {
                    return illegal("program address not on an 8-byte unit", address);
                }
                program_address_ = address;
            }
            program_data_[2 * words_] = static_cast<std::uint8_t>(value >> 8);
            program_data_[2 * words_ + 1] = static_cast<std::uint8_t>(value);
            if (++words_ == fcu::kProgramWords) sequence_ = Sequence::ProgramFinal;
            return;
        case Sequence::ProgramFinal:
            if (word || byte != fcu::kCmdFinal) return illegal("program not confirmed", address);
            return start(Busy::Program, program_address_);
        case Sequence::BlankArmed:
            if (word || byte != fcu::kCmdFinal || !same_block) return illegal("blank check not confirmed", address);
            if ((fmodr_ & fcu::kFmodrFrdmd) == 0) return illegal("blank check outside register read mode", address);
            return start(Busy::BlankCheck, sequence_address_);
        case Sequence::NotifyCount:
            if (word || byte != fcu::kClockNotifyCount) return illegal("clock notification count", address);
            sequence_ = Sequence::NotifyData;
            words_ = 0;
            return;
        case Sequence::NotifyData:
            if (!word || value != fcu::kClockNotifyWord) return illegal("clock notification data", address);
            if (++words_ == fcu::kClockNotifyCount) sequence_ = Sequence::NotifyFinal;
            return;
        case Sequence::NotifyFinal:
            if (word || byte != fcu::kCmdFinal) return illegal("clock notification not confirmed", address);
            return start(Busy::Notify, address);
    }
}

void FcuModel::start(Busy operation, std::uint32_t address) {
    sequence_ = Sequence::Idle;
    if (operation == Busy::Notify && (pckar_ < 8 || pckar_ > 100)) return illegal("PCKAR not a clock in MHz", address);
    if (operation != Busy::Notify && !clock_notified_) return illegal("command before the clock notification", address);
    if (operation == Busy::Erase || operation == Busy::Program) {
        if (fwepror_ != fcu::kFweprorEnable) return illegal("erase/program with FWEPROR not 0x01", address);
        if ((dflwe_ & (1u << block_of(address))) == 0) {
            return access_error(fcu::kFastatDflwpe, "erase/program of a block not enabled in DFLWE", address);
        }
    }
    busy_ = operation;
    busy_address_ = address;
    busy_stuck_ = stick_;
    stick_ = false;
    switch (operation) {
        case Busy::Erase: busy_reads_left_ = timing.erase_reads; break;
        case Busy::Program: busy_reads_left_ = timing.program_reads; break;
        case Busy::BlankCheck: busy_reads_left_ = timing.blank_check_reads; break;
        case Busy::Notify: busy_reads_left_ = timing.notify_reads; break;
        case Busy::None: break;
    }
}

void FcuModel::make_undefined(std::uint32_t first_unit, std::uint32_t units) {
    for (std::uint32_t u = first_unit; u < first_unit + units; ++u) {
        units_[u] = Unit::Undefined;
        for (std::uint32_t i = 0; i < fcu::kProgramUnitBytes; ++i)
            cells_[u * fcu::kProgramUnitBytes + i] = random_byte();
    }
}

void FcuModel::complete() {
    const Busy operation = busy_;
    busy_ = Busy::None;
    const std::uint32_t offset = busy_address_ - fcu::kDataFlashBase;
    const std::uint32_t unit = offset / fcu::kProgramUnitBytes;
    const std::uint32_t block_unit = block_of(busy_address_) * kUnitsPerBlock;
    if (fcu_error_next_) {
        fcu_error_next_ = false;
        fcu_error_ = true;
        if (operation == Busy::Erase) make_undefined(block_unit, kUnitsPerBlock);
        if (operation == Busy::Program) make_undefined(unit, 1);
        return;
    }
    switch (operation) {
        case Busy::Erase:
            if (fail_erase_) {
                fail_erase_ = false;
                fstatr0_errors_ = static_cast<std::uint8_t>(fstatr0_errors_ | fcu::kFstatr0Erserr);
                make_undefined(block_unit, kUnitsPerBlock);
            } else {
                std::fill_n(units_.begin() + block_unit, kUnitsPerBlock, Unit::Erased);
            }
            break;
        case Busy::Program:
            if (fail_program_ || units_[unit] != Unit::Erased) {
                fail_program_ = false;
                fstatr0_errors_ = static_cast<std::uint8_t>(fstatr0_errors_ | fcu::kFstatr0Prgerr);
                for (std::uint32_t i = 0; i < fcu::kProgramUnitBytes; ++i) {
                    cells_[offset + i] = static_cast<std::uint8_t>(cells_[offset + i] & program_data_[i]);
                }
                units_[unit] = Unit::Undefined;
            } else {
                std::copy(program_data_.begin(), program_data_.end(), cells_.begin() + offset);
                units_[unit] = Unit::Programmed;
            }
            break;
        case Busy::BlankCheck: {
            bool blank = true;
            if ((dflbccnt_ & fcu::kDflbccntBcsize) != 0) {
                blank = std::all_of(units_.begin() + block_unit, units_.begin() + block_unit + kUnitsPerBlock,
                                    [](Unit u) { return u == Unit::Erased; });
            } else {
                blank = units_[block_unit + (dflbccnt_ & fcu::kDflbccntBcadr) / fcu::kProgramUnitBytes] == Unit::Erased;
            }
            dflbcstat_ = blank ? 0 : fcu::kDflbcstatBcst;
            break;
        }
        case Busy::Notify:
            clock_notified_ = true;
            notified_MHz_ = pckar_;
            break;
        case Busy::None: break;
    }
}

}  // namespace rd::gen5::test
