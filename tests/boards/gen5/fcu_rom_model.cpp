#include "fcu_rom_model.hpp"

#include <cstdio>

namespace rd::gen5::test {

std::uint32_t FcuRomModel::block_start(std::uint32_t a) {
    if (a < 0x10000) return a & ~0x1FFFu;  // 8 KiB blocks
    if (a < 0x20000) return 0x10000;       // one 64 KiB block
    return a & ~0x1FFFFu;                  // 128 KiB blocks
}

void FcuRomModel::violation(const std::string& what, std::uint32_t address) {
    char at[16];
    std::snprintf(at, sizeof at, " at %06X", static_cast<unsigned>(address));
    violations_.push_back(what + at);
}

void FcuRomModel::illegal(const std::string& why, std::uint32_t address) {
    violation("illegal: " + why, address);
    fstatr0_errors_ |= fcu::kFstatr0Ilglerr;
    locked_ = true;
    seq_ = Seq::Idle;
}

std::uint8_t FcuRomModel::read8(std::uint32_t address) {
    if (address == fcu::kFstatr0) {
        if (busy_ && !stuck_ && busy_reads_ > 0 && --busy_reads_ == 0) finish();
        return static_cast<std::uint8_t>((busy_ ? 0 : fcu::kFstatr0Frdy) | fstatr0_errors_);
    }
    if (address == fcu::kFstatr1) return 0;
    if (in_rom(address)) {
        if (fentryr_ != fcu::kFentryrReadMode) violation("ROM read in P/E mode", address);
        return cells_[address];
    }
    violation("read of an unknown register", address);
    return 0;
}

std::uint16_t FcuRomModel::read16(std::uint32_t address) {
    if (address == fcu::kFentryr) return fentryr_;
    if (in_rom(address)) {
        if (fentryr_ != fcu::kFentryrReadMode) violation("ROM read in P/E mode", address);
        return static_cast<std::uint16_t>(cells_[address] << 8 | cells_[address + 1]);
    }
    violation("16-bit read of an unknown register", address);
    return 0;
}

void FcuRomModel::read_bytes(std::uint32_t address, std::span<std::uint8_t> out) {
    if (!in_rom(address) || out.size() > kRomBytes - address) {
        violation("block read outside the ROM", address);
        return;
    }
    if (fentryr_ != fcu::kFentryrReadMode) violation("ROM read in P/E mode", address);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = cells_[address + i];
}

void FcuRomModel::write8(std::uint32_t address, std::uint8_t value) {
    ++writes_;
    if (address == fcu::kFwepror) {
        fwepror_ = value;
        return;
    }
    if (in_rom(address)) return command(address, value, false);
    violation("write of an unknown register", address);
}

void FcuRomModel::write16(std::uint32_t address, std::uint16_t value) {
    ++writes_;
    if (address == fcu::kFentryr) {
        if ((value & fcu::kKeyMask) != fcu::kFentryrKey) return;  // ignored without its key
        const auto mode = static_cast<std::uint16_t>(value & ~fcu::kKeyMask);
        if (mode != fcu::kFentryrReadMode && fentryr_ != fcu::kFentryrReadMode)
            violation("FENTRYR changed between P/E modes", address);
        if (busy_ && mode == fcu::kFentryrReadMode) violation("left P/E mode while busy", address);
        fentryr_ = mode;
        return;
    }
    if (address == fcu::kFresetr) {
        if ((value & fcu::kKeyMask) != fcu::kFresetrKey) return;
        if ((value & fcu::kFresetrFreset) != 0) {
            in_reset_ = true;
            busy_ = false;
            stuck_ = false;
            seq_ = Seq::Idle;
            locked_ = false;
            fstatr0_errors_ = 0;
        } else {
            in_reset_ = false;
        }
        return;
    }
    if (in_rom(address)) return command(address, value, true);
    violation("16-bit write of an unknown register", address);
}

void FcuRomModel::command(std::uint32_t address, std::uint16_t value, bool word) {
    if (fentryr_ != fcu::kFentryrFentry0) return violation("ROM written outside ROM P/E mode", address);
    if (busy_) return illegal("command while busy", address);
    const auto byte = static_cast<std::uint8_t>(value);
    if (!word && byte == fcu::kCmdStatusClear && seq_ == Seq::Idle) {
        fstatr0_errors_ = 0;
        locked_ = false;
        return;
    }
    if (locked_) return illegal("command while locked", address);
    switch (seq_) {
        case Seq::Idle:
            if (word) return illegal("data word without a program command", address);
            if (fwepror_ != fcu::kFweprorEnable) return illegal("P/E without FWEPROR", address);
            if (byte == fcu::kCmdErase) {
                seq_ = Seq::EraseArmed;
                seq_address_ = address;
            } else if (byte == fcu::kCmdProgram) {
                seq_ = Seq::ProgramCount;
                seq_address_ = address;
            } else {
                illegal("unknown command", address);
            }
            return;
        case Seq::EraseArmed:
            if (word || byte != fcu::kCmdFinal || address != seq_address_)
                return illegal("erase not confirmed", address);
            if (block_start(address) != address) return illegal("erase not at a block's start", address);
            busy_ = true;
            busy_erase_ = true;
            busy_address_ = address;
            busy_reads_ = erase_reads;
            seq_ = Seq::Idle;
            ++erases_;
            return;
        case Seq::ProgramCount:
            if (word || byte != fcu::kRomProgramWords) return illegal("program count not 0x80", address);
            seq_ = Seq::ProgramData;
            words_ = 0;
            return;
        case Seq::ProgramData:
            if (!word) return illegal("program data as a byte", address);
            if (address % kUnit != 0) return illegal("program not at a unit", address);
            data_[2 * words_] = static_cast<std::uint8_t>(value >> 8);
            data_[2 * words_ + 1] = static_cast<std::uint8_t>(value);
            if (++words_ == fcu::kRomProgramWords) seq_ = Seq::ProgramFinal;
            return;
        case Seq::ProgramFinal:
            if (word || byte != fcu::kCmdFinal) return illegal("program not confirmed", address);
            busy_ = true;
            busy_erase_ = false;
            busy_address_ = seq_address_;
            busy_reads_ = program_reads;
            seq_ = Seq::Idle;
            ++programs_;
            return;
    }
}

void FcuRomModel::finish() {
    busy_ = false;
    if (busy_erase_) {
        if (fail_erase_) {
            fail_erase_ = false;
            fstatr0_errors_ |= fcu::kFstatr0Erserr;
            return;
        }
        const std::uint32_t size = busy_address_ < 0x10000 ? 0x2000 : busy_address_ < 0x20000 ? 0x10000 : 0x20000;
        for (std::uint32_t i = 0; i < size; ++i) cells_[busy_address_ + i] = 0xFF;
        for (std::uint32_t u = busy_address_ / kUnit; u < (busy_address_ + size) / kUnit; ++u) programmed_[u] = false;
        return;
    }
    const std::uint32_t u = busy_address_ / kUnit;
    if (programmed_[u]) {
        fstatr0_errors_ |= fcu::kFstatr0Prgerr;
        return;
    }
    for (std::uint32_t i = 0; i < kUnit; ++i) cells_[busy_address_ + i] = data_[i];
    programmed_[u] = true;
}

}  // namespace rd::gen5::test
