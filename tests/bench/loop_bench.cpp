// What the host loop adds per frame to perception, for a match of 2 x 11 robots and a
// ball seen by 4 cameras over the quadrants (one camera packet per step):
//   BM_PipelineOnly       Pipeline::on_vision alone (the baseline)
//   BM_LoopPerception     HostLoop::step without a controller (+ snapshot digest, publish)
//   BM_LoopTick           HostLoop::step with a controller on every snapshot: + the command
//                         frame for 6 robots (encode, decode), the sink, the feedback to the
//                         latency compensation. The controller returns a fixed decision, so
//                         its own cost is not counted.
//   BM_LoopTickPerFrame   as in rd sim: a tick a frame (the default period), nobody else
//                         reading snapshots (no store, no digest): the other cameras'
//                         packets only tracked, their snapshots never built
//   BM_LoopTickRecording  the same, recording everything to a gzip SSL log (live --record):
//                         /0 in the loop's thread, /1 in a thread of its own (what rd does)
//   BM_SnapshotDigest / BM_SnapshotJson: the field walk over one snapshot (22 robots, telemetry)
// Each reports the median and p99 of single iterations (p50_us, p99_us).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "bench_packets.hpp"
#include "rd/loop/host_loop.hpp"
#include "rd/loop/recorder.hpp"
#include "rd/world/digest.hpp"
#include "rd/world/snapshot_json.hpp"

namespace {

using namespace rd;

constexpr double kSeconds = 50.0;  // enough frames that times never run backwards

const std::vector<loop::Packet>& packets() {
    static const std::vector<loop::Packet> all = bench::match_packets(kSeconds);
    return all;
}

class FixedDecision final : public soccer::Controller {
   public:
    FixedDecision() {
        for (std::uint8_t id = 0; id < 6; ++id) {
            codec::RobotCommand c;
            c.robot_id = id;
            c.vx_mps = 1.0f + 0.1f * id;
            c.vy_mps = -0.5f;
            c.omega_radps = 2.0f;
            c.dribbler_radps = id == 0 ? 300.0f : 0.0f;
            c.kick = {id == 0 ? codec::KickKind::Straight : codec::KickKind::None, 4.0f,
                      codec::KickTrigger::WhenBallSensed, 0.5f};
            c.charge_enable = true;
            decision_.commands.push_back(c);
        }
    }
    soccer::Decision tick(const world::Snapshot&) override { return decision_; }

   private:
    soccer::Decision decision_;
};

void report_percentiles(benchmark::State& state, std::vector<double>& us) {
    if (us.empty()) return;
    std::sort(us.begin(), us.end());
    state.counters["p50_us"] = us[us.size() / 2];
    state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
}

// Times `one(packet)` per iteration over the pre-built packets.
template <typename F>
void run(benchmark::State& state, F&& one) {
    const auto& all = packets();
    std::vector<double> us;
    us.reserve(all.size());
    std::size_t next = 0;
    for (auto _ : state) {
        if (next >= all.size()) {
            state.SkipWithError("ran out of pre-built packets");
            break;
        }
        const auto t0 = std::chrono::steady_clock::now();
        one(all[next++]);
        const auto t1 = std::chrono::steady_clock::now();
        us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    report_percentiles(state, us);
}

loop::LoopConfig every_snapshot() {
    loop::LoopConfig c;
    c.tick_period_s = 0.0;
    return c;
}

void BM_PipelineOnly(benchmark::State& state) {
    perception::Pipeline pipeline;
    run(state, [&](const loop::Packet& p) { benchmark::DoNotOptimize(pipeline.on_vision(p.receive_ns, p.bytes)); });
}
BENCHMARK(BM_PipelineOnly)->Iterations(10000)->Unit(benchmark::kMicrosecond);

void BM_LoopPerception(benchmark::State& state) {
    perception::Pipeline pipeline;
    loop::ManualClock clock;
    world::WorldStore store;
    loop::HostLoop host_loop({pipeline, clock, nullptr, nullptr, nullptr, &store}, every_snapshot());
    run(state, [&](const loop::Packet& p) {
        clock.set(p.receive_ns);
        benchmark::DoNotOptimize(host_loop.step(p));
    });
}
BENCHMARK(BM_LoopPerception)->Iterations(10000)->Unit(benchmark::kMicrosecond);

void BM_LoopTick(benchmark::State& state) {
    perception::Pipeline pipeline;
    loop::ManualClock clock;
    world::WorldStore store;
    FixedDecision controller;
    loop::InProcessSink sink(64);
    loop::HostLoop host_loop({pipeline, clock, &controller, &sink, nullptr, &store}, every_snapshot());
    run(state, [&](const loop::Packet& p) {
        clock.set(p.receive_ns + 200'000);
        benchmark::DoNotOptimize(host_loop.step(p));
    });
    if (host_loop.stats().ticks == 0 || host_loop.stats().commands_dropped != 0) state.SkipWithError("no ticks");
    state.counters["ticks"] = static_cast<double>(host_loop.stats().ticks);
}
BENCHMARK(BM_LoopTick)->Iterations(10000)->Unit(benchmark::kMicrosecond);

void BM_LoopTickPerFrame(benchmark::State& state) {
    perception::Pipeline pipeline;
    loop::ManualClock clock;
    FixedDecision controller;
    loop::InProcessSink sink(64);
    loop::LoopConfig c;
    c.digest_snapshots = false;
    loop::HostLoop host_loop({pipeline, clock, &controller, &sink, nullptr, nullptr}, c);
    run(state, [&](const loop::Packet& p) {
        clock.set(p.receive_ns + 200'000);
        benchmark::DoNotOptimize(host_loop.step(p));
    });
    if (host_loop.stats().ticks == 0) state.SkipWithError("no ticks");
    state.counters["ticks"] = static_cast<double>(host_loop.stats().ticks);
}
BENCHMARK(BM_LoopTickPerFrame)->Iterations(10000)->Unit(benchmark::kMicrosecond);

void BM_LoopTickRecording(benchmark::State& state) {
    const std::string path = "/tmp/rd_loop_bench_" + std::to_string(::getpid()) + ".log.gz";
    auto writer = log::LogWriter::create(path);
    if (!writer) {
        state.SkipWithError("cannot create the log");
        return;
    }
    std::unique_ptr<loop::Recorder> recorder;
    if (state.range(0) == 0) {
        recorder = std::make_unique<loop::DirectRecorder>(std::move(writer.value()));
    } else {
        recorder = std::make_unique<loop::ThreadedRecorder>(std::move(writer.value()));
    }
    perception::Pipeline pipeline;
    loop::ManualClock clock;
    FixedDecision controller;
    loop::InProcessSink sink(64);
    loop::HostLoop host_loop({pipeline, clock, &controller, &sink, recorder.get()}, every_snapshot());
    run(state, [&](const loop::Packet& p) {
        clock.set(p.receive_ns + 200'000);
        benchmark::DoNotOptimize(host_loop.step(p));
    });
    if (!recorder->close()) state.SkipWithError("recording failed");
    std::remove(path.c_str());
}
BENCHMARK(BM_LoopTickRecording)->Arg(0)->Arg(1)->Iterations(10000)->Unit(benchmark::kMicrosecond);

world::Snapshot busy_snapshot() {
    perception::Pipeline pipeline;
    std::shared_ptr<const world::Snapshot> s;
    for (std::size_t k = 0; k < 200; ++k) {
        if (auto next = pipeline.on_vision(packets()[k].receive_ns, packets()[k].bytes)) s = next;
    }
    for (std::uint8_t id = 0; id < 6; ++id) {
        codec::Telemetry t;
        t.robot_id = id;
        pipeline.on_telemetry(packets()[200].receive_ns, t);
    }
    return *pipeline.on_vision(packets()[200].receive_ns, packets()[200].bytes);
}

void BM_SnapshotDigest(benchmark::State& state) {
    const world::Snapshot s = busy_snapshot();
    std::vector<double> us;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(world::digest(s));
        us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    }
    report_percentiles(state, us);
    state.counters["robots"] = static_cast<double>(s.ours.size() + s.theirs.size());
}
BENCHMARK(BM_SnapshotDigest)->Iterations(10000)->Unit(benchmark::kMicrosecond);

void BM_SnapshotJson(benchmark::State& state) {
    const world::Snapshot s = busy_snapshot();
    std::vector<double> us;
    std::size_t bytes = 0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        const std::string json = world::to_json(s);
        us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
        bytes = json.size();
    }
    report_percentiles(state, us);
    state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_SnapshotJson)->Iterations(10000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
