#pragma once
// A power-loss-safe store for one block of up to max_payload_bytes (the robot's parameters) on
// sector flash: records are appended to one of two sectors; when it is full the
// other is erased and used. Each record carries a sequence number and a CRC, and
// load() takes the newest record that checks, so a power cut at any moment leaves
// either the old block or the new one — never neither.
//
// The sector holding the newest record is never erased, and a record counts only
// once it has been read back. Erase and program are stepped from the 1 kHz loop
// (one flash operation at a time, with timeouts), so storing never stalls control.
//
// Sequences run from 1 to kJournalLastSequence; a record claiming 0 or more is damaged.
//
// Each record sits in a fixed-size slot (room for the largest payload) and is
// programmed up to its last byte, padded with 0xFF to whole program units; big-endian:
//   magic u16 "PJ" | sequence u32 | payload length u16 | payload | CRC-16 (over all before it)
#include <array>
#include <cstdint>
#include <span>

#include "rd/hal/clock.hpp"
#include "rd/hal/param_flash.hpp"

namespace rd::fw {

inline constexpr std::size_t kJournalMaxRecordBytes = 384;
inline constexpr std::size_t kJournalRecordOverheadBytes = 2 + 4 + 2 + 2;
inline constexpr std::uint32_t kJournalLastSequence = 0xFFFFFFFEu;

struct JournalConfig {
    std::uint8_t first_sector = 0;  // the journal owns first_sector and first_sector + 1
    std::uint32_t max_payload_bytes = 0;
    std::uint32_t erase_timeout_ms = 1000;  // data flash block erase: tens to hundreds of ms
    std::uint32_t program_timeout_ms = 20;  // one program unit: well under a millisecond
};

enum class JournalLoad : std::uint8_t { Ok = 0, Empty, NotConfigured, Busy, TooSmall, FlashError };

enum class JournalError : std::uint8_t {
    None = 0,
    NotConfigured,
    NotLoaded,     // load() must have scanned the flash first
    Busy,          // a store is in progress
    WrongSize,     // payload empty or longer than max_payload_bytes
    Timeout,       // the flash did not finish in time (aborted)
    FlashError,    // the flash refused or failed an operation (see last_flash)
    VerifyFailed,  // the record read back differs
    Exhausted,     // the newest record has the last sequence number (after 4e9 stores)
};

[[nodiscard]] const char* to_string(JournalLoad result);
[[nodiscard]] const char* to_string(JournalError error);

struct JournalCounters {
    std::uint32_t stores_committed = 0;
    std::uint32_t stores_failed = 0;
    std::uint32_t erases = 0;
    std::uint32_t valid_records_seen = 0;  // at the last load
    std::uint32_t damaged_slots_seen = 0;  // at the last load: written but not a valid record
};

struct JournalStatus {
    bool busy = false;
    bool have_record = false;
    std::uint32_t sequence = 0;  // of the newest committed record
    JournalError last_error = JournalError::None;
    hal::FlashStatus last_flash = hal::FlashStatus::Ok;
    JournalCounters counters{};
};

class ParamJournal {
   public:
    explicit ParamJournal(hal::ParamFlash& flash) : flash_(flash) {}

    // False if the flash cannot hold two sectors from first_sector or a record does
    // not fit one sector.
    [[nodiscard]] bool configure(const JournalConfig& config);
    // Scans both sectors; copies the newest valid payload to `out` (room for
    // max_payload_bytes) and its length to `size`.
    [[nodiscard]] JournalLoad load(std::span<std::uint8_t> out, std::size_t& size);
    // Starts storing `payload`; the work happens in step(). The previous block stays
    // the loaded one until this record is committed.
    [[nodiscard]] JournalError begin_store(std::span<const std::uint8_t> payload, hal::Micros now_us);
    void step(hal::Micros now_us);

    [[nodiscard]] const JournalStatus& status() const { return status_; }
    [[nodiscard]] std::uint32_t slots_per_sector() const { return slots_; }

   private:
    enum class Phase : std::uint8_t { Idle, Erasing, Programming };

    struct SectorScan {
        std::uint32_t end_slot = 0;  // one past the last slot that is not blank
    };

    [[nodiscard]] std::uint32_t slot_offset(std::uint8_t sector_index, std::uint32_t slot) const;
    // What a slot holds: nothing (blank), a finished record that checks (length > 0),
    // or damage (length 0). The slot's bytes are left in record_.
    struct SlotContent {
        bool blank = false;
        std::size_t length = 0;
        std::uint32_t sequence = 0;
    };
    [[nodiscard]] hal::FlashStatus examine_slot(std::uint8_t sector_index, std::uint32_t slot, SlotContent& content);
    // The payload length of a valid record, 0 if the slot holds none.
    [[nodiscard]] std::size_t record_valid(std::span<const std::uint8_t> slot, std::uint32_t& sequence) const;
    void build_record(std::span<const std::uint8_t> payload, std::uint32_t sequence);
    void start_unit(hal::Micros now_us);
    void finish();
    void fail(JournalError error, hal::FlashStatus flash);

    hal::ParamFlash& flash_;
    JournalConfig config_{};
    bool configured_ = false;
    bool loaded_ = false;
    std::uint32_t slot_bytes_ = 0;
    std::uint32_t record_units_ = 0;  // program units of the record being stored
    std::uint32_t program_unit_ = 0;
    std::uint32_t sector_bytes_ = 0;
    std::uint32_t slots_ = 0;
    std::array<SectorScan, 2> sectors_{};
    std::uint8_t newest_sector_ = 0;  // index 0/1 within the journal, valid if have_record

    Phase phase_ = Phase::Idle;
    std::uint8_t target_sector_ = 0;
    std::uint32_t target_slot_ = 0;
    std::uint32_t target_sequence_ = 0;
    std::uint32_t unit_ = 0;
    hal::Micros started_us_ = 0;
    std::array<std::uint8_t, kJournalMaxRecordBytes> record_{};  // also the load scratch
    JournalStatus status_{};
};

}  // namespace rd::fw
