// Per-frame cost of the soccer module: one Engine::tick (play selection, role
// assignment, every robot's skill under the game-state rules, and a route per robot) for
// 6 of ours against 6 of theirs, over a recorded sequence of a running game (the engine
// playing on the kinematic test field, their robots chasing the ball) and of a stop.
// Besides Google Benchmark's mean: the median and p99 of single frames, in wall time
// (p50_us, p99_us) and in this thread's CPU time (cpu_p50_us, cpu_p99_us: a shared
// machine's preemption left out).
// And the largest single piece of a frame, the goal's widest opening as seen from a spot
// (BM_WidestOpening: the open-spot ranking's grid of spots, six blockers; calls/s).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <random>
#include <vector>

#include "kinematic_world.hpp"
#include "rd/soccer/engine.hpp"
#include "rd/soccer/field.hpp"
#include "rd/soccer/geometry.hpp"

namespace {

using namespace rd;
using soccer::test::KinematicWorld;
using soccer::test::Scene;

const soccer::Playbook& book() {
    static const soccer::Playbook b = soccer::load_playbook(RD_PLAYBOOK_DIR);
    return b;
}

// Their robots run at the ball (the rest of the world is the kinematic field).
void chase(KinematicWorld& w) {
    auto& s = w.scene().edit();
    for (auto& r : s.theirs) {
        const Eigen::Vector2d to = s.ball->pos_m - r.pos_m;
        const Eigen::Vector2d v = to.norm() > 0.2 ? Eigen::Vector2d(to.normalized() * 1.2) : Eigen::Vector2d::Zero();
        r.vel_mps = v;
        r.pos_m += v * KinematicWorld::kPeriod_s;
    }
}

std::vector<world::Snapshot> record(referee::Phase phase, int frames) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> x(-4.0, 4.0), y(-2.8, 2.8);
    Scene scene;
    scene.keeper(0).ours(0, -4.2, 0.0).phase(phase).ball(0.3, 0.2);
    for (std::uint8_t id = 1; id < 6; ++id) scene.ours(id, x(rng), y(rng));
    for (std::uint8_t id = 0; id < 6; ++id) scene.theirs(id, x(rng), y(rng));
    KinematicWorld w(scene);
    w.script = chase;
    soccer::Engine engine(book(), {});
    std::vector<world::Snapshot> out;
    out.reserve(static_cast<std::size_t>(frames));
    for (int i = 0; i < frames; ++i) {
        out.push_back(w.snapshot());
        w.step(engine.tick(w.snapshot()).commands);
    }
    return out;
}

double cpu_us() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

double percentile(std::vector<double>& v, std::size_t per_cent) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, v.size() * per_cent / 100)];
}

void run(benchmark::State& state, const std::vector<world::Snapshot>& frames) {
    soccer::Engine engine(book(), {});
    std::vector<double> us, cpu;
    std::size_t next = 0;
    std::size_t commands = 0;
    for (auto _ : state) {
        const double c0 = cpu_us();
        const auto t0 = std::chrono::steady_clock::now();
        const soccer::Decision d = engine.tick(frames[next]);
        const auto t1 = std::chrono::steady_clock::now();
        cpu.push_back(cpu_us() - c0);
        benchmark::DoNotOptimize(d);
        commands += d.commands.size();
        us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
        if (++next == frames.size()) next = 0;
    }
    if (!us.empty()) {
        state.counters["p50_us"] = percentile(us, 50);
        state.counters["p99_us"] = percentile(us, 99);
        state.counters["cpu_p50_us"] = percentile(cpu, 50);
        state.counters["cpu_p99_us"] = percentile(cpu, 99);
        state.counters["commands_per_frame"] = static_cast<double>(commands) / static_cast<double>(us.size());
    }
}

void BM_SoccerFrameRunning6v6(benchmark::State& state) {
    static const auto frames = record(referee::Phase::Running, 3000);
    run(state, frames);
}
BENCHMARK(BM_SoccerFrameRunning6v6)->Unit(benchmark::kMicrosecond);

void BM_SoccerFrameStop6v6(benchmark::State& state) {
    static const auto frames = record(referee::Phase::Stop, 600);
    run(state, frames);
}
BENCHMARK(BM_SoccerFrameStop6v6)->Unit(benchmark::kMicrosecond);

void BM_WidestOpening(benchmark::State& state) {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> x(-0.5, 4.0), y(-2.5, 2.5);
    std::vector<soccer::Circle> them;
    for (int i = 0; i < 6; ++i) them.push_back({{x(rng), y(rng)}, soccer::kRobotRadius_m});
    std::vector<Eigen::Vector2d> spots;
    for (double sx = -0.5; sx <= 4.0; sx += 0.5)
        for (double sy = -2.5; sy <= 2.5 + 1e-9; sy += 0.5) spots.emplace_back(sx, sy);
    const Eigen::Vector2d a(4.5, -0.5), b(4.5, 0.5);
    for (auto _ : state)
        for (const Eigen::Vector2d& p : spots) benchmark::DoNotOptimize(soccer::widest_opening(p, a, b, them));
    state.counters["calls/s"] =
        benchmark::Counter(static_cast<double>(state.iterations() * spots.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WidestOpening)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
