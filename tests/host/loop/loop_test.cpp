// The host loop: tick schedule, the command frame made from a decision, sent commands
// fed back to the latency compensation, telemetry into the snapshots, and logs replayed
// through it (perception only).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "loop_fixtures.hpp"
#include "rd/loop/queue_source.hpp"
#include "rd/loop/run.hpp"
#include "rd/vision/encode.hpp"
#include "rd/world/digest.hpp"
#include "synthetic.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;

namespace {

// Returns the same commands every tick.
class Fixed final : public soccer::Controller {
   public:
    explicit Fixed(std::vector<codec::RobotCommand> commands) : commands_(std::move(commands)) {}
    soccer::Decision tick(const world::Snapshot&) override {
        ++ticks;
        return {commands_, {}};
    }
    int ticks = 0;

   private:
    std::vector<codec::RobotCommand> commands_;
};

class Refusing final : public loop::CommandSink {
   public:
    Result<Ok, loop::SinkError> send(const loop::CommandBatch&) override {
        return fail(loop::SinkError::Unavailable, "unplugged");
    }
};

codec::RobotCommand drive(std::uint8_t id, float vx) {
    codec::RobotCommand c;
    c.robot_id = id;
    c.vx_mps = vx;
    return c;
}

// One yellow robot (id 3) standing at the origin facing +x, one camera, no noise.
std::vector<loop::Packet> still_robot(double seconds) {
    const testkit::Scene still = [](double) {
        testkit::Truth t;
        t.robots.push_back({vision::TeamColor::Yellow, 3, {0.0, 0.0}, 0.0});
        return t;
    };
    testkit::SensorConfig sensor;
    sensor.sigma_m = 0.0;
    sensor.sigma_rad = 0.0;
    std::vector<loop::Packet> out;
    for (const auto& m : testkit::observe(still, testkit::single_camera(), sensor, 0.0, seconds)) {
        vision::VisionPacket p;
        p.detection = m.frame;
        out.push_back({testkit::receive_ns(m.frame.t_sent_s), loop::PacketKind::Vision, vision::encode_vision(p)});
    }
    return out;
}

loop::LoopConfig config_with(double tick_period_s) {
    loop::LoopConfig c;
    c.radio_team_id = testkit::kTeamId;
    c.tick_period_s = tick_period_s;
    return c;
}

}  // namespace

TEST_GROUP(HostLoop){};

TEST(HostLoop, FourCamerasGiveOneCommandFramePerPeriod) {
    const auto packets = testkit::match_packets(2.0, false);
    for (const double period : {1.0 / 60.0, 0.0}) {
        loop::ManualClock clock;
        perception::Pipeline pipeline(testkit::pipeline_config());
        Fixed controller({drive(1, 1.0f)});
        loop::InProcessSink sink(10000);
        loop::HostLoop host_loop({pipeline, clock, &controller, &sink}, config_with(period));
        for (const auto& p : packets) CHECK(host_loop.step(p).ok());
        CHECK(host_loop.finish().ok());
        const auto& st = host_loop.stats();
        CHECK(st.snapshots > 400);  // about 4 x 60 per second, some dropped
        if (period > 0.0) {
            CHECK(std::abs(static_cast<double>(st.ticks) - 120.0) <= 2.0);
        } else {
            LONGS_EQUAL(st.snapshots, st.ticks);
        }
        LONGS_EQUAL(st.ticks, static_cast<std::uint64_t>(controller.ticks));
        LONGS_EQUAL(st.ticks, sink.sent());
    }
}

namespace {

// What each tick saw: the snapshot's sequence, and how many detection frames were taken.
class Seeing final : public soccer::Controller {
   public:
    explicit Seeing(const perception::Pipeline& pipeline) : pipeline_(pipeline) {}
    soccer::Decision tick(const world::Snapshot& s) override {
        seen.push_back({s.sequence, pipeline_.stats().snapshots});
        return {{drive(1, 1.0f)}, {}};
    }
    std::vector<std::pair<std::uint64_t, std::uint64_t>> seen;

   private:
    const perception::Pipeline& pipeline_;
};

// match_packets' frames (four cameras', a referee message now and then, within 5 ms) as
// arrivals: each frame's packets at its first one's time, the last one saying so or not
// (a source that cannot tell where the arrival ends).
std::vector<loop::Packet> frames_as_arrivals(std::vector<loop::Packet> packets, bool last_says_so) {
    constexpr std::int64_t kFrameSpreadNs = 5'000'000;
    std::size_t first = 0;
    for (std::size_t k = 0; k < packets.size(); ++k) {
        if (packets[k].receive_ns - packets[first].receive_ns > kFrameSpreadNs) first = k;
        packets[k].receive_ns = packets[first].receive_ns;
        const bool ends =
            k + 1 == packets.size() || packets[k + 1].receive_ns - packets[first].receive_ns > kFrameSpreadNs;
        packets[k].arrival = ends && last_says_so ? loop::Arrival::Last : loop::Arrival::More;
    }
    return packets;
}

// A loop ticking at 60 Hz whose controller notes what each tick saw.
struct SeeingLoop {
    loop::ManualClock clock;
    perception::Pipeline pipeline{testkit::pipeline_config()};
    Seeing controller{pipeline};
    loop::HostLoop host_loop{{pipeline, clock, &controller}, config_with(1.0 / 60.0)};
};

}  // namespace

TEST(HostLoop, ATickWaitsForTheRestOfItsArrival) {
    const auto packets = frames_as_arrivals(testkit::match_packets(1.0, false), true);
    SeeingLoop l;
    auto& [clock, pipeline, controller, host_loop] = l;
    for (std::size_t i = 0; i < packets.size(); ++i) {
        const std::size_t ticks = controller.seen.size();
        CHECK(host_loop.step(packets[i]).ok());
        // Only the arrival's last packet makes the tick, and nothing is held after it.
        if (packets[i].arrival == loop::Arrival::More) UNSIGNED_LONGS_EQUAL(ticks, controller.seen.size());
        CHECK_FALSE(packets[i].arrival == loop::Arrival::Last && host_loop.holds_tick());
    }
    CHECK(controller.seen.size() >= 55);
    // Each tick saw every frame taken so far: its snapshot is the latest detection's.
    for (const auto& [sequence, taken] : controller.seen) UNSIGNED_LONGS_EQUAL(taken - 1, sequence);
}

TEST(HostLoop, TickingOnEverySnapshotWaitsForNoArrival) {
    loop::ManualClock clock;
    perception::Pipeline pipeline(testkit::pipeline_config());
    Seeing controller(pipeline);
    loop::HostLoop host_loop({pipeline, clock, &controller}, config_with(0.0));
    for (const auto& p : frames_as_arrivals(testkit::match_packets(0.5, false), true)) {
        CHECK(host_loop.step(p).ok());
        CHECK_FALSE(host_loop.holds_tick());
    }
    UNSIGNED_LONGS_EQUAL(host_loop.stats().snapshots, controller.seen.size());
}

TEST(HostLoop, AHeldTickIsMadeBeforeAPacketOfAnotherArrival) {
    // A source that never says where an arrival ends: each tick is made before the first
    // packet of the next, or at finish(), and they are the ticks a source that says so gets.
    auto packets = frames_as_arrivals(testkit::match_packets(1.0, false), false);
    SeeingLoop l;
    auto& [clock, pipeline, controller, host_loop] = l;
    for (std::size_t i = 0; i < packets.size(); ++i) {
        const std::size_t ticks = controller.seen.size();
        CHECK(host_loop.step(packets[i]).ok());
        if (i > 0 && packets[i].receive_ns == packets[i - 1].receive_ns)
            UNSIGNED_LONGS_EQUAL(ticks, controller.seen.size());
    }
    CHECK(host_loop.finish().ok());
    CHECK_FALSE(host_loop.holds_tick());
    CHECK(controller.seen.size() >= 55);
    for (const auto& [sequence, taken] : controller.seen) UNSIGNED_LONGS_EQUAL(taken - 1, sequence);
    SeeingLoop told;
    for (const auto& p : frames_as_arrivals(testkit::match_packets(1.0, false), true))
        CHECK(told.host_loop.step(p).ok());
    CHECK(told.controller.seen == controller.seen);
}

TEST(HostLoop, SnapshotDigestChainsEverySnapshotUnlessSpared) {
    const auto packets = still_robot(0.5);
    std::uint64_t chained = 0xcbf29ce484222325ull;
    for (const bool digest : {true, false}) {
        loop::ManualClock clock;
        perception::Pipeline pipeline(testkit::pipeline_config());
        loop::LoopConfig config = config_with(1.0 / 60.0);
        config.digest_snapshots = digest;
        loop::LoopHooks hooks;
        hooks.on_snapshot = [&](const world::Snapshot& s) {
            if (digest) chained = world::digest(s, chained);
        };
        loop::HostLoop host_loop({pipeline, clock}, config, hooks);
        for (const auto& p : packets) CHECK(host_loop.step(p).ok());
        CHECK(host_loop.stats().snapshots > 20);
        // Spared: the seed, untouched; else the chain over every snapshot.
        const std::uint64_t want = digest ? chained : loop::LoopStats{}.snapshot_digest;
        CHECK(want == host_loop.stats().snapshot_digest);
    }
    CHECK(chained != loop::LoopStats{}.snapshot_digest);
}

TEST(HostLoop, TicksGoOnWhenTheClockJumps) {
    // 60 Hz packets; the host clock jumps back an hour after 0.5 s (a wall clock set back),
    // then forward a day. One tick per packet period all the same, none skipped.
    auto packets = still_robot(1.5);
    for (std::size_t k = 0; k < packets.size(); ++k) {
        if (k >= 30) packets[k].receive_ns -= 3'600'000'000'000;
        if (k >= 60) packets[k].receive_ns += 86'400'000'000'000;
    }
    loop::ManualClock clock;
    perception::Pipeline pipeline(testkit::pipeline_config());
    Fixed controller({drive(3, 1.0f)});
    loop::InProcessSink sink;
    loop::HostLoop host_loop({pipeline, clock, &controller, &sink}, config_with(1.0 / 70.0));
    for (const auto& p : packets) CHECK(host_loop.step(p).ok());
    LONGS_EQUAL(host_loop.stats().snapshots, host_loop.stats().ticks);
    CHECK(host_loop.stats().ticks > 80);
}

TEST(HostLoop, TheBatchIsTheDecisionAsTheRobotsDecodeIt) {
    std::vector<codec::RobotCommand> cmds;
    for (const int id : {9, 2, 14, 0, 5, 7, 11, 3}) cmds.push_back(drive(static_cast<std::uint8_t>(id), 1.0013f));
    cmds.push_back(drive(2, 0.5f));   // a second command for robot 2
    cmds.push_back(drive(16, 0.5f));  // no such robot id on the wire
    codec::RobotCommand nan = drive(6, std::numeric_limits<float>::quiet_NaN());
    cmds.push_back(nan);
    cmds.push_back(drive(12, 9.0f));  // a ninth robot: the frame holds eight
    cmds[1].kick = {codec::KickKind::Chip, 2.0f, codec::KickTrigger::WhenBallSensed, 0.5f};
    cmds[1].vy_mps = 7.0f;  // beyond the wire's 4.094 m/s: saturates
    loop::ManualClock clock(5);
    perception::Pipeline pipeline(testkit::pipeline_config());
    Fixed controller(cmds);
    loop::InProcessSink sink;
    loop::HostLoop host_loop({pipeline, clock, &controller, &sink}, config_with(0.0));
    const auto packets = still_robot(0.2);
    for (const auto& p : packets) CHECK(host_loop.step(p).ok());
    const auto& st = host_loop.stats();
    CHECK(st.ticks > 5);
    LONGS_EQUAL(4 * st.ticks, st.commands_dropped);
    LONGS_EQUAL(st.ticks, st.saturated_fields);
    const auto first = sink.take();
    const auto second = sink.take();
    CHECK(first && second);
    LONGS_EQUAL(testkit::kTeamId, first->frame.team_id);
    LONGS_EQUAL(0, first->frame.sequence);
    LONGS_EQUAL(1, second->frame.sequence);
    LONGS_EQUAL(5, first->sent_ns);  // the clock's time when it left
    LONGS_EQUAL(8, first->frame.robot_count);
    const std::uint8_t ids[] = {0, 2, 3, 5, 7, 9, 11, 14};  // increasing, as on the wire
    for (std::size_t i = 0; i < 8; ++i) LONGS_EQUAL(ids[i], first->frame.robots[i].robot_id);
    DOUBLES_EQUAL(1.002, first->frame.robots[0].vx_mps, 1e-6);  // at wire precision (2 mm/s)
    DOUBLES_EQUAL(4.094, first->frame.robots[1].vy_mps, 1e-5);
    CHECK(first->frame.robots[1].kick.kind == codec::KickKind::Chip);
    LONGS_EQUAL(codec::kCommandFixedBytes + 8 * codec::kRobotCommandBytes, first->size);
    codec::CommandFrame decoded;
    CHECK(codec::decode_command(first->encoded(), decoded) == codec::DecodeError::Ok);
    LONGS_EQUAL(0, first->snapshot_sequence);
    LONGS_EQUAL(1, second->snapshot_sequence);
}

TEST(HostLoop, SentCommandsDriveTheLatencyCompensation) {
    // The robot stands still; the controller commands 2 m/s forward from the first tick.
    // Fed back (sink took them): the next snapshots predict it moving. Refused: standing.
    const auto packets = still_robot(0.3);
    double x_fed = 0.0;
    double x_refused = 0.0;
    for (const bool refuse : {false, true}) {
        loop::ManualClock clock;
        perception::Pipeline pipeline(testkit::pipeline_config());
        Fixed controller({drive(3, 2.0f)});
        loop::InProcessSink sink;
        Refusing refusing;
        loop::CommandSink* out = refuse ? static_cast<loop::CommandSink*>(&refusing) : &sink;
        double x = 0.0;
        loop::LoopHooks hooks;
        hooks.on_snapshot = [&](const world::Snapshot& s) {
            if (!s.ours.empty()) x = s.ours[0].pos_m.x();
        };
        loop::HostLoop host_loop({pipeline, clock, &controller, out}, config_with(0.0), hooks);
        for (const auto& p : packets) {
            clock.set(p.receive_ns);
            CHECK(host_loop.step(p).ok());
        }
        (refuse ? x_refused : x_fed) = x;
        if (refuse) LONGS_EQUAL(host_loop.stats().ticks, host_loop.stats().sink_refused);
    }
    // A command acts 30 ms after it was sent; the snapshot is predicted from the capture
    // (4 ms before sending) to 31 ms after sending. With commands sent every frame for
    // 0.3 s, the robot is predicted to drive at 2 m/s for all of those 35 ms.
    DOUBLES_EQUAL(0.0, x_refused, 1e-3);
    DOUBLES_EQUAL(2.0 * 0.035, x_fed, 1e-3);
}

TEST(HostLoop, TelemetryOfOurTeamGoesIntoTheSnapshots) {
    const auto packets = testkit::match_packets(1.0, true);
    loop::ManualClock clock;
    perception::Pipeline pipeline(testkit::pipeline_config());
    loop::LoopConfig config = config_with(1.0 / 60.0);
    std::optional<world::Snapshot> last;
    loop::LoopHooks hooks;
    hooks.on_snapshot = [&](const world::Snapshot& s) { last = s; };
    loop::HostLoop host_loop({pipeline, clock}, config, hooks);
    std::uint64_t other_team = 0;
    for (const auto& p : packets) {
        if (p.kind == loop::PacketKind::Telemetry && p.bytes[2] != testkit::kTeamId) ++other_team;
        CHECK(host_loop.step(p).ok());
    }
    loop::Packet garbage{packets.back().receive_ns, loop::PacketKind::Telemetry, {1, 2, 3}};
    CHECK(host_loop.step(garbage).ok());
    CHECK(other_team > 0);
    LONGS_EQUAL(other_team + 1, host_loop.stats().telemetry_refused);
    CHECK(last.has_value());
    LONGS_EQUAL(6, last->telemetry.size());
    for (std::uint8_t id = 0; id < 6; ++id) {
        const auto& t = last->telemetry[id];
        LONGS_EQUAL(id, t.id);
        CHECK(t.age_s >= 0.0 && t.age_s < 0.06);  // robots report every 50 ms
        CHECK(*t.battery_V > 15.0 && *t.battery_V <= 16.0);
        DOUBLES_EQUAL(0.98, *t.link_quality, 0.005);
    }
}

TEST(HostLoop, HostileTimesNeitherOverflowNorStopTheLoop) {
    // Found by fuzz_log_reader: receive times anywhere in int64 (a damaged or hostile log).
    auto packets = still_robot(0.1);
    codec::Telemetry t;
    t.team_id = testkit::kTeamId;
    std::vector<std::uint8_t> bytes(codec::kTelemetryFrameBytes);
    (void)codec::encode_telemetry(t, bytes);
    loop::ManualClock clock;
    perception::Pipeline pipeline(testkit::pipeline_config());
    Fixed controller({drive(3, 1.0f)});
    loop::InProcessSink sink;
    std::optional<world::Snapshot> last;
    loop::LoopHooks hooks;
    hooks.on_snapshot = [&](const world::Snapshot& s) { last = s; };
    loop::HostLoop host_loop({pipeline, clock, &controller, &sink}, config_with(1.0 / 60.0), hooks);
    const std::int64_t extremes[] = {std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max(),
                                     std::numeric_limits<std::int64_t>::min() + 1, 0};
    for (std::size_t k = 0; k < packets.size(); ++k) {
        const std::int64_t at = extremes[k % 4];
        CHECK(host_loop.step({at, loop::PacketKind::Telemetry, bytes}).ok());
        packets[k].receive_ns = extremes[(k + 1) % 4];
        CHECK(host_loop.step(packets[k]).ok());
    }
    CHECK(host_loop.stats().ticks > 0);
    CHECK(last && !last->telemetry.empty());
    CHECK(std::isfinite(last->telemetry[0].age_s));
}

TEST_GROUP(Replay){};

TEST(Replay, LogReplaysToTheLiveSnapshotsEveryRun) {
    const auto packets = testkit::match_packets(1.5, true);
    // Live: packets straight into a loop.
    loop::ManualClock clock;
    perception::Pipeline live(testkit::pipeline_config());
    std::vector<std::uint64_t> live_digests;
    std::optional<world::Snapshot> last;
    loop::LoopHooks hooks;
    hooks.on_snapshot = [&](const world::Snapshot& s) {
        live_digests.push_back(world::digest(s));
        last = s;
    };
    loop::HostLoop live_loop({live, clock}, config_with(1.0 / 60.0), hooks);
    for (const auto& p : packets) CHECK(live_loop.step(p).ok());
    CHECK(live_digests.size() > 300);
    LONGS_EQUAL(0, live.stats().referee_refused);
    CHECK(live.stats().vision.refused[static_cast<std::size_t>(vision::DecodeError::NotProtobuf)] > 0);
    // The end of the live run: everybody tracked, in the flipped team frame, playing.
    LONGS_EQUAL(11, last->ours.size());
    LONGS_EQUAL(11, last->theirs.size());
    CHECK(last->flipped);
    CHECK(last->ball.has_value());
    CHECK(last->referee.game.phase == referee::Phase::Running);
    DOUBLES_EQUAL(9.0, last->field.length_m, 1e-9);

    for (const bool gzip : {false, true}) {
        const std::string path = testkit::temp_path(gzip ? ".log.gz" : ".log");
        testkit::write_log(packets, path);
        const auto a = testkit::replay_log(path, nullptr);
        const auto b = testkit::replay_log(path, nullptr);
        std::remove(path.c_str());
        CHECK(a.snapshot_digests == live_digests);
        CHECK(b.snapshot_digests == live_digests);
        CHECK(a.stats.snapshot_digest == live_loop.stats().snapshot_digest);
        LONGS_EQUAL(packets.size() + 1, a.source.records);  // and the index the writer adds
        CHECK(a.source.index_entries.has_value());
        LONGS_EQUAL(packets.size(), *a.source.index_entries);
        CHECK_FALSE(a.source.stop.has_value());
        CHECK(a.source.referee > 0);
        CHECK(a.source.telemetry > 0);
    }
}

// A recorder killed mid-write: what the file holds is replayed, and the source says
// where it was cut. Plain and gzip, cut inside a record and on a record boundary.
TEST(Replay, TruncatedLogReplaysWhatItHoldsAndSaysWhere) {
    const auto packets = testkit::match_packets(1.0, false);
    for (const bool gzip : {false, true}) {
        const std::string path = testkit::temp_path(gzip ? "_cut.log.gz" : "_cut.log");
        testkit::write_log(packets, path);
        const auto size = std::filesystem::file_size(path);
        CHECK(::truncate(path.c_str(), static_cast<off_t>(static_cast<double>(size) * (gzip ? 0.77 : 0.3))) == 0);
        auto reader = log::LogReader::open(std::move(log::open_file_source(path).value()));
        std::remove(path.c_str());
        loop::LogSource source(reader.value(), nullptr);
        loop::ManualClock clock;
        perception::Pipeline pipeline(testkit::pipeline_config());
        loop::HostLoop host_loop({pipeline, clock}, config_with(0.0));
        const auto r = loop::run(source, host_loop);
        CHECK_FALSE(r.ok());
        CHECK(r.error() == loop::RunError::Source);
        const auto& stop = source.stats().stop;
        CHECK(stop.has_value());
        CHECK(stop->error == log::LogError::Truncated);
        STRCMP_CONTAINS("log cut at byte", stop->message.c_str());
        if (gzip) STRCMP_CONTAINS("gzip stream ends early", stop->message.c_str());
        CHECK(source.stats().records > 50);
        CHECK(source.stats().records < packets.size());
        CHECK(host_loop.stats().snapshots > 30);
    }
    // Plain, cut on a record boundary: indistinguishable from a log without an index,
    // so it ends cleanly with every whole record read.
    const std::string path = testkit::temp_path("_boundary.log");
    testkit::write_log(packets, path);
    auto reader = log::LogReader::open(std::move(log::open_file_source(path).value()));
    for (int k = 0; k < 100; ++k) (void)reader.value().next();
    CHECK(::truncate(path.c_str(), static_cast<off_t>(reader.value().offset())) == 0);
    auto cut = log::LogReader::open(std::move(log::open_file_source(path).value()));
    std::remove(path.c_str());
    loop::LogSource source(cut.value(), nullptr);
    loop::ManualClock clock;
    perception::Pipeline pipeline(testkit::pipeline_config());
    loop::HostLoop host_loop({pipeline, clock}, config_with(0.0));
    CHECK(loop::run(source, host_loop).ok());
    LONGS_EQUAL(100, source.stats().records);
    CHECK_FALSE(source.stats().stop.has_value());
}

TEST_GROUP(Pipeline){};

TEST(Pipeline, TakingAPacketThenItsSnapshotGivesOnVisionsSnapshot) {
    const auto packets = still_robot(0.2);
    perception::Pipeline whole(testkit::pipeline_config());
    perception::Pipeline steps(testkit::pipeline_config());
    codec::CommandFrame batch;
    batch.robot_count = 1;
    batch.robots[0] = drive(3, 1.5f);
    for (std::size_t k = 0; k < packets.size(); ++k) {
        const auto a = whole.on_vision(packets[k].receive_ns, packets[k].bytes);
        CHECK(steps.take_vision(packets[k].receive_ns, packets[k].bytes));
        // Every third packet's snapshot asked for: the others' skipped change nothing after.
        if (k % 3 == 2 || k + 1 == packets.size()) {
            const auto b = steps.snapshot();
            CHECK(a != nullptr && b != nullptr);
            UNSIGNED_LONGS_EQUAL(a->sequence, b->sequence);
            CHECK(world::digest(*a) == world::digest(*b));
        }
        if (k == packets.size() / 2) {
            whole.on_commands(packets[k].receive_ns, batch);
            steps.on_commands(packets[k].receive_ns, batch);
        }
    }
    UNSIGNED_LONGS_EQUAL(whole.stats().snapshots, steps.stats().snapshots);
    // Asked for after other input (a held tick after the rest of its arrival): the latest
    // frame's snapshot, with that input in it.
    const auto latest = steps.snapshot();
    CHECK(latest != nullptr && latest->telemetry.empty());
    codec::Telemetry t;
    t.team_id = testkit::kTeamId;
    t.robot_id = 4;
    steps.on_telemetry(packets.back().receive_ns, t);
    const auto after = steps.snapshot();
    CHECK(after != nullptr);
    UNSIGNED_LONGS_EQUAL(latest->sequence, after->sequence);
    LONGS_EQUAL(1, after->telemetry.size());
    UNSIGNED_LONGS_EQUAL(4, after->telemetry[0].id);
    // A packet without a detection frame takes none: the latest stays.
    const std::vector<std::uint8_t> junk{0xff, 0x01, 0x02};
    CHECK_FALSE(steps.take_vision(packets[0].receive_ns, junk));
    const auto still = steps.snapshot();
    CHECK(still != nullptr);
    UNSIGNED_LONGS_EQUAL(latest->sequence, still->sequence);
    // Before any detection frame there is none.
    perception::Pipeline fresh(testkit::pipeline_config());
    CHECK_FALSE(fresh.take_vision(packets[0].receive_ns, junk));
    CHECK(fresh.snapshot() == nullptr);
}

TEST(Pipeline, SnapshotIsPredictedWithOurCommands) {
    const auto packets = still_robot(0.2);
    perception::Pipeline pipeline(testkit::pipeline_config());
    codec::CommandFrame batch;
    batch.robot_count = 1;
    batch.robots[0] = drive(3, 1.0f);
    pipeline.on_commands(0, batch);  // before any vision: no clock yet
    LONGS_EQUAL(1, pipeline.stats().commands_refused);
    std::shared_ptr<const world::Snapshot> s;
    for (std::size_t k = 0; k + 1 < packets.size(); ++k)
        s = pipeline.on_vision(packets[k].receive_ns, packets[k].bytes);
    CHECK(s != nullptr);
    DOUBLES_EQUAL(0.0, s->ours[0].pos_m.x(), 1e-6);
    // A 2 m/s forward command sent with the last frame's receive time.
    const loop::Packet& last = packets.back();
    batch.robots[0] = drive(3, 2.0f);
    pipeline.on_commands(last.receive_ns, batch);
    s = pipeline.on_vision(last.receive_ns, last.bytes);
    const auto& lat = testkit::pipeline_config().tracker.latency;
    // The command acts from t_sent + network + command latency: at the target it has just begun.
    DOUBLES_EQUAL(s->t_capture_s + 0.004 + lat.network_latency_s + lat.command_latency_s, s->t_s, 1e-9);
    DOUBLES_EQUAL(0.0, s->ours[0].pos_m.x(), 1e-3);
    // A command sent 20 ms earlier has been acting for 20 ms at the target.
    perception::Pipeline earlier(testkit::pipeline_config());
    for (std::size_t k = 0; k + 1 < packets.size(); ++k)
        (void)earlier.on_vision(packets[k].receive_ns, packets[k].bytes);
    earlier.on_commands(last.receive_ns - 20'000'000, batch);
    s = earlier.on_vision(last.receive_ns, last.bytes);
    DOUBLES_EQUAL(0.04, s->ours[0].pos_m.x(), 2e-3);
    // A batch with a robot id the tracker cannot hold is refused robot by robot.
    batch.robot_count = 2;
    batch.robots[1] = drive(20, 1.0f);
    earlier.on_commands(last.receive_ns, batch);
    LONGS_EQUAL(1, earlier.stats().commands_refused);
}
