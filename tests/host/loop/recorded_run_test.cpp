// A recorded run replays to the same commands, byte for byte: the loop runs "live" on an
// in-process source with a manual clock that moves on while each packet is processed
// (so commands leave later than the vision frame came in), records everything, and the
// log replays through a fresh pipeline and controller to the same snapshots and the
// same command bytes. Without the recorded send times it would not.
#include <cstdio>
#include <random>

#include "loop_fixtures.hpp"
#include "rd/log/log_writer.hpp"
#include "rd/loop/chase_controller.hpp"
#include "rd/loop/queue_source.hpp"
#include "rd/loop/run.hpp"
#include "rd/world/digest.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

using namespace rd;

namespace {

// A transport that refuses every 7th batch (a modem that was busy): those never reach
// the robots, so they must not reach the latency compensation either, live or replayed.
class FlakySink final : public loop::CommandSink {
   public:
    Result<Ok, loop::SinkError> send(const loop::CommandBatch& batch) override {
        if (++count_ % 7 == 0) return fail(loop::SinkError::Io, "busy");
        batches.push_back(batch);
        return Ok{};
    }
    std::vector<loop::CommandBatch> batches;

   private:
    std::uint64_t count_ = 0;
};

struct LiveRun {
    loop::LoopStats stats;
    std::vector<std::uint64_t> snapshot_digests;
    std::vector<loop::CommandBatch> batches;  // every batch made, sent or not
};

LiveRun run_live(const std::vector<loop::Packet>& packets, const std::string& log_path) {
    loop::QueueSource source(packets.size());
    for (const auto& p : packets) CHECK(source.push(p));
    source.close();
    auto writer = log::LogWriter::create(log_path);
    CHECK(writer.ok());
    loop::ThreadedRecorder recorder(std::move(writer.value()));
    loop::ManualClock clock;
    perception::Pipeline pipeline(testkit::pipeline_config());
    loop::ChaseController controller;
    FlakySink sink;
    LiveRun live;
    loop::LoopHooks hooks;
    hooks.on_snapshot = [&](const world::Snapshot& s) { live.snapshot_digests.push_back(world::digest(s)); };
    hooks.on_tick = [&](const world::Snapshot&, const soccer::Decision&, const loop::CommandBatch& b) {
        live.batches.push_back(b);
    };
    loop::LoopConfig config;
    config.radio_team_id = testkit::kTeamId;
    loop::HostLoop host_loop({pipeline, clock, &controller, &sink, &recorder}, config, hooks);
    // The host is busy for 0.5 to 6 ms per packet: the clock reads later than the arrival.
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<std::int64_t> busy_ns(500'000, 6'000'000);
    loop::RunOptions options;
    options.before_step = [&](const loop::Packet& p) { clock.set(p.receive_ns + busy_ns(rng)); };
    CHECK(loop::run(source, host_loop, options).ok());
    CHECK(recorder.close().ok());
    live.stats = host_loop.stats();
    CHECK(live.stats.sink_refused > 10);
    LONGS_EQUAL(live.stats.ticks - live.stats.sink_refused, sink.batches.size());
    return live;
}

}  // namespace

// The recorder writes in a thread of its own, and CppUTest's leak detector counts
// allocations without a lock: plain new and delete while these tests run.
TEST_GROUP(RecordedRun){void setup() override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
}
void teardown() override { MemoryLeakWarningPlugin::restoreNewDeleteOverloads(); }
}
;

TEST(RecordedRun, ReplayReproducesTheLiveCommandsByteForByte) {
    const auto packets = testkit::match_packets(3.0, true);
    const std::string path = testkit::temp_path("_live.log.gz");
    const LiveRun live = run_live(packets, path);
    CHECK(live.stats.ticks > 170);
    CHECK(live.stats.packets[static_cast<std::size_t>(loop::PacketKind::Telemetry)] > 300);

    for (int run = 0; run < 2; ++run) {
        loop::ChaseController controller;
        const auto replayed = testkit::replay_log(path, &controller);
        LONGS_EQUAL(live.stats.ticks, replayed.source.batches);
        LONGS_EQUAL(live.stats.ticks, replayed.stats.batches_matched);
        LONGS_EQUAL(0, replayed.stats.batches_differed);
        LONGS_EQUAL(0, replayed.stats.batches_unrecorded);
        LONGS_EQUAL(0, replayed.stats.recorded_only);
        CHECK(live.stats.command_digest == replayed.stats.command_digest);
        CHECK(live.snapshot_digests == replayed.snapshot_digests);  // telemetry and compensation included
        LONGS_EQUAL(live.batches.size(), replayed.batches.size());
        for (std::size_t i = 0; i < live.batches.size(); ++i) {
            const auto a = live.batches[i].encoded();
            const auto b = replayed.batches[i].encoded();
            CHECK(std::equal(a.begin(), a.end(), b.begin(), b.end()));
        }
    }
    // Perception alone replays the live snapshots too (recorded batches fed back, no controller).
    const auto perception_only = testkit::replay_log(path, nullptr);
    CHECK(live.snapshot_digests == perception_only.snapshot_digests);
    LONGS_EQUAL(live.stats.ticks, perception_only.stats.recorded_only);
    std::remove(path.c_str());
}

TEST(RecordedRun, WithoutTheRecordedSendTimesTheCommandsDiffer) {
    const auto packets = testkit::match_packets(3.0, true);
    const std::string path = testkit::temp_path("_times.log.gz");
    const LiveRun live = run_live(packets, path);
    // The same inputs without our batch records: the controller's commands are fed back at
    // the vision frames' arrival times instead of their real send times, and differ.
    const std::string stripped = testkit::temp_path("_stripped.log");
    {
        auto reader = log::LogReader::open(std::move(log::open_file_source(path).value()));
        auto w = log::LogWriter::create(stripped);
        while (auto r = reader.value().next()) {
            if (!r.value()) break;
            const std::int32_t type = r.value()->type;
            if (type == 1000 || type == static_cast<std::int32_t>(log::MessageType::Index2021)) continue;
            CHECK(w.value()
                      .write(r.value()->receive_ns, static_cast<log::MessageType>(r.value()->type), r.value()->payload)
                      .ok());
        }
        CHECK(w.value().close().ok());
    }
    loop::ChaseController controller;
    const auto replayed = testkit::replay_log(stripped, &controller);
    LONGS_EQUAL(live.stats.ticks, replayed.stats.ticks);
    LONGS_EQUAL(live.stats.ticks, replayed.stats.batches_unrecorded);
    CHECK(live.stats.command_digest != replayed.stats.command_digest);
    CHECK(live.snapshot_digests != replayed.snapshot_digests);

    // A changed controller replayed against the recording: every difference is counted.
    loop::ChaseConfig faster;
    faster.v_max_mps = 1.6;
    loop::ChaseController changed(faster);
    const auto compared = testkit::replay_log(path, &changed);
    CHECK(compared.stats.batches_differed > live.stats.ticks / 2);
    LONGS_EQUAL(live.stats.ticks, compared.stats.batches_matched + compared.stats.batches_differed);
    CHECK(compared.stats.first_difference.has_value());
    CHECK(compared.stats.first_difference->byte_offset >= 7);  // the header (team, sequence) and mask agree
    // ... and perception still sees what really happened: the recorded commands.
    CHECK(live.snapshot_digests == compared.snapshot_digests);
    std::remove(path.c_str());
    std::remove(stripped.c_str());
}
