#pragma once
// Sector flash as unkind as the real part: erased cells read as noise (only
// blank_check tells), a unit can be programmed once per erase, operations take
// several polls, and the power can be cut during any operation.
#include <cstdint>
#include <vector>

#include "rd/hal/param_flash.hpp"

namespace rd::hal::doubles {

class FakeParamFlash final : public ParamFlash {
   public:
    // What a power cut during an operation leaves behind.
    enum class CutDamage : std::uint8_t {
        NotStarted,  // the cut came before the operation changed any cell
        Undefined,   // part of the range changed: noise, not blank
        Completed,   // the operation finished, then the power went
    };

    explicit FakeParamFlash(FlashGeometry geometry = {2048, 4, 8}, std::uint32_t seed = 1)
        : geometry_(geometry),
          cells_(static_cast<std::size_t>(geometry.sector_bytes) * geometry.sector_count, 0),
          blank_(cells_.size() / geometry.program_unit, true),
          erase_counts_(geometry.sector_count, 0),
          noise_(seed | 1u) {}

    FlashGeometry geometry() override { return geometry_; }

    FlashStatus read(std::uint32_t offset, std::span<std::uint8_t> out) override {
        if (dead_) return FlashStatus::DeviceError;
        if (busy_polls_ > 0) return FlashStatus::Busy;
        if (!in_range(offset, out.size())) return FlashStatus::OutOfRange;
        for (std::size_t i = 0; i < out.size(); ++i) {
            const std::size_t cell = offset + i;
            const bool blank = blank_[cell / geometry_.program_unit];
            out[i] = !blank ? cells_[cell] : erased_fill_ >= 0 ? static_cast<std::uint8_t>(erased_fill_) : next_noise();
        }
        ++reads_;
        return FlashStatus::Ok;
    }

    FlashStatus blank_check(std::uint32_t offset, std::uint32_t length, bool& blank) override {
        if (dead_) return FlashStatus::DeviceError;
        if (busy_polls_ > 0) return FlashStatus::Busy;
        if (!in_range(offset, length)) return FlashStatus::OutOfRange;
        blank = true;
        for (std::size_t cell = offset; cell < std::size_t{offset} + length; ++cell)
            blank = blank && blank_[cell / geometry_.program_unit];
        return FlashStatus::Ok;
    }

    FlashStatus start_erase(std::uint8_t sector) override {
        if (dead_) return FlashStatus::DeviceError;
        if (busy_polls_ > 0) return FlashStatus::Busy;
        if (sector >= geometry_.sector_count) return FlashStatus::OutOfRange;
        ++erase_counts_[sector];
        const std::size_t first = std::size_t{sector} * geometry_.sector_bytes / geometry_.program_unit;
        const std::size_t units = geometry_.sector_bytes / geometry_.program_unit;
        const Cut cut = begin_operation();
        if (cut == Cut::Before) return FlashStatus::Ok;
        if (cut == Cut::Undefined) {
            // Interrupted erase: some units erased, the others noise.
            for (std::size_t u = first; u < first + units; ++u) set_unit(u, (next_noise() & 1u) != 0);
            return FlashStatus::Ok;
        }
        for (std::size_t u = first; u < first + units; ++u) set_unit(u, !fail_next_erase_);
        dead_ = cut == Cut::After;
        pending_ = fail_next_erase_ ? FlashStatus::EraseFailed : FlashStatus::Ok;
        fail_next_erase_ = false;
        busy_polls_ = erase_polls_;
        return FlashStatus::Ok;
    }

    FlashStatus start_program(std::uint32_t offset, std::span<const std::uint8_t> data) override {
        if (dead_) return FlashStatus::DeviceError;
        if (busy_polls_ > 0) return FlashStatus::Busy;
        if (data.size() != geometry_.program_unit || offset % geometry_.program_unit != 0)
            return FlashStatus::Misaligned;
        if (!in_range(offset, data.size())) return FlashStatus::OutOfRange;
        ++programs_;
        const std::size_t unit = offset / geometry_.program_unit;
        const Cut cut = begin_operation();
        if (cut == Cut::Before) return FlashStatus::Ok;
        if (cut == Cut::Undefined) {
            set_unit(unit, false);
            return FlashStatus::Ok;
        }
        dead_ = cut == Cut::After;
        pending_ = FlashStatus::Ok;
        if (!blank_[unit] || fail_next_program_) {
            pending_ = FlashStatus::ProgramFailed;
            set_unit(unit, false);
        } else {
            for (std::size_t i = 0; i < data.size(); ++i) cells_[offset + i] = data[i];
            if (corrupt_next_program_) cells_[offset] = static_cast<std::uint8_t>(cells_[offset] ^ 0x10u);
            blank_[unit] = false;
        }
        fail_next_program_ = false;
        corrupt_next_program_ = false;
        busy_polls_ = program_polls_;
        return FlashStatus::Ok;
    }

    FlashStatus poll() override {
        if (dead_) return FlashStatus::DeviceError;
        if (hung_) return FlashStatus::Busy;
        if (busy_polls_ == 0) return FlashStatus::Ok;
        if (--busy_polls_ > 0) return FlashStatus::Busy;
        const FlashStatus done = pending_;
        pending_ = FlashStatus::Ok;
        return done;
    }

    void abort() override {
        ++aborts_;
        hung_ = false;
        busy_polls_ = 0;
        pending_ = FlashStatus::Ok;
    }

    // --- test controls ---
    void set_busy_polls(std::uint32_t erase, std::uint32_t program) {
        erase_polls_ = erase;
        program_polls_ = program;
    }
    void fail_next_erase() { fail_next_erase_ = true; }
    void fail_next_program() { fail_next_program_ = true; }
    // The next program reports success but one bit came out wrong.
    void corrupt_next_program() { corrupt_next_program_ = true; }
    // The next operation never reports completion (until abort).
    void hang_next_operation() { hang_next_ = true; }
    // Counting from now, the n-th erase or program (1-based) is cut by a power loss.
    void cut_power_at_operation(std::uint32_t n, CutDamage damage) {
        cut_countdown_ = n;
        cut_damage_ = damage;
    }
    void power_off() { dead_ = true; }
    void power_on() {
        dead_ = false;
        hung_ = false;
        busy_polls_ = 0;
        pending_ = FlashStatus::Ok;
    }
    // Erased cells read as this byte instead of noise (-1: noise again).
    void set_erased_fill(int fill) { erased_fill_ = fill; }
    // Fills every cell with noise that is not blank (flash of unknown history).
    void scribble() {
        for (auto& c : cells_) c = next_noise();
        for (std::size_t u = 0; u < blank_.size(); ++u) blank_[u] = false;
    }

    [[nodiscard]] bool dead() const { return dead_; }
    [[nodiscard]] std::uint32_t erase_count(std::uint8_t sector) const { return erase_counts_[sector]; }
    [[nodiscard]] std::uint32_t programs() const { return programs_; }
    [[nodiscard]] std::uint32_t reads() const { return reads_; }
    [[nodiscard]] std::uint32_t aborts() const { return aborts_; }
    [[nodiscard]] bool unit_blank(std::uint32_t offset) const { return blank_[offset / geometry_.program_unit]; }

   private:
    [[nodiscard]] bool in_range(std::uint32_t offset, std::size_t length) const {
        return std::size_t{offset} + length <= cells_.size() && length > 0;
    }

    enum class Cut : std::uint8_t { None, Before, Undefined, After };

    // Counts the operation and says whether (and when) the power is cut during it.
    Cut begin_operation() {
        if (hang_next_) {
            hang_next_ = false;
            hung_ = true;
        }
        if (cut_countdown_ == 0 || --cut_countdown_ > 0) return Cut::None;
        hung_ = false;
        switch (cut_damage_) {
            case CutDamage::NotStarted: dead_ = true; return Cut::Before;
            case CutDamage::Undefined: dead_ = true; return Cut::Undefined;
            case CutDamage::Completed: return Cut::After;
        }
        return Cut::None;
    }

    void set_unit(std::size_t unit, bool blank) {
        blank_[unit] = blank;
        if (!blank) {
            for (std::size_t i = 0; i < geometry_.program_unit; ++i)
                cells_[unit * geometry_.program_unit + i] = next_noise();
        }
    }

    std::uint8_t next_noise() {
        noise_ = noise_ * 1664525u + 1013904223u;
        return static_cast<std::uint8_t>(noise_ >> 24);
    }

    FlashGeometry geometry_;
    std::vector<std::uint8_t> cells_;
    std::vector<bool> blank_;  // per program unit
    std::vector<std::uint32_t> erase_counts_;
    std::uint32_t noise_;
    std::uint32_t erase_polls_ = 20;
    std::uint32_t program_polls_ = 2;
    std::uint32_t busy_polls_ = 0;
    FlashStatus pending_ = FlashStatus::Ok;
    bool dead_ = false;
    bool hung_ = false;
    bool hang_next_ = false;
    bool fail_next_erase_ = false;
    bool fail_next_program_ = false;
    bool corrupt_next_program_ = false;
    int erased_fill_ = -1;
    std::uint32_t cut_countdown_ = 0;
    CutDamage cut_damage_ = CutDamage::NotStarted;
    std::uint32_t programs_ = 0;
    std::uint32_t reads_ = 0;
    std::uint32_t aborts_ = 0;
};

}  // namespace rd::hal::doubles
