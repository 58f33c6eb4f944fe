// The built-in simulator's speed, simulated seconds per wall second (counter "sim_s/s";
// the target for a 6-vs-6 match with firmware-in-the-loop robots: >= 50):
//   BM_WorldSecond   the field alone: Bullet and 12 robots (firmware + physical model,
//                    both radio channels) stepping one simulated second (no host: the
//                    firmware ticks, its link failsafe holds the wheels);
//   BM_MatchSeconds  a whole short match: the field, SSL-Vision and the referee over UDP,
//                    both teams' host loops (perception, a controller, the Futaba radio),
//                    with the scripted controller on both sides (no play book files).
#include <benchmark/benchmark.h>

#include <memory>

#include "rd/sim/match.hpp"
#include "rd/sim/scripted_opponent.hpp"

namespace {

using namespace rd::sim;

void BM_WorldSecond(benchmark::State& state) {
    WorldConfig c;
    SimWorld world(c);
    for (std::size_t id = 0; id < world.robots_per_team(); ++id) {
        world.place_robot(TeamColor::Yellow, id, {1.0 + 0.3 * static_cast<double>(id), -2.0}, 0.0);
        world.place_robot(TeamColor::Blue, id, {-1.0 - 0.3 * static_cast<double>(id), 2.0}, 3.14);
    }
    world.power_on();
    for (auto _ : state) {
        for (int ms = 0; ms < 1000; ++ms) world.step_ms();
    }
    state.counters["sim_s/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WorldSecond)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_MatchSeconds(benchmark::State& state) {
    const double duration = 20.0;
    double simulated = 0.0;
    for (auto _ : state) {
        MatchConfig mc;
        mc.duration_s = duration;
        mc.game = game_for_duration(duration);
        std::array<TeamSetup, 2> setups;
        for (auto& s : setups) s.controller = std::make_unique<ScriptedOpponent>();
        auto match = Match::create(mc, std::move(setups), TeamColor::Yellow);
        if (!match) {
            state.SkipWithError(match.message().c_str());
            return;
        }
        auto r = match.value()->run();
        if (!r) {
            state.SkipWithError(r.message().c_str());
            return;
        }
        simulated += r.value().simulated_s;
    }
    state.counters["sim_s/s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MatchSeconds)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
