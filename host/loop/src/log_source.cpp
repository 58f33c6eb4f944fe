#include "rd/loop/log_source.hpp"

#include "rd/log/log_index.hpp"
#include "rd/log/rd_record_types.hpp"
#include "rd/referee/referee_message.hpp"
#include "rd/vision/decode.hpp"

namespace rd::loop {

namespace {

using log::MessageType;

enum class Kind : std::uint8_t { Packet, Index, Skip };

struct Classified {
    Kind kind = Kind::Skip;
    PacketKind packet = PacketKind::Vision;
    bool guessed = false;
};

Classified classify(const log::Record& r) {
    const auto packet = [](PacketKind k, bool guessed = false) { return Classified{Kind::Packet, k, guessed}; };
    switch (static_cast<MessageType>(r.type)) {
        case MessageType::Vision2014: return packet(PacketKind::Vision);
        case MessageType::Vision2010: return packet(PacketKind::VisionLegacy);
        case MessageType::Referee2013: return packet(PacketKind::Referee);
        case MessageType::Index2021: return {Kind::Index};
        case MessageType::Unknown:  // "unknown, guess by parsing": vision (either format) or referee
            if (const auto f = vision::guess_vision_format(r.payload)) {
                return packet(*f == vision::Format::Current ? PacketKind::Vision : PacketKind::VisionLegacy, true);
            }
            if (referee::decode_referee(r.payload)) return packet(PacketKind::Referee, true);
            return {};
        default: break;
    }
    if (r.type == static_cast<std::int32_t>(log::kRdTelemetry)) return packet(PacketKind::Telemetry);
    if (r.type == static_cast<std::int32_t>(log::kRdCommandBatch)) return packet(PacketKind::RecordedBatch);
    if (r.type == static_cast<std::int32_t>(log::kRdGrsimStatus)) return packet(PacketKind::GrsimStatus);
    if (r.type == static_cast<std::int32_t>(log::kRdRobotFeedback)) return packet(PacketKind::RobotFeedback);
    return {};
}

}  // namespace

Result<SourceStatus, SourceError> LogSource::next(Packet& out, int /*wait_ms: a file never waits*/) {
    if (ahead_) {
        out.receive_ns = ahead_->receive_ns;
        out.kind = ahead_->kind;
        out.bytes.swap(ahead_->bytes);
        ahead_.reset();
    } else if (after_) {
        const auto r = *after_;  // how the log ended, after its last packet
        after_.reset();
        return r;
    } else if (auto r = fetch(out); !r || r.value() != SourceStatus::Packet) {
        return r;
    }
    // The packet after, to tell whether it is of this one's arrival.
    Packet following;
    if (auto r = fetch(following); r && r.value() == SourceStatus::Packet) {
        ahead_ = std::move(following);
    } else {
        after_ = r;
    }
    // Vision and referee packets of one receive time are one arrival (as live: one read's).
    const bool joined =
        ahead_ && frame_input(out.kind) && frame_input(ahead_->kind) && ahead_->receive_ns == out.receive_ns;
    out.arrival = joined ? Arrival::More : Arrival::Last;
    if (clock_ != nullptr) clock_->set(out.receive_ns);
    return SourceStatus::Packet;
}

Result<SourceStatus, SourceError> LogSource::fetch(Packet& out) {
    while (!ended_) {
        const std::uint64_t at = reader_.offset();
        auto next = reader_.next();
        if (!next) {
            ended_ = true;
            stats_.stop = LogStop{next.error(), next.message()};
            return fail(SourceError::Read, next.message());
        }
        if (!next.value()) break;
        log::Record& r = *next.value();
        const Classified c = classify(r);
        if (window_.until_ns && c.kind != Kind::Index && r.receive_ns >= *window_.until_ns) break;
        ++stats_.records;
        if (c.kind == Kind::Index) {
            // A damaged index costs only itself: the records are all read already.
            if (auto index = log::decode_index(r.payload, at)) {
                stats_.index_entries = index.value().offsets.size();
            } else {
                ++stats_.skipped;
            }
            continue;
        }
        if (c.kind == Kind::Skip) {
            ++stats_.skipped;
            continue;
        }
        if (c.guessed) ++stats_.guessed;
        switch (c.packet) {
            case PacketKind::VisionLegacy: ++stats_.vision_legacy; [[fallthrough]];
            case PacketKind::Vision: ++stats_.vision; break;
            case PacketKind::Referee: ++stats_.referee; break;
            case PacketKind::Telemetry: ++stats_.telemetry; break;
            case PacketKind::RecordedBatch: ++stats_.batches; break;
            case PacketKind::GrsimStatus:
            case PacketKind::RobotFeedback: ++stats_.simulator_reports; break;
        }
        out.receive_ns = r.receive_ns;
        out.kind = c.packet;
        out.bytes.swap(r.payload);
        return SourceStatus::Packet;
    }
    ended_ = true;
    return SourceStatus::End;
}

}  // namespace rd::loop
