#include "params/param_journal.hpp"

#include <algorithm>

#include "control/timing.hpp"
#include "rd/codec/byte_io.hpp"
#include "rd/codec/crc16.hpp"

namespace rd::fw {
namespace {

constexpr std::uint16_t kRecordMagic = 0x504A;  // "PJ"
constexpr std::size_t kVerifyChunk = 32;

}  // namespace

const char* to_string(JournalLoad result) {
    switch (result) {
        case JournalLoad::Ok: return "ok";
        case JournalLoad::Empty: return "empty";
        case JournalLoad::NotConfigured: return "not-configured";
        case JournalLoad::Busy: return "busy";
        case JournalLoad::TooSmall: return "too-small";
        case JournalLoad::FlashError: return "flash-error";
    }
    return "?";
}

const char* to_string(JournalError error) {
    switch (error) {
        case JournalError::None: return "none";
        case JournalError::NotConfigured: return "not-configured";
        case JournalError::NotLoaded: return "not-loaded";
        case JournalError::Busy: return "busy";
        case JournalError::WrongSize: return "wrong-size";
        case JournalError::Timeout: return "timeout";
        case JournalError::FlashError: return "flash-error";
        case JournalError::VerifyFailed: return "verify-failed";
        case JournalError::Exhausted: return "exhausted";
    }
    return "?";
}

bool ParamJournal::configure(const JournalConfig& config) {
    const hal::FlashGeometry g = flash_.geometry();
    if (g.program_unit == 0 || g.sector_bytes == 0 || g.sector_bytes % g.program_unit != 0) return false;
    if (std::uint32_t{config.first_sector} + 2 > g.sector_count) return false;
    if (config.max_payload_bytes == 0 || config.erase_timeout_ms == 0 || config.program_timeout_ms == 0) return false;
    const std::uint32_t raw = static_cast<std::uint32_t>(kJournalRecordOverheadBytes) + config.max_payload_bytes;
    const std::uint32_t slot = (raw + g.program_unit - 1) / g.program_unit * g.program_unit;
    if (slot > kJournalMaxRecordBytes || slot > g.sector_bytes) return false;
    if (phase_ != Phase::Idle) return false;
    config_ = config;
    program_unit_ = g.program_unit;
    sector_bytes_ = g.sector_bytes;
    slot_bytes_ = slot;
    slots_ = g.sector_bytes / slot;
    configured_ = true;
    loaded_ = false;
    status_ = {};
    return true;
}

std::uint32_t ParamJournal::slot_offset(std::uint8_t sector_index, std::uint32_t slot) const {
    return (std::uint32_t{config_.first_sector} + sector_index) * sector_bytes_ + slot * slot_bytes_;
}

std::size_t ParamJournal::record_valid(std::span<const std::uint8_t> slot, std::uint32_t& sequence) const {
    codec::ByteReader r(slot);
    if (r.u16() != kRecordMagic) return 0;
    sequence = r.u32();
    if (sequence == 0 || sequence > kJournalLastSequence) return 0;
    const std::size_t length = r.u16();
    if (length == 0 || length > config_.max_payload_bytes) return 0;
    const std::size_t crc_at = kJournalRecordOverheadBytes - 2 + length;
    const auto stored = static_cast<std::uint16_t>((slot[crc_at] << 8) | slot[crc_at + 1]);
    return codec::crc16_ccitt_false(slot.first(crc_at)) == stored ? length : 0;
}

hal::FlashStatus ParamJournal::examine_slot(std::uint8_t sector_index, std::uint32_t slot, SlotContent& content) {
    const std::uint32_t offset = slot_offset(sector_index, slot);
    auto st = flash_.blank_check(offset, slot_bytes_, content.blank);
    if (st != hal::FlashStatus::Ok || content.blank) return st;
    st = flash_.read(offset, std::span<std::uint8_t>(record_).first(slot_bytes_));
    if (st != hal::FlashStatus::Ok) return st;
    content.length = record_valid(record_, content.sequence);
    if (content.length == 0) return hal::FlashStatus::Ok;
    // Programmed in ascending order: a blank last unit means the record never finished,
    // whatever its erased cells happened to read as.
    const auto last_unit =
        static_cast<std::uint32_t>((kJournalRecordOverheadBytes + content.length - 1) / program_unit_);
    bool tail_blank = false;
    st = flash_.blank_check(offset + last_unit * program_unit_, program_unit_, tail_blank);
    if (tail_blank) content.length = 0;
    return st;
}

JournalLoad ParamJournal::load(std::span<std::uint8_t> out, std::size_t& size) {
    size = 0;
    if (!configured_) return JournalLoad::NotConfigured;
    if (phase_ != Phase::Idle) return JournalLoad::Busy;
    if (out.size() < config_.max_payload_bytes) return JournalLoad::TooSmall;
    loaded_ = false;
    status_.have_record = false;
    status_.counters.valid_records_seen = 0;
    status_.counters.damaged_slots_seen = 0;
    std::uint32_t best = 0;
    for (std::uint8_t s = 0; s < 2; ++s) {
        sectors_[s] = {};
        for (std::uint32_t slot = 0; slot < slots_; ++slot) {
            SlotContent content{};
            const auto st = examine_slot(s, slot, content);
            if (st != hal::FlashStatus::Ok) {
                status_.last_flash = st;
                return JournalLoad::FlashError;
            }
            if (content.blank) continue;
            sectors_[s].end_slot = slot + 1;
            if (content.length == 0) {
                ++status_.counters.damaged_slots_seen;
                continue;
            }
            ++status_.counters.valid_records_seen;
            if (status_.have_record && content.sequence <= best) continue;
            best = content.sequence;
            newest_sector_ = s;
            status_.have_record = true;
            std::copy_n(record_.begin() + (kJournalRecordOverheadBytes - 2), content.length, out.begin());
            size = content.length;
        }
    }
    status_.sequence = best;
    loaded_ = true;
    return status_.have_record ? JournalLoad::Ok : JournalLoad::Empty;
}

void ParamJournal::build_record(std::span<const std::uint8_t> payload, std::uint32_t sequence) {
    codec::ByteWriter header(std::span<std::uint8_t>(record_).first(kJournalRecordOverheadBytes - 2));
    header.u16(kRecordMagic);
    header.u32(sequence);
    header.u16(static_cast<std::uint16_t>(payload.size()));
    const auto body_end = std::copy(payload.begin(), payload.end(), record_.begin() + header.size());
    const auto length = static_cast<std::size_t>(body_end - record_.begin());
    const std::uint16_t crc = codec::crc16_ccitt_false(std::span<const std::uint8_t>(record_).first(length));
    record_[length] = static_cast<std::uint8_t>(crc >> 8);
    record_[length + 1] = static_cast<std::uint8_t>(crc);
    record_units_ = static_cast<std::uint32_t>((length + 2 + program_unit_ - 1) / program_unit_);
    std::fill(record_.begin() + static_cast<std::ptrdiff_t>(length + 2),
              record_.begin() + static_cast<std::ptrdiff_t>(record_units_ * program_unit_), std::uint8_t{0xFF});
}

JournalError ParamJournal::begin_store(std::span<const std::uint8_t> payload, hal::Micros now_us) {
    if (!configured_) return JournalError::NotConfigured;
    if (!loaded_) return JournalError::NotLoaded;
    if (phase_ != Phase::Idle) return JournalError::Busy;
    if (payload.empty() || payload.size() > config_.max_payload_bytes) return JournalError::WrongSize;
    if (status_.have_record && status_.sequence >= kJournalLastSequence) return JournalError::Exhausted;
    target_sequence_ = status_.have_record ? status_.sequence + 1 : 1;
    build_record(payload, target_sequence_);
    status_.busy = true;
    unit_ = 0;
    started_us_ = now_us;
    if (status_.have_record && sectors_[newest_sector_].end_slot < slots_) {
        target_sector_ = newest_sector_;
        target_slot_ = sectors_[newest_sector_].end_slot;
        phase_ = Phase::Programming;
        start_unit(now_us);
        return JournalError::None;
    }
    // A sector is used from its first slot only after we erased it ourselves.
    target_sector_ = status_.have_record ? static_cast<std::uint8_t>(1 - newest_sector_) : 0;
    target_slot_ = 0;
    phase_ = Phase::Erasing;
    const auto st = flash_.start_erase(static_cast<std::uint8_t>(config_.first_sector + target_sector_));
    if (st != hal::FlashStatus::Ok) fail(JournalError::FlashError, st);
    return JournalError::None;
}

void ParamJournal::start_unit(hal::Micros now_us) {
    started_us_ = now_us;
    const auto data = std::span<const std::uint8_t>(record_).subspan(unit_ * program_unit_, program_unit_);
    const auto st = flash_.start_program(slot_offset(target_sector_, target_slot_) + unit_ * program_unit_, data);
    if (st != hal::FlashStatus::Ok) fail(JournalError::FlashError, st);
}

void ParamJournal::step(hal::Micros now_us) {
    if (phase_ == Phase::Idle) return;
    const auto st = flash_.poll();
    if (st == hal::FlashStatus::Busy) {
        const std::uint32_t limit_ms = phase_ == Phase::Erasing ? config_.erase_timeout_ms : config_.program_timeout_ms;
        if (timed_out(now_us, started_us_, limit_ms)) {
            flash_.abort();
            fail(JournalError::Timeout, st);
        }
        return;
    }
    if (st != hal::FlashStatus::Ok) {
        fail(JournalError::FlashError, st);
        return;
    }
    if (phase_ == Phase::Erasing) {
        ++status_.counters.erases;
        sectors_[target_sector_].end_slot = 0;
        phase_ = Phase::Programming;
        unit_ = 0;
        start_unit(now_us);
        return;
    }
    if (++unit_ < record_units_) {
        start_unit(now_us);
        return;
    }
    finish();
}

void ParamJournal::finish() {
    std::array<std::uint8_t, kVerifyChunk> chunk{};
    const std::uint32_t record_bytes = record_units_ * program_unit_;
    for (std::uint32_t at = 0; at < record_bytes; at += kVerifyChunk) {
        const std::uint32_t n = std::min<std::uint32_t>(kVerifyChunk, record_bytes - at);
        const auto part = std::span<std::uint8_t>(chunk).first(n);
        const auto st = flash_.read(slot_offset(target_sector_, target_slot_) + at, part);
        if (st != hal::FlashStatus::Ok) {
            fail(JournalError::FlashError, st);
            return;
        }
        if (!std::equal(part.begin(), part.end(), record_.begin() + at)) {
            fail(JournalError::VerifyFailed, hal::FlashStatus::Ok);
            return;
        }
    }
    sectors_[target_sector_].end_slot = target_slot_ + 1;
    newest_sector_ = target_sector_;
    phase_ = Phase::Idle;
    status_.busy = false;
    status_.have_record = true;
    status_.sequence = target_sequence_;
    status_.last_error = JournalError::None;
    status_.last_flash = hal::FlashStatus::Ok;
    ++status_.counters.stores_committed;
}

void ParamJournal::fail(JournalError error, hal::FlashStatus flash) {
    // The slot (or the whole sector, if its erase failed) is no longer known blank.
    auto& end = sectors_[target_sector_].end_slot;
    end = phase_ == Phase::Erasing ? slots_ : std::max(end, target_slot_ + 1);
    phase_ = Phase::Idle;
    status_.busy = false;
    status_.last_error = error;
    status_.last_flash = flash;
    ++status_.counters.stores_failed;
}

}  // namespace rd::fw
