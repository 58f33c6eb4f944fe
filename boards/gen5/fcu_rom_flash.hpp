#pragma once
// One image area of the gen5 board's on-chip ROM (code flash), erased and programmed
// through the Flash Control Unit, as a hal::ImageFlash (the bootloader's running and
// update areas, the firmware's update area).
//
// The ROM cannot be read while the FCU is in ROM P/E mode, and the firmware runs from
// the ROM: so every P/E sequence (enter the mode, the command, the wait for FRDY, the
// status, back to read mode) is one function, erase() or program(), with everything it
// needs inlined into it, that the linker script places in RAM (.ramfunc, copied there
// at start-up; GCC ignores section attributes on templates, so gen5.ld.in names them)
// and the image-budget test checks calls nothing; it finishes before
// start_erase/start_program return, and poll() then reports the result. The wait feeds the watchdog (bus.keep_alive(),
// an FPGA register write inlined into the RAM code): a 128 KiB block erase takes longer than the watchdog's period. No
// interrupt runs meanwhile (the board polls its tick).
//
// The area's origin, length and erase blocks are fixed at construction; anything
// outside it is OutOfRange, so a firmware holding only the update area cannot reach the
// bootloader or the running image. The FCU must have been set up (its firmware copied
// and the clock notified) by the data flash driver's init() first (FcuDataFlash).
#include <algorithm>
#include <array>
#include <concepts>
#include <cstdint>
#include <span>
#include <utility>

#include "fcu_data_flash.hpp"
#include "rd/hal/image_flash.hpp"

namespace rd::gen5 {

template <class B>
concept FcuRomBus = FcuBus<B> && requires(B& bus) {
    { bus.keep_alive() } -> std::same_as<void>;
};

inline constexpr std::size_t kMaxRomBlocks = 8;

struct RomArea {
    std::uint32_t origin = 0;                           // ROM address of the area's first byte
    std::array<std::uint32_t, kMaxRomBlocks> blocks{};  // erase block sizes in order; 0 ends the list
    std::uint32_t ready_timeout_us = 4'000'000;         // one erase or program
};

[[nodiscard]] constexpr std::uint32_t area_bytes(const RomArea& a) {
    std::uint32_t n = 0;
    for (const auto b : a.blocks) n += b;
    return n;
}

template <FcuRomBus Bus>
class FcuRomFlash final : public hal::ImageFlash {
   public:
    FcuRomFlash(Bus& bus, const RomArea& area) : bus_(bus), area_(area), size_(area_bytes(area)) {}

    [[nodiscard]] hal::ImageFlashGeometry geometry() override { return {size_, fcu::kRomProgramUnitBytes}; }
    [[nodiscard]] hal::FlashBlock block_at(std::uint32_t offset) override {
        std::uint32_t at = 0;
        for (const auto b : area_.blocks) {
            if (b == 0) break;
            if (offset < at + b) return {at, b};
            at += b;
        }
        return {offset, 0};
    }

    [[nodiscard]] hal::FlashStatus read(std::uint32_t offset, std::span<std::uint8_t> out) override {
        if (!in_range(offset, static_cast<std::uint32_t>(out.size()))) return hal::FlashStatus::OutOfRange;
        if (bus_.read16(fcu::kFentryr) != fcu::kFentryrReadMode) return hal::FlashStatus::Busy;  // the data flash's P/E
        bus_.read_bytes(area_.origin + offset, out);
        return hal::FlashStatus::Ok;
    }

    // The ROM reads 0xFF where erased (its blank check command is the data flash's only).
    [[nodiscard]] hal::FlashStatus blank_check(std::uint32_t offset, std::uint32_t length, bool& blank) override {
        if (!in_range(offset, length)) return hal::FlashStatus::OutOfRange;
        std::array<std::uint8_t, 64> piece{};
        blank = true;
        for (std::uint32_t at = 0; at < length && blank; at += piece.size()) {
            const auto n = std::min<std::uint32_t>(static_cast<std::uint32_t>(piece.size()), length - at);
            if (const auto s = read(offset + at, std::span(piece).first(n)); s != hal::FlashStatus::Ok) return s;
            for (std::uint32_t i = 0; i < n; ++i) blank = blank && piece[i] == 0xFF;
        }
        return hal::FlashStatus::Ok;
    }

    [[nodiscard]] hal::FlashStatus start_erase(std::uint32_t block_offset) override {
        const hal::FlashBlock b = block_at(block_offset);
        if (b.bytes == 0) return hal::FlashStatus::OutOfRange;
        if (b.offset != block_offset) return hal::FlashStatus::Misaligned;
        result_ = erase(area_.origin + b.offset);
        return result_ == hal::FlashStatus::Busy ? hal::FlashStatus::Busy : hal::FlashStatus::Ok;
    }

    [[nodiscard]] hal::FlashStatus start_program(std::uint32_t offset, std::span<const std::uint8_t> data) override {
        if (!in_range(offset, static_cast<std::uint32_t>(data.size()))) return hal::FlashStatus::OutOfRange;
        if (data.size() != fcu::kRomProgramUnitBytes || offset % fcu::kRomProgramUnitBytes != 0)
            return hal::FlashStatus::Misaligned;
        std::array<std::uint16_t, fcu::kRomProgramWords> words{};
        for (std::size_t i = 0; i < words.size(); ++i)
            words[i] = static_cast<std::uint16_t>((data[2 * i] << 8) | data[2 * i + 1]);  // big-endian
        result_ = program(area_.origin + offset, words);
        return result_ == hal::FlashStatus::Busy ? hal::FlashStatus::Busy : hal::FlashStatus::Ok;
    }

    // The operation ended inside start_*: its result, once.
    [[nodiscard]] hal::FlashStatus poll() override { return std::exchange(result_, hal::FlashStatus::Ok); }
    void abort() override { result_ = hal::FlashStatus::Ok; }

   private:
    [[nodiscard]] bool in_range(std::uint32_t offset, std::uint32_t length) const {
        return length > 0 && offset <= size_ && length <= size_ - offset;
    }

    // In RAM (gen5.ld.in): erase() and program(), each a leaf with the rest inlined.
    [[gnu::noinline]] hal::FlashStatus erase(std::uint32_t address);
    [[gnu::noinline]] hal::FlashStatus program(std::uint32_t address,
                                               const std::array<std::uint16_t, fcu::kRomProgramWords>& words);
    [[gnu::always_inline]] inline bool enter_rom_pe();
    [[gnu::always_inline]] inline hal::FlashStatus wait_and_leave(hal::FlashStatus failed_as);

    Bus& bus_;
    RomArea area_;
    std::uint32_t size_;
    hal::FlashStatus result_ = hal::FlashStatus::Ok;
};

// FENTRYR from read mode to ROM P/E, then P/E allowed (FWEPROR) and a status clear.
// Refused (false) if the FCU is in another mode (the data flash's P/E: busy).
template <FcuRomBus Bus>
bool FcuRomFlash<Bus>::enter_rom_pe() {
    if (bus_.read16(fcu::kFentryr) != fcu::kFentryrReadMode) return false;
    bus_.write16(fcu::kFentryr, fcu::kFentryrKey | fcu::kFentryrFentry0);
    std::uint8_t tries = 0;
    while (bus_.read16(fcu::kFentryr) != fcu::kFentryrFentry0) {
        if (++tries == fcu::kFentryrReadbacks) {
            bus_.write16(fcu::kFentryr, fcu::kFentryrKey | fcu::kFentryrReadMode);
            return false;
        }
    }
    bus_.write8(fcu::kFwepror, fcu::kFweprorEnable);
    bus_.write8(area_.origin, fcu::kCmdStatusClear);
    return true;
}

// FRDY, feeding the watchdog, for at most ready_timeout_us; then the status, and back to
// read mode (FCU reset if it hangs), all before any instruction is fetched from ROM again.
template <FcuRomBus Bus>
hal::FlashStatus FcuRomFlash<Bus>::wait_and_leave(hal::FlashStatus failed_as) {
    std::uint8_t fstatr0 = 0;
    bool ready = false;
    for (std::uint32_t waited_us = 0; waited_us <= area_.ready_timeout_us; ++waited_us) {
        fstatr0 = bus_.read8(fcu::kFstatr0);
        if ((fstatr0 & fcu::kFstatr0Frdy) != 0) {
            ready = true;
            break;
        }
        bus_.keep_alive();
        bus_.delay_us(1);
    }
    if (!ready || (bus_.read8(fcu::kFstatr1) & fcu::kFstatr1Fcuerr) != 0) {
        bus_.write16(fcu::kFresetr, fcu::kFresetrKey | fcu::kFresetrFreset);
        bus_.delay_us(fcu::kResetHold_us);
        bus_.write16(fcu::kFresetr, fcu::kFresetrKey);
    } else {
        bus_.write8(area_.origin, fcu::kCmdStatusClear);
    }
    bus_.write16(fcu::kFentryr, fcu::kFentryrKey | fcu::kFentryrReadMode);
    for (std::uint8_t i = 0; i < fcu::kFentryrReadbacks && bus_.read16(fcu::kFentryr) != fcu::kFentryrReadMode; ++i) {}
    bus_.write8(fcu::kFwepror, fcu::kFweprorDisable);
    if (!ready) return hal::FlashStatus::DeviceError;
    if ((fstatr0 & (fcu::kFstatr0Ilglerr)) != 0) return hal::FlashStatus::DeviceError;
    if ((fstatr0 & fcu::kFstatr0Errors) != 0) return failed_as;
    return hal::FlashStatus::Ok;
}

template <FcuRomBus Bus>
hal::FlashStatus FcuRomFlash<Bus>::erase(std::uint32_t address) {
    if (!enter_rom_pe()) return hal::FlashStatus::Busy;
    bus_.write8(address, fcu::kCmdErase);
    bus_.write8(address, fcu::kCmdFinal);
    return wait_and_leave(hal::FlashStatus::EraseFailed);
}

template <FcuRomBus Bus>
hal::FlashStatus FcuRomFlash<Bus>::program(std::uint32_t address,
                                           const std::array<std::uint16_t, fcu::kRomProgramWords>& words) {
    if (!enter_rom_pe()) return hal::FlashStatus::Busy;
    bus_.write8(address, fcu::kCmdProgram);
    bus_.write8(address, fcu::kRomProgramWords);
    for (const std::uint16_t w : words) bus_.write16(address, w);
    bus_.write8(address, fcu::kCmdFinal);
    return wait_and_leave(hal::FlashStatus::ProgramFailed);
}

}  // namespace rd::gen5
