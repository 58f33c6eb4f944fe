// The parameter journal over flash of any history: the input is the flash (which
// units are erased, and what every cell reads as, erased or not; one byte says which
// slots get a correct magic and CRC, so the fuzzer reaches records that check). Loading never
// crashes and returns a payload within bounds; and from any such flash a store
// followed by a restart loads exactly what was stored (or the journal says why not).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <utility>
#include <vector>

#include "params/param_journal.hpp"
#include "rd/codec/crc16.hpp"

namespace {

constexpr rd::hal::FlashGeometry kGeometry{256, 2, 8};  // 4 slots of 56 bytes per sector
constexpr std::uint32_t kBytes = 512;
constexpr std::uint32_t kUnits = kBytes / 8;
constexpr std::uint32_t kMaxPayload = 40;
constexpr std::uint32_t kSlotBytes = 56;
constexpr std::uint32_t kCellsAt = 9;  // 8 bytes of erased-unit bitmap, 1 of CRC fix-ups

// Flash with the part's rules and instant operations.
class InputFlash final : public rd::hal::ParamFlash {
   public:
    InputFlash(const std::uint8_t* data, std::size_t size) {
        for (std::uint32_t u = 0; u < kUnits; ++u) erased_[u] = u / 8 < size && ((data[u / 8] >> (u % 8)) & 1u) != 0;
        for (std::uint32_t i = 0; i < kBytes; ++i) cells_[i] = kCellsAt + i < size ? data[kCellsAt + i] : 0;
        const std::uint8_t fix = size > 8 ? data[8] : 0;
        for (std::uint32_t slot = 0; slot < 8; ++slot) {
            if (((fix >> slot) & 1u) == 0) continue;
            const std::uint32_t at = (slot / 4) * kGeometry.sector_bytes + (slot % 4) * kSlotBytes;
            const std::uint32_t length = cells_[at + 7] % (kMaxPayload + 1);
            cells_[at] = 0x50;  // "PJ"
            cells_[at + 1] = 0x4A;
            cells_[at + 6] = 0;
            cells_[at + 7] = static_cast<std::uint8_t>(length);
            const auto crc =
                rd::codec::crc16_ccitt_false(std::span<const std::uint8_t>(cells_).subspan(at, 8 + length));
            cells_[at + 8 + length] = static_cast<std::uint8_t>(crc >> 8);
            cells_[at + 9 + length] = static_cast<std::uint8_t>(crc);
        }
    }
    rd::hal::FlashGeometry geometry() override { return kGeometry; }
    rd::hal::FlashStatus read(std::uint32_t offset, std::span<std::uint8_t> out) override {
        if (!in_range(offset, out.size())) return rd::hal::FlashStatus::OutOfRange;
        std::copy_n(cells_.begin() + offset, out.size(), out.begin());
        return rd::hal::FlashStatus::Ok;
    }
    rd::hal::FlashStatus blank_check(std::uint32_t offset, std::uint32_t length, bool& blank) override {
        if (!in_range(offset, length)) return rd::hal::FlashStatus::OutOfRange;
        blank = true;
        for (std::uint32_t c = offset; c < offset + length; ++c) blank = blank && erased_[c / 8];
        return rd::hal::FlashStatus::Ok;
    }
    rd::hal::FlashStatus start_erase(std::uint8_t sector) override {
        if (sector >= kGeometry.sector_count) return rd::hal::FlashStatus::OutOfRange;
        for (std::uint32_t u = sector * 32u; u < sector * 32u + 32u; ++u) erased_[u] = true;
        return rd::hal::FlashStatus::Ok;
    }
    rd::hal::FlashStatus start_program(std::uint32_t offset, std::span<const std::uint8_t> data) override {
        if (data.size() != 8 || offset % 8 != 0) return rd::hal::FlashStatus::Misaligned;
        if (!in_range(offset, 8)) return rd::hal::FlashStatus::OutOfRange;
        result_ = erased_[offset / 8] ? rd::hal::FlashStatus::Ok : rd::hal::FlashStatus::ProgramFailed;
        if (erased_[offset / 8]) std::copy(data.begin(), data.end(), cells_.begin() + offset);
        erased_[offset / 8] = false;
        return rd::hal::FlashStatus::Ok;
    }
    rd::hal::FlashStatus poll() override { return std::exchange(result_, rd::hal::FlashStatus::Ok); }
    void abort() override {}

   private:
    static bool in_range(std::uint32_t offset, std::size_t length) {
        return length > 0 && offset <= kBytes && length <= kBytes - offset;
    }
    std::array<std::uint8_t, kBytes> cells_{};
    std::array<bool, kUnits> erased_{};
    rd::hal::FlashStatus result_ = rd::hal::FlashStatus::Ok;
};

rd::fw::JournalLoad load(std::vector<std::uint8_t>& out, rd::fw::ParamJournal& journal) {
    rd::fw::JournalConfig config{};
    config.max_payload_bytes = kMaxPayload;
    if (!journal.configure(config)) std::abort();
    out.assign(kMaxPayload, 0);
    std::size_t size = 0;
    const auto result = journal.load(out, size);
    if (size > kMaxPayload || (result == rd::fw::JournalLoad::Ok) != (size > 0)) std::abort();
    out.resize(size);
    return result;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    InputFlash flash(data, size);
    std::vector<std::uint8_t> out;
    rd::fw::ParamJournal journal(flash);
    const auto first = load(out, journal);
    if (first != rd::fw::JournalLoad::Ok && first != rd::fw::JournalLoad::Empty) std::abort();

    std::vector<std::uint8_t> stored(1 + (size % kMaxPayload));
    for (std::size_t i = 0; i < stored.size(); ++i) stored[i] = static_cast<std::uint8_t>(size + i * 29u);
    if (journal.begin_store(stored, 0) != rd::fw::JournalError::None) {
        if (journal.status().sequence < rd::fw::kJournalLastSequence) std::abort();
        return 0;  // Exhausted: the newest record has the last sequence
    }
    for (rd::hal::Micros now = 1000; journal.status().busy; now += 1000) journal.step(now);
    // A unit that was not blank where the journal appended (the input's flash is not
    // what a journal would leave) fails the store cleanly; the old block must remain.
    const bool committed = journal.status().last_error == rd::fw::JournalError::None;
    const auto previous = out;

    rd::fw::ParamJournal restarted(flash);
    const auto second = load(out, restarted);
    if (committed && (second != rd::fw::JournalLoad::Ok || out != stored)) std::abort();
    if (!committed && first == rd::fw::JournalLoad::Ok && out != previous && out != stored) std::abort();
    return 0;
}
