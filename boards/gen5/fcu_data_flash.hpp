#pragma once
// The gen5 board's parameter flash: a few blocks of the CPU's on-chip E2 data flash,
// erased and programmed through the Flash Control Unit (FCU), as a hal::ParamFlash.
//
// A template over the bus (STYLE.md, modm's drivers over their transport): the board
// passes MmioBus (data_flash.hpp), the desktop tests an FCU model. Register map and
// commands: flash_registers.hpp (the RX62N FCU's, an ASSUMPTION for the SH7216).
//
// Erase and program only enter data flash P/E mode and issue the command; poll() reads
// FSTATR0 once and, when the FCU is ready, checks the error bits, clears the status and
// returns to read mode, so the 1 kHz loop never waits on the flash. read() and
// blank_check() are synchronous (a blank check waits for the FCU, at most
// ready_timeout_us per check: one per whole block, else one per 8-byte unit). Data flash
// is never read in P/E mode, and no FCU command is ever written outside it.
#include <concepts>
#include <cstdint>
#include <span>

#include "flash_registers.hpp"
#include "rd/hal/param_flash.hpp"

namespace rd::gen5 {

// What the driver needs from the bus: absolute 32-bit addresses; 8- and 16-bit accesses
// only (no FCU register is wider); the SH2A's big-endian order, so write16's high byte
// lands at the lower address; a block read of flash bytes; and a busy-wait.
template <class B>
concept FcuBus = requires(B& bus, std::uint32_t address, std::uint8_t byte, std::uint16_t half,
                          std::span<std::uint8_t> out, std::uint32_t us) {
    { bus.read8(address) } -> std::same_as<std::uint8_t>;
    { bus.read16(address) } -> std::same_as<std::uint16_t>;
    { bus.write8(address, byte) } -> std::same_as<void>;
    { bus.write16(address, half) } -> std::same_as<void>;
    { bus.read_bytes(address, out) } -> std::same_as<void>;
    { bus.delay_us(us) } -> std::same_as<void>;
};

struct FcuDataFlashConfig {
    std::uint8_t first_block = 0;            // data flash block of sector 0
    std::uint8_t block_count = 2;            // sectors, one data flash block each
    std::uint8_t peripheral_clock_MHz = 50;  // the FCU's clock, told to it by init() (PCKAR)
    std::uint32_t ready_timeout_us = 2000;   // synchronous commands (clock notification, blank check)
};

[[nodiscard]] constexpr bool is_valid(const FcuDataFlashConfig& config) {
    return config.block_count >= 1 && config.first_block < fcu::kBlockCount &&
           config.block_count <= fcu::kBlockCount - config.first_block && config.peripheral_clock_MHz >= 1 &&
           config.ready_timeout_us >= 1;
}

template <FcuBus Bus>
class FcuDataFlash final : public hal::ParamFlash {
   public:
    FcuDataFlash(Bus& bus, const FcuDataFlashConfig& config)
        : bus_(bus), config_(config), sector_count_(is_valid(config) ? config.block_count : 0) {}

    // Once at boot, blocking (an 8 KiB copy and one FCU command): copies the FCU firmware
    // into the FCU RAM, enables read and P/E of the parameter blocks (only those) and
    // tells the FCU its clock. Ok, DeviceError (invalid configuration, or the FCU did not answer), or
    // Busy while an operation runs. Every other call is refused with DeviceError until
    // init() has succeeded.
    [[nodiscard]] hal::FlashStatus init();
    [[nodiscard]] bool ready() const { return ready_; }

    [[nodiscard]] hal::FlashGeometry geometry() override {
        return {fcu::kBlockBytes, sector_count_, fcu::kProgramUnitBytes};
    }
    [[nodiscard]] hal::FlashStatus read(std::uint32_t offset, std::span<std::uint8_t> out) override;
    [[nodiscard]] hal::FlashStatus blank_check(std::uint32_t offset, std::uint32_t length, bool& blank) override;
    [[nodiscard]] hal::FlashStatus start_erase(std::uint8_t sector) override;
    [[nodiscard]] hal::FlashStatus start_program(std::uint32_t offset, std::span<const std::uint8_t> data) override;
    [[nodiscard]] hal::FlashStatus poll() override;
    // Resets the FCU (FRESETR) and returns to read mode; the range being erased or
    // programmed is undefined afterwards.
    void abort() override { reset_fcu(); }

   private:
    enum class Operation : std::uint8_t { None, Erase, Program };

    [[nodiscard]] std::uint32_t size_bytes() const { return std::uint32_t{sector_count_} * fcu::kBlockBytes; }
    [[nodiscard]] bool in_range(std::uint32_t offset, std::uint32_t length) const {
        return offset <= size_bytes() && length <= size_bytes() - offset;
    }
    [[nodiscard]] std::uint32_t address(std::uint32_t offset) const {
        return fcu::kDataFlashBase + std::uint32_t{config_.first_block} * fcu::kBlockBytes + offset;
    }
    // Where status clear and clock notification go: the first parameter block, one the
    // driver has enabled.
    [[nodiscard]] std::uint32_t command_address() const { return address(0); }
    [[nodiscard]] hal::FlashStatus refuse_unless_idle() const {
        if (!ready_) return hal::FlashStatus::DeviceError;
        return operation_ == Operation::None ? hal::FlashStatus::Ok : hal::FlashStatus::Busy;
    }

    [[nodiscard]] bool fentryr_reads(std::uint16_t expected);
    [[nodiscard]] bool enter_pe_mode();
    [[nodiscard]] bool leave_pe_mode();
    void clear_status(std::uint8_t fstatr0);
    [[nodiscard]] bool wait_ready(std::uint8_t& fstatr0);
    [[nodiscard]] bool finish(std::uint8_t fstatr0);
    void reset_fcu();
    void enable_blocks();

    Bus& bus_;
    FcuDataFlashConfig config_;
    std::uint8_t sector_count_;  // 0 for an invalid configuration
    bool ready_ = false;
    Operation operation_ = Operation::None;
};

// --- P/E mode and status ----------------------------------------------------------------

template <FcuBus Bus>
bool FcuDataFlash<Bus>::fentryr_reads(std::uint16_t expected) {
    for (std::uint8_t i = 0; i < fcu::kFentryrReadbacks; ++i) {
        if (bus_.read16(fcu::kFentryr) == expected) return true;  // the key byte reads as 0
    }
    return false;
}

// FENTRYR must be 0 before FENTRYD is set. The status clear on entry takes the FCU out
// of a command lock left by an earlier access error.
template <FcuBus Bus>
bool FcuDataFlash<Bus>::enter_pe_mode() {
    bus_.write16(fcu::kFentryr, fcu::kFentryrKey | fcu::kFentryrReadMode);
    if (!fentryr_reads(fcu::kFentryrReadMode)) return false;
    bus_.write16(fcu::kFentryr, fcu::kFentryrKey | fcu::kFentryrFentryd);
    if (!fentryr_reads(fcu::kFentryrFentryd)) {
        (void)leave_pe_mode();
        return false;
    }
    bus_.write8(fcu::kFwepror, fcu::kFweprorEnable);
    clear_status(bus_.read8(fcu::kFstatr0));
    const std::uint8_t fstatr0 = bus_.read8(fcu::kFstatr0);
    const bool fcu_error = (bus_.read8(fcu::kFstatr1) & fcu::kFstatr1Fcuerr) != 0;
    if ((fstatr0 & fcu::kFstatr0Frdy) == 0 || (fstatr0 & fcu::kFstatr0Errors) != 0 || fcu_error) {
        (void)leave_pe_mode();
        return false;
    }
    return true;
}

template <FcuBus Bus>
bool FcuDataFlash<Bus>::leave_pe_mode() {
    bus_.write16(fcu::kFentryr, fcu::kFentryrKey | fcu::kFentryrReadMode);
    const bool left = fentryr_reads(fcu::kFentryrReadMode);
    bus_.write8(fcu::kFwepror, fcu::kFweprorDisable);
    return left;
}

// In P/E mode only. After an illegal command the FCU takes a status clear only once the
// access error flags in FASTAT are cleared.
template <FcuBus Bus>
void FcuDataFlash<Bus>::clear_status(std::uint8_t fstatr0) {
    if ((fstatr0 & fcu::kFstatr0Ilglerr) != 0 && bus_.read8(fcu::kFastat) != fcu::kFastatLockedOnly) {
        bus_.write8(fcu::kFastat, fcu::kFastatLockedOnly);
    }
    bus_.write8(command_address(), fcu::kCmdStatusClear);
}

// Synchronous commands only: FSTATR0 until FRDY, for at most ready_timeout_us.
template <FcuBus Bus>
bool FcuDataFlash<Bus>::wait_ready(std::uint8_t& fstatr0) {
    for (std::uint32_t waited_us = 0;; ++waited_us) {
        fstatr0 = bus_.read8(fcu::kFstatr0);
        if ((fstatr0 & fcu::kFstatr0Frdy) != 0) return true;
        if (waited_us >= config_.ready_timeout_us) return false;
        bus_.delay_us(1);
    }
}

// After a command completed (FRDY = 1): clears the status and returns to read mode; an
// FCU internal error is cleared only by resetting the FCU. False: FCU error, or the FCU
// did not return to read mode.
template <FcuBus Bus>
bool FcuDataFlash<Bus>::finish(std::uint8_t fstatr0) {
    if ((bus_.read8(fcu::kFstatr1) & fcu::kFstatr1Fcuerr) != 0) {
        reset_fcu();
        return false;
    }
    clear_status(fstatr0);
    return leave_pe_mode();
}

template <FcuBus Bus>
void FcuDataFlash<Bus>::reset_fcu() {
    bus_.write16(fcu::kFresetr, fcu::kFresetrKey | fcu::kFresetrFreset);
    bus_.delay_us(fcu::kResetHold_us);
    bus_.write16(fcu::kFresetr, fcu::kFresetrKey);
    (void)leave_pe_mode();
    operation_ = Operation::None;
}

template <FcuBus Bus>
void FcuDataFlash<Bus>::enable_blocks() {
    const std::uint32_t mask = ((1u << sector_count_) - 1u) << config_.first_block;
    const auto low = static_cast<std::uint16_t>(mask & 0xFFu);
    const auto high = static_cast<std::uint16_t>((mask >> 8) & 0xFFu);
    bus_.write16(fcu::kDflre0, static_cast<std::uint16_t>(fcu::kDflre0Key | low));
    bus_.write16(fcu::kDflre1, static_cast<std::uint16_t>(fcu::kDflre1Key | high));
    bus_.write16(fcu::kDflwe0, static_cast<std::uint16_t>(fcu::kDflwe0Key | low));
    bus_.write16(fcu::kDflwe1, static_cast<std::uint16_t>(fcu::kDflwe1Key | high));
}

// --- ParamFlash -------------------------------------------------------------------------

template <FcuBus Bus>
hal::FlashStatus FcuDataFlash<Bus>::init() {
    if (sector_count_ == 0) return hal::FlashStatus::DeviceError;
    if (operation_ != Operation::None) return hal::FlashStatus::Busy;
    ready_ = false;
    bus_.write8(fcu::kFaeint, 0);  // polled, never interrupting
    bus_.write8(fcu::kFrdyie, 0);
    if (!leave_pe_mode()) return hal::FlashStatus::DeviceError;  // the FCU stopped before its RAM is written
    bus_.write16(fcu::kFcurame, fcu::kFcurameKey | fcu::kFcurameFcrme);
    for (std::uint32_t at = 0; at < fcu::kFcuRamBytes; at += 2) {
        bus_.write16(fcu::kFcuRamBase + at, bus_.read16(fcu::kFirmwareBase + at));
    }
    bus_.write16(fcu::kFcurame, fcu::kFcurameKey);
    enable_blocks();

    if (!enter_pe_mode()) return hal::FlashStatus::DeviceError;
    bus_.write16(fcu::kPckar, config_.peripheral_clock_MHz);
    const std::uint32_t at = command_address();
    bus_.write8(at, fcu::kCmdClockNotify);
    bus_.write8(at, fcu::kClockNotifyCount);
    for (std::uint8_t i = 0; i < fcu::kClockNotifyCount; ++i) bus_.write16(at, fcu::kClockNotifyWord);
    bus_.write8(at, fcu::kCmdFinal);
    std::uint8_t fstatr0 = 0;
    if (!wait_ready(fstatr0)) {
        reset_fcu();
        return hal::FlashStatus::DeviceError;
    }
    if (!finish(fstatr0) || (fstatr0 & fcu::kFstatr0Errors) != 0) return hal::FlashStatus::DeviceError;
    ready_ = true;
    return hal::FlashStatus::Ok;
}

template <FcuBus Bus>
hal::FlashStatus FcuDataFlash<Bus>::read(std::uint32_t offset, std::span<std::uint8_t> out) {
    if (!in_range(offset, static_cast<std::uint32_t>(out.size())) || out.size() > size_bytes()) {
        return hal::FlashStatus::OutOfRange;
    }
    if (const auto refused = refuse_unless_idle(); refused != hal::FlashStatus::Ok) return refused;
    if (out.empty()) return hal::FlashStatus::Ok;
    bus_.read_bytes(address(offset), out);
    // A block not enabled in DFLRE reads as garbage and flags DFLRPE.
    if ((bus_.read8(fcu::kFastat) & fcu::kFastatErrors) != 0) return hal::FlashStatus::DeviceError;
    return hal::FlashStatus::Ok;
}

// One 2 KiB check per whole block in the range, else one 8-byte check per unit, stopping
// at the first unit not blank.
template <FcuBus Bus>
hal::FlashStatus FcuDataFlash<Bus>::blank_check(std::uint32_t offset, std::uint32_t length, bool& blank) {
    if (!in_range(offset, length)) return hal::FlashStatus::OutOfRange;
    if (offset % fcu::kProgramUnitBytes != 0 || length % fcu::kProgramUnitBytes != 0) {
        return hal::FlashStatus::Misaligned;
    }
    if (const auto refused = refuse_unless_idle(); refused != hal::FlashStatus::Ok) return refused;
    if (length == 0) {
        blank = true;
        return hal::FlashStatus::Ok;
    }
    if (!enter_pe_mode()) return hal::FlashStatus::DeviceError;
    bool all_blank = true;
    std::uint8_t fstatr0 = fcu::kFstatr0Frdy;
    const std::uint32_t end = offset + length;
    for (std::uint32_t at = offset; at < end && all_blank;) {
        const std::uint32_t in_block = at % fcu::kBlockBytes;
        const bool whole_block = in_block == 0 && end - at >= fcu::kBlockBytes;
        const std::uint32_t block = address(at - in_block);
        bus_.write8(fcu::kFmodr, fcu::kFmodrFrdmd);
        bus_.write16(fcu::kDflbccnt,
                     whole_block ? fcu::kDflbccntBcsize : static_cast<std::uint16_t>(in_block & fcu::kDflbccntBcadr));
        bus_.write8(block, fcu::kCmdBlankCheck);
        bus_.write8(block, fcu::kCmdFinal);
        if (!wait_ready(fstatr0)) {
            reset_fcu();
            bus_.write8(fcu::kFmodr, 0);
            return hal::FlashStatus::DeviceError;
        }
        bus_.write8(fcu::kFmodr, 0);
        if ((fstatr0 & fcu::kFstatr0Errors) != 0) break;
        all_blank = (bus_.read16(fcu::kDflbcstat) & fcu::kDflbcstatBcst) == 0;
        at += whole_block ? fcu::kBlockBytes : fcu::kProgramUnitBytes;
    }
    if (!finish(fstatr0) || (fstatr0 & fcu::kFstatr0Errors) != 0) return hal::FlashStatus::DeviceError;
    blank = all_blank;
    return hal::FlashStatus::Ok;
}

template <FcuBus Bus>
hal::FlashStatus FcuDataFlash<Bus>::start_erase(std::uint8_t sector) {
    if (sector >= sector_count_) return hal::FlashStatus::OutOfRange;
    if (const auto refused = refuse_unless_idle(); refused != hal::FlashStatus::Ok) return refused;
    if (!enter_pe_mode()) return hal::FlashStatus::DeviceError;
    const std::uint32_t block = address(std::uint32_t{sector} * fcu::kBlockBytes);
    bus_.write8(block, fcu::kCmdErase);
    bus_.write8(block, fcu::kCmdFinal);
    operation_ = Operation::Erase;
    return hal::FlashStatus::Ok;
}

// All of the command's writes go to the unit's own address: the FCU programs at the
// first data word's address.
template <FcuBus Bus>
hal::FlashStatus FcuDataFlash<Bus>::start_program(std::uint32_t offset, std::span<const std::uint8_t> data) {
    if (!in_range(offset, static_cast<std::uint32_t>(data.size())) || data.size() > size_bytes()) {
        return hal::FlashStatus::OutOfRange;
    }
    if (data.size() != fcu::kProgramUnitBytes || offset % fcu::kProgramUnitBytes != 0) {
        return hal::FlashStatus::Misaligned;
    }
    if (const auto refused = refuse_unless_idle(); refused != hal::FlashStatus::Ok) return refused;
    if (!enter_pe_mode()) return hal::FlashStatus::DeviceError;
    const std::uint32_t unit = address(offset);
    bus_.write8(unit, fcu::kCmdProgram);
    bus_.write8(unit, fcu::kProgramWords);
    for (std::size_t i = 0; i < data.size(); i += 2) {
        bus_.write16(unit, static_cast<std::uint16_t>((data[i] << 8) | data[i + 1]));  // big-endian
    }
    bus_.write8(unit, fcu::kCmdFinal);
    operation_ = Operation::Program;
    return hal::FlashStatus::Ok;
}

template <FcuBus Bus>
hal::FlashStatus FcuDataFlash<Bus>::poll() {
    if (operation_ == Operation::None) return hal::FlashStatus::Ok;
    const std::uint8_t fstatr0 = bus_.read8(fcu::kFstatr0);
    if ((fstatr0 & fcu::kFstatr0Frdy) == 0) return hal::FlashStatus::Busy;
    const Operation done = operation_;
    operation_ = Operation::None;
    if (!finish(fstatr0)) return hal::FlashStatus::DeviceError;
    if ((fstatr0 & fcu::kFstatr0Ilglerr) != 0) return hal::FlashStatus::DeviceError;
    if (done == Operation::Erase && (fstatr0 & fcu::kFstatr0Erserr) != 0) return hal::FlashStatus::EraseFailed;
    if (done == Operation::Program && (fstatr0 & fcu::kFstatr0Prgerr) != 0) return hal::FlashStatus::ProgramFailed;
    if ((fstatr0 & fcu::kFstatr0Errors) != 0) return hal::FlashStatus::DeviceError;  // not this operation's
    return hal::FlashStatus::Ok;
}

}  // namespace rd::gen5
