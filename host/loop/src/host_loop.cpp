#include "rd/loop/host_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rd/codec/telemetry_frame.hpp"
#include "rd/log/rd_record_types.hpp"
#include "rd/perception/simulator_feedback.hpp"
#include "rd/world/digest.hpp"

namespace rd::loop {

namespace {

void fnv(std::uint64_t& h, std::span<const std::uint8_t> bytes) {
    for (const std::uint8_t b : bytes) {
        h ^= b;
        h *= 0x100000001b3ull;
    }
}

void fnv_u64(std::uint64_t& h, std::uint64_t v) {
    std::array<std::uint8_t, 8> b{};
    for (std::size_t i = 0; i < 8; ++i) b[i] = static_cast<std::uint8_t>(v >> (8 * i));
    fnv(h, b);
}

// Whether the codec takes this command (finite values, known enums): encoded alone.
bool encodable(const codec::RobotCommand& c) {
    codec::CommandFrame one;
    one.robot_count = 1;
    one.robots[0] = c;
    std::array<std::uint8_t, codec::kMaxCommandFrameBytes> scratch{};
    return codec::encode_command(one, scratch).error == codec::EncodeError::Ok;
}

std::size_t first_difference(std::span<const std::uint8_t> a, std::span<const std::uint8_t> b) {
    const auto [ia, ib] = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
    return static_cast<std::size_t>(ia - a.begin());
}

// A packet that came in with the held tick's: it goes in before the decision.
bool joins_arrival(const Packet& packet, std::int64_t arrival_ns) {
    return frame_input(packet.kind) && packet.receive_ns == arrival_ns;
}

}  // namespace

HostLoop::HostLoop(const LoopParts& parts, const LoopConfig& config, LoopHooks hooks)
    : parts_(parts), config_(config), hooks_(std::move(hooks)) {}

Result<Ok, LoopError> HostLoop::record(std::int64_t ns, log::MessageType type, std::span<const std::uint8_t> bytes) {
    if (parts_.recorder == nullptr) return Ok{};
    auto r = parts_.recorder->write(ns, type, bytes);
    if (!r) return fail(LoopError::Record, r.message());
    return Ok{};
}

Result<Ok, LoopError> HostLoop::step(const Packet& packet) {
    ++stats_.packets[static_cast<std::size_t>(packet.kind)];
    if (held_tick_ns_ && !joins_arrival(packet, *held_tick_ns_))
        if (auto r = flush(); !r) return r;
    if (auto r = take(packet); !r) return r;
    // Ticking on every snapshot (period 0), nothing waits.
    if (held_tick_ns_ && (packet.arrival == Arrival::Last || config_.tick_period_s <= 0.0)) return flush();
    return Ok{};
}

Result<Ok, LoopError> HostLoop::take(const Packet& packet) {
    if (packet.kind == PacketKind::RecordedBatch) {
        on_recorded(packet);
        return Ok{};
    }
    resolve_pending();
    switch (packet.kind) {
        case PacketKind::Vision:
        case PacketKind::VisionLegacy: return on_vision(packet);
        case PacketKind::Referee:
            parts_.pipeline.on_referee(packet.receive_ns, packet.bytes);
            return record(packet.receive_ns, log::MessageType::Referee2013, packet.bytes);
        case PacketKind::Telemetry:
            on_telemetry(packet);
            return record(packet.receive_ns, log::kRdTelemetry, packet.bytes);
        case PacketKind::GrsimStatus:
            on_simulator_feedback(packet);
            return record(packet.receive_ns, log::kRdGrsimStatus, packet.bytes);
        case PacketKind::RobotFeedback:
            on_simulator_feedback(packet);
            return record(packet.receive_ns, log::kRdRobotFeedback, packet.bytes);
        case PacketKind::RecordedBatch: break;
    }
    return Ok{};
}

Result<Ok, LoopError> HostLoop::flush() {
    if (!held_tick_ns_) return Ok{};
    held_tick_ns_.reset();
    const auto snapshot = parts_.pipeline.snapshot();
    return tick(*snapshot);
}

Result<Ok, LoopError> HostLoop::finish() {
    auto r = flush();
    resolve_pending();
    return r;
}

Result<Ok, LoopError> HostLoop::on_vision(const Packet& packet) {
    const auto type =
        packet.kind == PacketKind::VisionLegacy ? log::MessageType::Vision2010 : log::MessageType::Vision2014;
    if (auto r = record(packet.receive_ns, type, packet.bytes); !r) return r;
    const auto format = packet.kind == PacketKind::VisionLegacy ? vision::Format::Legacy2010 : vision::Format::Current;
    if (!parts_.pipeline.take_vision(packet.receive_ns, packet.bytes, format)) return Ok{};
    ++stats_.snapshots;
    // Held for the rest of its arrival (step() makes it), once per period.
    if (!held_tick_ns_ && parts_.controller != nullptr && tick_due(packet.receive_ns))
        held_tick_ns_ = packet.receive_ns;
    // The snapshot is built only for someone who reads it: with several cameras' packets
    // a frame and nobody watching, the tick's alone.
    if (!config_.digest_snapshots && parts_.store == nullptr && !hooks_.on_snapshot) return Ok{};
    const auto snapshot = parts_.pipeline.snapshot();
    if (config_.digest_snapshots) stats_.snapshot_digest = world::digest(*snapshot, stats_.snapshot_digest);
    if (parts_.store != nullptr) parts_.store->publish(snapshot);
    if (hooks_.on_snapshot) hooks_.on_snapshot(*snapshot);
    return Ok{};
}

bool HostLoop::tick_due(std::int64_t receive_ns) {
    const auto period_ns = static_cast<std::int64_t>(std::llround(config_.tick_period_s * 1e9));
    if (period_ns <= 0) return true;
    // Where this snapshot falls against the grid: in the current period (not due), the
    // next one (due, on the grid), or further on or back (a gap, a clock set back, a log
    // that loops: due, and the grid restarts here). Overflow-safe: a log may hold any times.
    std::int64_t from_next = 0;
    const bool comparable = next_tick_ns_ && !__builtin_sub_overflow(receive_ns, *next_tick_ns_, &from_next);
    if (comparable && from_next < 0 && from_next >= -period_ns) return false;
    const bool on_grid = comparable && from_next >= 0 && from_next < period_ns;
    std::int64_t next = 0;
    if (__builtin_add_overflow(on_grid ? *next_tick_ns_ : receive_ns, period_ns, &next)) {
        next = std::numeric_limits<std::int64_t>::max();
    }
    next_tick_ns_ = next;
    return true;
}

Result<Ok, LoopError> HostLoop::tick(const world::Snapshot& snapshot) {
    const soccer::Decision decision = parts_.controller->tick(snapshot);
    ++stats_.ticks;

    codec::CommandFrame frame;
    frame.team_id = config_.radio_team_id;
    frame.sequence = frame_sequence_++;
    std::uint32_t ids = 0;
    for (const codec::RobotCommand& c : decision.commands) {
        const bool fits = c.robot_id <= codec::kMaxRobotId && (ids & (1u << c.robot_id)) == 0 &&
                          frame.robot_count < codec::kMaxRobotsPerCommand;
        if (!fits) {
            ++stats_.commands_dropped;
            continue;
        }
        ids |= 1u << c.robot_id;
        frame.robots[frame.robot_count++] = c;
    }

    Pending p;
    CommandBatch& batch = p.batch;
    batch.snapshot_sequence = snapshot.sequence;
    codec::EncodeResult encoded = codec::encode_command(frame, batch.bytes);
    if (encoded.error != codec::EncodeError::Ok) {
        // A value the codec refuses (not finite, a bad enum) costs that robot its command,
        // not the whole team theirs.
        const auto kept = std::remove_if(frame.robots.begin(), frame.robots.begin() + frame.robot_count,
                                         [](const codec::RobotCommand& c) { return !encodable(c); });
        const auto removed = static_cast<std::uint8_t>(frame.robots.begin() + frame.robot_count - kept);
        stats_.commands_dropped += removed;
        frame.robot_count = static_cast<std::uint8_t>(frame.robot_count - removed);
        encoded = codec::encode_command(frame, batch.bytes);
    }
    batch.size = encoded.size;
    stats_.saturated_fields += encoded.saturated_fields;
    // What the robots will decode: wire precision, in increasing id order.
    (void)codec::decode_command(batch.encoded(), batch.frame);
    batch.sent_ns = parts_.clock.now_ns();
    const bool sent = parts_.sink != nullptr && parts_.sink->send(batch).ok();
    p.status = sent ? SendStatus::Sent : SendStatus::Refused;
    if (!sent) ++stats_.sink_refused;

    fnv_u64(stats_.command_digest, batch.snapshot_sequence);
    fnv(stats_.command_digest, batch.encoded());
    if (hooks_.on_tick) hooks_.on_tick(snapshot, decision, batch);
    pending_ = p;
    return record(batch.sent_ns, log::kRdCommandBatch,
                  encode_batch_record(p.status, batch.snapshot_sequence, batch.encoded()));
}

void HostLoop::resolve_pending() {
    if (!pending_) return;
    ++stats_.batches_unrecorded;
    if (pending_->status == SendStatus::Sent)
        parts_.pipeline.on_commands(pending_->batch.sent_ns, pending_->batch.frame);
    pending_.reset();
}

void HostLoop::on_recorded(const Packet& packet) {
    auto recorded = decode_batch_record(packet.bytes);
    if (!recorded) {
        ++stats_.records_refused;
        resolve_pending();
        return;
    }
    const BatchRecord& r = recorded.value();
    if (pending_) {
        const auto ours = pending_->batch.encoded();
        const bool same = pending_->batch.snapshot_sequence == r.snapshot_sequence &&
                          std::equal(ours.begin(), ours.end(), r.frame_bytes.begin(), r.frame_bytes.end());
        if (same) {
            ++stats_.batches_matched;
        } else {
            ++stats_.batches_differed;
            if (!stats_.first_difference) {
                stats_.first_difference = BatchDifference{r.snapshot_sequence, first_difference(ours, r.frame_bytes)};
            }
        }
        pending_.reset();
    } else {
        ++stats_.recorded_only;
    }
    // What the robots really got, when they got it.
    if (r.status == SendStatus::Sent) parts_.pipeline.on_commands(packet.receive_ns, r.frame);
}

void HostLoop::on_telemetry(const Packet& packet) {
    codec::Telemetry t;
    if (codec::decode_telemetry(packet.bytes, t) != codec::DecodeError::Ok || t.team_id != config_.radio_team_id) {
        ++stats_.telemetry_refused;
        return;
    }
    parts_.pipeline.on_telemetry(packet.receive_ns, t);
}

void HostLoop::on_simulator_feedback(const Packet& packet) {
    auto reports = packet.kind == PacketKind::GrsimStatus ? perception::decode_grsim_status(packet.bytes)
                                                          : perception::decode_robot_feedback(packet.bytes);
    if (!reports) {
        ++stats_.simulator_reports_refused;
        return;
    }
    parts_.pipeline.on_simulator_reports(packet.receive_ns, reports.value());
}

}  // namespace rd::loop
