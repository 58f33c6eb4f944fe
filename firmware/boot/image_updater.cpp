#include "boot/image_updater.hpp"

#include <algorithm>

namespace rd::fw {

using codec::FlashFault;
using codec::FlashState;

bool ImageUpdater::configure(const UpdaterConfig& config) {
    layout_ = layout_of(flash_);
    configured_ = layout_.valid() && config.verify_bytes_per_step != 0;
    config_ = config;
    status_ = {};
    op_pending_ = false;
    return configured_;
}

bool ImageUpdater::in_session(std::uint16_t session) const {
    return status_.state != FlashState::Idle && status_.session == session;
}

bool ImageUpdater::working() const {
    return op_pending_ || status_.state == FlashState::Erasing || status_.state == FlashState::Receiving ||
           status_.state == FlashState::Verifying;
}

void ImageUpdater::fail(FlashFault fault) {
    status_.state = FlashState::Failed;
    status_.fault = fault;
}

void ImageUpdater::begin(const codec::FlashBegin& f, bool driven, hal::Micros now_us) {
    (void)now_us;
    if (in_session(f.session) && status_.image == f.image && status_.state != FlashState::Failed) return;  // resent
    status_.session = f.session;
    status_.image = f.image;
    status_.received = 0;
    status_.fault = FlashFault::None;
    // Everything that can refuse the image does so before anything is erased.
    FlashFault refusal = FlashFault::None;
    if (!configured_) {
        refusal = FlashFault::FlashError;
    } else if (driven) {
        refusal = FlashFault::Busy;
    } else if (f.image.board != config_.board) {
        refusal = FlashFault::WrongBoard;
    } else if (f.image.payload_bytes > layout_.max_payload()) {
        refusal = FlashFault::TooLarge;
    } else if (f.chunk_bytes == 0 || f.chunk_bytes > codec::kMaxFlashChunkBytes) {
        refusal = FlashFault::BadChunk;
    }
    if (refusal != FlashFault::None) {
        ++status_.counters.refused;
        fail(refusal);
        return;
    }
    ++status_.counters.sessions;
    status_.state = FlashState::Erasing;
    erase_at_ = 0;
    image_end_ = layout_.image_span(f.image.payload_bytes);
    marks_left_ = 2;
    // The header goes first, as the area's first bytes.
    (void)codec::encode_image_header(f.image, std::span<std::uint8_t>(buffer_).first(codec::kImageHeaderBytes));
    buffered_ = codec::kImageHeaderBytes;
    write_at_ = 0;
    header_checked_ = false;
    mark_written_ = false;
}

void ImageUpdater::data(const codec::FlashData& f) {
    auto& c = status_.counters;
    if (status_.state != FlashState::Receiving || f.session != status_.session) {
        ++c.chunks_ignored;
        return;
    }
    const std::uint32_t end = f.offset + static_cast<std::uint32_t>(f.data.size());
    // Only what continues the stored bytes, within the image, with room in the buffer.
    if (f.offset > status_.received || end <= status_.received || end > status_.image.payload_bytes) {
        ++c.chunks_ignored;
        return;
    }
    const std::uint32_t skip = status_.received - f.offset;
    const std::uint32_t take = static_cast<std::uint32_t>(f.data.size()) - skip;
    if (take > buffer_.size() - buffered_) {
        ++c.chunks_ignored;
        return;
    }
    std::copy(f.data.begin() + skip, f.data.end(), buffer_.begin() + buffered_);
    buffered_ += take;
    status_.received += take;
    ++c.chunks_stored;
}

void ImageUpdater::control(const codec::FlashControl& f, hal::Micros now_us) {
    if (!in_session(f.session)) return;
    switch (f.type) {
        case codec::FrameType::FlashCommit:
            if (status_.state == FlashState::Receiving) {
                if (!complete()) {
                    status_.fault = FlashFault::Incomplete;  // the host sends what is missing and asks again
                    return;
                }
                status_.state = FlashState::Verifying;
                status_.fault = FlashFault::None;
                header_checked_ = false;
                mark_written_ = false;
                check_.start(status_.image);
            }
            return;
        case codec::FrameType::FlashRestart:
            if (status_.state == FlashState::Committed) {
                status_.state = FlashState::Restarting;
                restart_at_us_ = static_cast<hal::Micros>(now_us + config_.restart_delay_ms * 1000u);
            } else if (status_.state != FlashState::Restarting) {
                status_.fault = FlashFault::NotCommitted;
            }
            return;
        case codec::FrameType::FlashAbort:
            if (status_.state != FlashState::Restarting) {
                const UpdaterCounters counters = status_.counters;
                status_ = {};
                status_.counters = counters;
            }
            return;
        default: return;
    }
}

bool ImageUpdater::complete() const {
    return status_.received == status_.image.payload_bytes && buffered_ == 0 && !op_pending_;
}

void ImageUpdater::start_next_erase() {
    // The blocks over the image in order, then each mark's block unless already erased.
    std::uint32_t target = erase_at_;
    if (erase_at_ >= image_end_) {
        bool found = false;
        while (marks_left_ > 0 && !found) {
            target = layout_.mark_offset(marks_left_ == 2 ? SlotMark::Commit : SlotMark::Installed);
            --marks_left_;
            found = target >= erase_at_;
        }
        if (!found) {
            status_.state = FlashState::Receiving;
            return;
        }
    }
    const hal::FlashBlock block = flash_.block_at(target);
    if (block.bytes == 0) return fail(FlashFault::FlashError);
    const hal::FlashStatus started = flash_.start_erase(block.offset);
    if (started == hal::FlashStatus::Busy) {         // the flash is another's now (the parameter store): next tick
        if (erase_at_ >= image_end_) ++marks_left_;  // this mark's block again
        return;
    }
    if (started != hal::FlashStatus::Ok) return fail(FlashFault::FlashError);
    op_pending_ = true;
    ++status_.counters.erases;
    erase_at_ = block.offset + block.bytes;
}

void ImageUpdater::program_buffered() {
    const std::uint32_t unit = layout_.unit;
    const bool last = status_.received == status_.image.payload_bytes;
    if (buffered_ == 0 || (buffered_ < unit && !last)) return;
    const std::uint32_t n = std::min(buffered_, unit);
    std::fill(buffer_.begin() + n, buffer_.begin() + unit, std::uint8_t{0xFF});  // the last unit's padding
    const hal::FlashStatus started =
        flash_.start_program(write_at_, std::span<const std::uint8_t>(buffer_).first(unit));
    if (started == hal::FlashStatus::Busy) return;  // next tick
    if (started != hal::FlashStatus::Ok) return fail(FlashFault::FlashError);
    op_pending_ = true;
    ++status_.counters.programs;
    // The flash has taken the unit: the buffer moves on at once.
    std::copy(buffer_.begin() + n, buffer_.begin() + buffered_, buffer_.begin());
    buffered_ -= n;
    write_at_ += unit;
}

void ImageUpdater::verify_step() {
    if (!header_checked_) {
        SlotImage stored;
        if (read_slot_header(flash_, config_.board, stored) != hal::FlashStatus::Ok)
            return fail(FlashFault::FlashError);
        if (!stored.present || !(stored.header == status_.image)) return fail(FlashFault::VerifyFailed);
        header_checked_ = true;
        return;
    }
    if (!check_.finished()) {
        if (check_.step(flash_, config_.verify_bytes_per_step) != hal::FlashStatus::Ok)
            return fail(FlashFault::FlashError);
        if (check_.finished() && !check_.matches()) fail(FlashFault::VerifyFailed);
        return;
    }
    if (!mark_written_) {
        std::array<std::uint8_t, kMaxImageUnit> mark{};
        const auto unit = std::span<std::uint8_t>(mark).first(layout_.unit);
        make_mark(SlotMark::Commit, header_crc(status_.image), unit);
        const hal::FlashStatus started = flash_.start_program(layout_.mark_offset(SlotMark::Commit), unit);
        if (started == hal::FlashStatus::Busy) return;  // next tick
        if (started != hal::FlashStatus::Ok) return fail(FlashFault::FlashError);
        op_pending_ = true;
        ++status_.counters.programs;
        mark_written_ = true;
        return;
    }
    bool marked = false;
    if (read_mark(flash_, SlotMark::Commit, status_.image, marked) != hal::FlashStatus::Ok || !marked)
        return fail(FlashFault::FlashError);
    status_.state = FlashState::Committed;
    ++status_.counters.commits;
}

void ImageUpdater::step(hal::Micros now_us) {
    (void)now_us;
    if (op_pending_) {
        const hal::FlashStatus s = flash_.poll();
        if (s == hal::FlashStatus::Busy) return;
        op_pending_ = false;
        if (s != hal::FlashStatus::Ok && working()) return fail(FlashFault::FlashError);
    }
    switch (status_.state) {
        case FlashState::Erasing: start_next_erase(); break;
        case FlashState::Receiving: program_buffered(); break;
        case FlashState::Verifying: verify_step(); break;
        default: break;
    }
}

bool ImageUpdater::restart_due(hal::Micros now_us) {
    if (status_.state != FlashState::Restarting || hal::is_before(now_us, restart_at_us_)) return false;
    status_.state = FlashState::Committed;  // what the bootloader will find
    return true;
}

}  // namespace rd::fw
