#pragma once
// An image area of code flash as unkind as the real part (see fake_param_flash.hpp for
// the parameter flash): blocks of the sizes given, a unit programmed once per erase,
// erased cells reading as noise, operations taking several polls, and a power cut
// during any operation (the range it touched left undefined).
#include <cstdint>
#include <vector>

#include "rd/hal/image_flash.hpp"
#include "rd/hal/system_reset.hpp"

namespace rd::hal::doubles {

class FakeImageFlash final : public ImageFlash {
   public:
    enum class CutDamage : std::uint8_t { NotStarted, Undefined, Completed };

    FakeImageFlash(std::vector<std::uint32_t> block_sizes, std::uint32_t program_unit, std::uint32_t seed = 7)
        : blocks_(std::move(block_sizes)), unit_(program_unit), noise_(seed | 1u) {
        std::uint32_t size = 0;
        for (const auto b : blocks_) size += b;
        cells_.assign(size, 0);
        blank_.assign(size / unit_, true);
    }

    ImageFlashGeometry geometry() override { return {static_cast<std::uint32_t>(cells_.size()), unit_}; }

    FlashBlock block_at(std::uint32_t offset) override {
        std::uint32_t at = 0;
        for (const auto b : blocks_) {
            if (offset < at + b) return {at, b};
            at += b;
        }
        return {offset, 0};
    }

    FlashStatus read(std::uint32_t offset, std::span<std::uint8_t> out) override {
        if (dead_) return FlashStatus::DeviceError;
        if (busy_polls_ > 0) return FlashStatus::Busy;
        if (!in_range(offset, out.size())) return FlashStatus::OutOfRange;
        for (std::size_t i = 0; i < out.size(); ++i) {
            const std::size_t cell = offset + i;
            out[i] = blank_[cell / unit_] ? next_noise() : cells_[cell];
        }
        return FlashStatus::Ok;
    }

    FlashStatus blank_check(std::uint32_t offset, std::uint32_t length, bool& blank) override {
        if (dead_) return FlashStatus::DeviceError;
        if (busy_polls_ > 0) return FlashStatus::Busy;
        if (!in_range(offset, length)) return FlashStatus::OutOfRange;
        blank = true;
        for (std::size_t cell = offset; cell < std::size_t{offset} + length; ++cell)
            blank = blank && blank_[cell / unit_];
        return FlashStatus::Ok;
    }

    FlashStatus start_erase(std::uint32_t block_offset) override {
        if (dead_) return FlashStatus::DeviceError;
        if (busy_polls_ > 0 || refuse_starts()) return FlashStatus::Busy;
        const FlashBlock b = block_at(block_offset);
        if (b.bytes == 0) return FlashStatus::OutOfRange;
        if (b.offset != block_offset) return FlashStatus::Misaligned;
        ++erases_;
        const Cut cut = begin_operation();
        if (cut == Cut::Before) return FlashStatus::Ok;
        for (std::uint32_t u = b.offset / unit_; u < (b.offset + b.bytes) / unit_; ++u)
            set_unit(u, cut == Cut::Undefined ? (next_noise() & 1u) != 0 : true);
        if (cut == Cut::Undefined) return FlashStatus::Ok;
        dead_ = cut == Cut::After;
        busy_polls_ = erase_polls_;
        return FlashStatus::Ok;
    }

    FlashStatus start_program(std::uint32_t offset, std::span<const std::uint8_t> data) override {
        if (dead_) return FlashStatus::DeviceError;
        if (busy_polls_ > 0 || refuse_starts()) return FlashStatus::Busy;
        if (data.size() != unit_ || offset % unit_ != 0) return FlashStatus::Misaligned;
        if (!in_range(offset, data.size())) return FlashStatus::OutOfRange;
        ++programs_;
        const Cut cut = begin_operation();
        if (cut == Cut::Before) return FlashStatus::Ok;
        const std::size_t unit = offset / unit_;
        if (cut == Cut::Undefined) {
            set_unit(unit, false);
            return FlashStatus::Ok;
        }
        dead_ = cut == Cut::After;
        pending_ = FlashStatus::Ok;
        if (!blank_[unit]) {
            pending_ = FlashStatus::ProgramFailed;
            set_unit(unit, false);
        } else {
            for (std::size_t i = 0; i < data.size(); ++i) cells_[offset + i] = data[i];
            if (corrupt_next_program_) cells_[offset + unit_ / 2] ^= 0x01u;
            blank_[unit] = false;
        }
        corrupt_next_program_ = false;
        busy_polls_ = program_polls_;
        return FlashStatus::Ok;
    }

    FlashStatus poll() override {
        if (dead_) return FlashStatus::DeviceError;
        if (busy_polls_ == 0) return FlashStatus::Ok;
        if (--busy_polls_ > 0) return FlashStatus::Busy;
        const FlashStatus done = pending_;
        pending_ = FlashStatus::Ok;
        return done;
    }

    void abort() override {
        busy_polls_ = 0;
        pending_ = FlashStatus::Ok;
    }

    // --- test controls ---
    void set_busy_polls(std::uint32_t erase, std::uint32_t program) {
        erase_polls_ = erase;
        program_polls_ = program;
    }
    // Counting from now, the n-th erase or program (1-based) is cut by a power loss.
    void cut_power_at_operation(std::uint32_t n, CutDamage damage) {
        cut_countdown_ = n;
        cut_damage_ = damage;
    }
    // The next n erases or programs are refused as Busy (the part is another driver's).
    void refuse_next_starts(std::uint32_t n) { refusals_ = n; }
    // The next program reports success but one bit came out wrong.
    void corrupt_next_program() { corrupt_next_program_ = true; }
    void power_on() {
        dead_ = false;
        busy_polls_ = 0;
        pending_ = FlashStatus::Ok;
    }
    [[nodiscard]] bool dead() const { return dead_; }
    [[nodiscard]] std::uint32_t erases() const { return erases_; }
    [[nodiscard]] std::uint32_t programs() const { return programs_; }
    [[nodiscard]] std::uint32_t operations() const { return erases_ + programs_; }
    // Whole area as programmed (erased units as 0xFF), for checks.
    [[nodiscard]] std::vector<std::uint8_t> contents() const {
        std::vector<std::uint8_t> out = cells_;
        for (std::size_t u = 0; u < blank_.size(); ++u)
            if (blank_[u])
                for (std::size_t i = 0; i < unit_; ++i) out[u * unit_ + i] = 0xFF;
        return out;
    }

   private:
    enum class Cut : std::uint8_t { None, Before, Undefined, After };

    bool refuse_starts() {
        if (refusals_ == 0) return false;
        --refusals_;
        return true;
    }

    [[nodiscard]] bool in_range(std::uint32_t offset, std::size_t length) const {
        return length > 0 && std::size_t{offset} + length <= cells_.size();
    }
    Cut begin_operation() {
        if (cut_countdown_ == 0 || --cut_countdown_ > 0) return Cut::None;
        switch (cut_damage_) {
            case CutDamage::NotStarted: dead_ = true; return Cut::Before;
            case CutDamage::Undefined: dead_ = true; return Cut::Undefined;
            case CutDamage::Completed: return Cut::After;
        }
        return Cut::None;
    }
    void set_unit(std::size_t unit, bool blank) {
        blank_[unit] = blank;
        if (!blank)
            for (std::size_t i = 0; i < unit_; ++i) cells_[unit * unit_ + i] = next_noise();
    }
    std::uint8_t next_noise() {
        noise_ = noise_ * 1664525u + 1013904223u;
        return static_cast<std::uint8_t>(noise_ >> 24);
    }

    std::vector<std::uint32_t> blocks_;
    std::uint32_t unit_;
    std::vector<std::uint8_t> cells_;
    std::vector<bool> blank_;
    std::uint32_t noise_;
    std::uint32_t erase_polls_ = 10;
    std::uint32_t program_polls_ = 2;
    std::uint32_t busy_polls_ = 0;
    FlashStatus pending_ = FlashStatus::Ok;
    bool dead_ = false;
    bool corrupt_next_program_ = false;
    std::uint32_t cut_countdown_ = 0;
    CutDamage cut_damage_ = CutDamage::NotStarted;
    std::uint32_t erases_ = 0;
    std::uint32_t programs_ = 0;
    std::uint32_t refusals_ = 0;
};

class FakeSystemReset final : public SystemReset {
   public:
    void restart() override { ++restarts; }
    std::uint32_t restarts = 0;
};

}  // namespace rd::hal::doubles
