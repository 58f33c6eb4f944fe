#pragma once
// The host loop: one one-way pipeline, the same code live, in replay and in the simulator:
//
//   source -> perception -> snapshot -> controller -> command batch -> sink
//                 ^                                        |
//                 +---- sent commands (latency compensation)
//
// One packet at a time (step). A vision packet gives a snapshot; on the tick schedule, once
// the packets that arrived with it are in too (Packet::arrival), the controller decides,
// the decision becomes one broadcast command frame (shared/ codec), the sink sends it, and
// the frame as the robots decode it goes back to the pipeline with its send time.
// Telemetry packets go into the snapshots. When recording, every packet and every batch
// sent is written to the SSL log (our own record types for batches and telemetry), so the
// run replays exactly.
//
// In replay the log's recorded batches come in as packets right after the vision packet
// they answered. The batch fed back is then the recorded one, at its recorded send time
// (what the robots really got, when they got it), and the controller's own batch is
// compared with it byte for byte. Without a recorded batch the controller's own is fed
// back, at the clock's time. Feeding happens when the next packet arrives (or at
// finish()); nothing reads the pipeline in between, so this equals feeding at once.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>

#include "rd/loop/batch_record.hpp"
#include "rd/loop/clock.hpp"
#include "rd/loop/command_sink.hpp"
#include "rd/loop/packet.hpp"
#include "rd/loop/recorder.hpp"
#include "rd/perception/pipeline.hpp"
#include "rd/soccer/decision.hpp"
#include "rd/world/world_store.hpp"

namespace rd::loop {

struct LoopConfig {
    std::uint8_t radio_team_id = 1;  // in every command frame; telemetry of other ids is refused
    // The controller runs on the first snapshot at or after each multiple of this period
    // (host receive time), after the rest of that packet's arrival, so several cameras'
    // packets per frame give one command frame.
    // 0: on every snapshot, at once.
    double tick_period_s = 1.0 / 60.0;
    // LoopStats::snapshot_digest, chained over every snapshot (rd perceive and rd replay
    // print it; a few microseconds a snapshot, which rd sim, not printing it, spares).
    bool digest_snapshots = true;
};

struct LoopParts {
    perception::Pipeline& pipeline;
    const Clock& clock;
    soccer::Controller* controller = nullptr;  // null: perception only
    CommandSink* sink = nullptr;               // where batches go; null: nowhere (counted as refused)
    Recorder* recorder = nullptr;              // null: no recording
    world::WorldStore* store = nullptr;        // null: snapshots are not published
};

struct LoopHooks {
    std::function<void(const world::Snapshot&)> on_snapshot;
    std::function<void(const world::Snapshot&, const soccer::Decision&, const CommandBatch&)> on_tick;
};

struct BatchDifference {
    std::uint64_t snapshot_sequence = 0;
    std::size_t byte_offset = 0;  // first differing byte of the frames (or the shorter length)
};

struct LoopStats {
    std::array<std::uint64_t, kPacketKinds> packets{};  // by PacketKind
    std::uint64_t snapshots = 0;
    std::uint64_t ticks = 0;               // controller calls = batches made
    std::uint64_t sink_refused = 0;        // batches the sink did not take
    std::uint64_t commands_dropped = 0;    // decision entries not sent: bad or repeated id, > 8, not finite
    std::uint64_t saturated_fields = 0;    // values clamped to the wire's range
    std::uint64_t telemetry_refused = 0;   // does not decode, or another team's
    std::uint64_t records_refused = 0;     // recorded batches that do not decode
    std::uint64_t batches_matched = 0;     // controller batch == recorded batch, byte for byte
    std::uint64_t batches_differed = 0;    // both there, different bytes or snapshot
    std::uint64_t batches_unrecorded = 0;  // controller batch without a recorded one
    std::uint64_t recorded_only = 0;       // recorded batch without a controller batch
    std::optional<BatchDifference> first_difference;
    std::uint64_t simulator_reports_refused = 0;  // another simulator's robot status or feedback that does not decode
    std::uint64_t snapshot_digest = 0xcbf29ce484222325ull;  // chained over every snapshot
    std::uint64_t command_digest = 0xcbf29ce484222325ull;   // chained over every batch made: sequence + bytes
};

enum class LoopError : std::uint8_t { Record };

class HostLoop {
   public:
    HostLoop(const LoopParts& parts, const LoopConfig& config, LoopHooks hooks = {});

    [[nodiscard]] Result<Ok, LoopError> step(const Packet& packet);
    // Makes a tick that waits for the rest of its arrival now: the source has nothing more
    // for the moment (step() makes it before a packet of another arrival, too).
    [[nodiscard]] Result<Ok, LoopError> flush();
    // Whether a tick waits for the rest of its arrival.
    [[nodiscard]] bool holds_tick() const { return held_tick_ns_.has_value(); }
    // Makes a waiting tick and feeds back the last batch; call once when the source has ended.
    [[nodiscard]] Result<Ok, LoopError> finish();

    [[nodiscard]] const LoopStats& stats() const { return stats_; }
    [[nodiscard]] perception::Pipeline& pipeline() { return parts_.pipeline; }

   private:
    struct Pending {
        CommandBatch batch;
        SendStatus status = SendStatus::Sent;
    };

    [[nodiscard]] Result<Ok, LoopError> record(std::int64_t ns, log::MessageType type,
                                               std::span<const std::uint8_t> bytes);
    [[nodiscard]] Result<Ok, LoopError> take(const Packet& packet);
    [[nodiscard]] Result<Ok, LoopError> on_vision(const Packet& packet);
    void on_telemetry(const Packet& packet);
    void on_simulator_feedback(const Packet& packet);
    void on_recorded(const Packet& packet);
    [[nodiscard]] bool tick_due(std::int64_t receive_ns);
    [[nodiscard]] Result<Ok, LoopError> tick(const world::Snapshot& snapshot);
    void resolve_pending();

    LoopParts parts_;
    LoopConfig config_;
    LoopHooks hooks_;
    LoopStats stats_;
    std::optional<std::int64_t> next_tick_ns_;
    std::optional<std::int64_t> held_tick_ns_;  // a due tick's arrival, while more of it may come
    std::uint16_t frame_sequence_ = 0;
    std::optional<Pending> pending_;
};

}  // namespace rd::loop
