#pragma once
// An image area of code flash in RAM, for boards that have none (sh2a-sim, sim): erase
// blocks of the sizes given, a program unit written once per erase, erase and program
// taking some polls (erase time in proportion to the block), erased cells reading as
// 0xFF as the ROM's do (blank_check is what the firmware relies on). A power cut can be
// set to fall during the n-th erase or program: that operation leaves its range
// undefined (some units erased or programmed, others noise) and the area stops
// answering until power_on(), as the real part would. Fixed memory, no heap.
#include <array>
#include <cstdint>
#include <span>

#include "rd/hal/image_flash.hpp"

namespace rd::boards {

inline constexpr std::size_t kMaxImageBlocks = 16;

// Erases and programs counted across the areas that share it (a board's two image
// areas), so a power cut can be set to fall in the n-th of all of them.
struct FlashPowerCut {
    std::uint32_t countdown = 0;  // 0: no cut armed
    std::uint32_t operations = 0;
    bool tripped = false;
};

template <std::uint32_t Capacity, std::uint32_t Unit>
class RamImageFlash : public hal::ImageFlash {
   public:
    static constexpr std::uint32_t kUnits = Capacity / Unit;
    static_assert(Capacity % Unit == 0);

    // `blocks`: sizes in order (at most kMaxImageBlocks, each a multiple of Unit, the sum
    // at most Capacity). Erase takes erase_polls_per_kib per KiB of the block (at least 1).
    RamImageFlash(std::span<const std::uint32_t> blocks, std::uint32_t erase_polls_per_kib, std::uint32_t program_polls,
                  std::uint32_t noise_seed)
        : erase_polls_per_kib_(erase_polls_per_kib), program_polls_(program_polls), noise_(noise_seed | 1u) {
        for (std::size_t i = 0; i < blocks.size() && i < kMaxImageBlocks; ++i) {
            if (blocks[i] == 0 || blocks[i] % Unit != 0 || size_ + blocks[i] > Capacity) break;
            blocks_[block_count_++] = blocks[i];
            size_ += blocks[i];
        }
        cells_.fill(0xFF);
    }
    RamImageFlash(const RamImageFlash&) = delete;
    RamImageFlash& operator=(const RamImageFlash&) = delete;

    hal::ImageFlashGeometry geometry() override { return {size_, Unit}; }

    hal::FlashBlock block_at(std::uint32_t offset) override {
        std::uint32_t at = 0;
        for (std::size_t i = 0; i < block_count_; ++i) {
            if (offset < at + blocks_[i]) return {at, blocks_[i]};
            at += blocks_[i];
        }
        return {offset, 0};
    }

    hal::FlashStatus read(std::uint32_t offset, std::span<std::uint8_t> out) override {
        if (const auto s = usable(offset, static_cast<std::uint32_t>(out.size())); s != hal::FlashStatus::Ok) return s;
        for (std::uint32_t i = 0; i < out.size(); ++i) out[i] = cells_[offset + i];
        return hal::FlashStatus::Ok;
    }

    hal::FlashStatus blank_check(std::uint32_t offset, std::uint32_t length, bool& blank) override {
        if (const auto s = usable(offset, length); s != hal::FlashStatus::Ok) return s;
        blank = true;
        for (std::uint32_t u = offset / Unit; u <= (offset + length - 1) / Unit; ++u) blank = blank && !programmed_[u];
        return hal::FlashStatus::Ok;
    }

    hal::FlashStatus start_erase(std::uint32_t block_offset) override {
        const hal::FlashBlock b = block_at(block_offset);
        if (b.bytes == 0) return hal::FlashStatus::OutOfRange;
        if (b.offset != block_offset) return hal::FlashStatus::Misaligned;
        if (const auto s = usable(b.offset, b.bytes); s != hal::FlashStatus::Ok) return s;
        ++erases_;
        const bool cut = counts_to_cut();
        for (std::uint32_t u = b.offset / Unit; u < (b.offset + b.bytes) / Unit; ++u) {
            // Cut short: some units erased, the others left in between (noise).
            if (cut && (next_noise() & 1u) != 0) {
                scramble(u);
            } else {
                erase_unit(u);
            }
        }
        changed(b.offset, b.bytes);
        busy_polls_ = cut ? 0 : erase_polls_per_kib_ * (b.bytes / 1024u) + 1u;
        result_ = hal::FlashStatus::Ok;
        return hal::FlashStatus::Ok;
    }

    hal::FlashStatus start_program(std::uint32_t offset, std::span<const std::uint8_t> data) override {
        if (data.size() != Unit || offset % Unit != 0) return hal::FlashStatus::Misaligned;
        if (const auto s = usable(offset, Unit); s != hal::FlashStatus::Ok) return s;
        ++programs_;
        const std::uint32_t u = offset / Unit;
        if (counts_to_cut()) {
            scramble(u);
        } else if (programmed_[u]) {
            scramble(u);  // programming over programmed cells: what they hold is undefined
            result_ = hal::FlashStatus::ProgramFailed;
        } else {
            for (std::uint32_t i = 0; i < Unit; ++i) cells_[offset + i] = data[i];
            programmed_[u] = true;
            result_ = hal::FlashStatus::Ok;
        }
        changed(offset, Unit);
        busy_polls_ = powered_ ? program_polls_ : 0;
        return hal::FlashStatus::Ok;
    }

    hal::FlashStatus poll() override {
        if (!powered_) return hal::FlashStatus::DeviceError;
        if (busy_polls_ == 0) return hal::FlashStatus::Ok;
        if (--busy_polls_ > 0) return hal::FlashStatus::Busy;
        return result_;
    }

    void abort() override { busy_polls_ = 0; }

    // --- the board's controls ---
    // The counter the power cut is armed in; an area has its own unless it shares one.
    void share_power_cut(FlashPowerCut& cut) { cut_ = &cut; }
    // Counting from now, the n-th erase or program is cut by a power loss (0: never).
    void cut_power_at_operation(std::uint32_t n) { cut_->countdown = n; }
    [[nodiscard]] bool power_lost() const { return !powered_; }
    void power_on() {
        powered_ = true;
        busy_polls_ = 0;
    }
    [[nodiscard]] bool busy() const { return busy_polls_ > 0; }
    [[nodiscard]] std::uint32_t erases() const { return erases_; }
    [[nodiscard]] std::uint32_t programs() const { return programs_; }
    [[nodiscard]] std::uint32_t size_bytes() const { return size_; }
    // The cells and which units hold data, to keep them elsewhere (a file).
    [[nodiscard]] std::span<const std::uint8_t> cells() const {
        return std::span<const std::uint8_t>(cells_).first(size_);
    }
    [[nodiscard]] bool unit_programmed(std::uint32_t unit) const { return programmed_[unit]; }
    void restore_unit(std::uint32_t unit, std::span<const std::uint8_t> bytes, bool programmed) {
        for (std::uint32_t i = 0; i < Unit && i < bytes.size(); ++i) cells_[unit * Unit + i] = bytes[i];
        programmed_[unit] = programmed;
    }

   protected:
    ~RamImageFlash() = default;
    // Cells in [offset, offset + length) were just changed (a file-backed area saves them).
    virtual void changed(std::uint32_t offset, std::uint32_t length) {
        (void)offset;
        (void)length;
    }

   private:
    [[nodiscard]] hal::FlashStatus usable(std::uint32_t offset, std::uint32_t length) const {
        if (!powered_) return hal::FlashStatus::DeviceError;
        if (busy_polls_ > 0) return hal::FlashStatus::Busy;
        if (length == 0 || offset > size_ || length > size_ - offset) return hal::FlashStatus::OutOfRange;
        return hal::FlashStatus::Ok;
    }
    bool counts_to_cut() {
        ++cut_->operations;
        if (cut_->countdown == 0 || --cut_->countdown > 0) return false;
        cut_->tripped = true;
        powered_ = false;
        return true;
    }
    void erase_unit(std::uint32_t u) {
        for (std::uint32_t i = 0; i < Unit; ++i) cells_[u * Unit + i] = 0xFF;
        programmed_[u] = false;
    }
    void scramble(std::uint32_t u) {
        for (std::uint32_t i = 0; i < Unit; ++i) cells_[u * Unit + i] = next_noise();
        programmed_[u] = true;
    }
    std::uint8_t next_noise() {
        noise_ = noise_ * 1664525u + 1013904223u;
        return static_cast<std::uint8_t>(noise_ >> 24);
    }

    std::array<std::uint32_t, kMaxImageBlocks> blocks_{};
    std::size_t block_count_ = 0;
    std::uint32_t size_ = 0;
    std::array<std::uint8_t, Capacity> cells_{};
    std::array<bool, kUnits> programmed_{};
    std::uint32_t erase_polls_per_kib_;
    std::uint32_t program_polls_;
    std::uint32_t busy_polls_ = 0;
    hal::FlashStatus result_ = hal::FlashStatus::Ok;
    std::uint32_t noise_;
    FlashPowerCut own_cut_{};
    FlashPowerCut* cut_ = &own_cut_;
    bool powered_ = true;
    std::uint32_t erases_ = 0;
    std::uint32_t programs_ = 0;
};

}  // namespace rd::boards
