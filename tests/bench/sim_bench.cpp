// The built-in simulator's speed, simulated seconds per wall second (counter "sim_s/s";
// the target for a 6-vs-6 match with firmware-in-the-loop robots: >= 50):
//   BM_WorldSecond   the field alone: Bullet and 12 robots (firmware + physical model,
//                    both radio channels) stepping one simulated second (no host: the
//                    firmware ticks, its link failsafe holds the wheels);
//   BM_MatchSeconds  a whole short match: the field, SSL-Vision and the referee over UDP,
//                    both teams' host loops (perception, a controller, the Futaba radio),
//                    with the scripted controller on both sides (no play book files).
//   BM_CrowdedSecond Bullet alone with all 12 robots pushing into one scrum round the ball
//                    (as the scripted opponent's robots do): robot against robot contacts
//                    every step, the collision tests' cost.
// And the collision tests' innermost piece, a hull's farthest point in a direction
// (counter "calls/s"): BM_RobotHullSupport ours (four points at a time), BM_BulletHullSupport
// Bullet's own loop over the same points (the same answers, robot_hull_test).
#include <benchmark/benchmark.h>
#include <btBulletCollisionCommon.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "rd/sim/match.hpp"
#include "rd/sim/scripted_opponent.hpp"
#include "robot_hull.hpp"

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

void BM_CrowdedSecond(benchmark::State& state) {
    Physics p(division_b(), 12);
    for (std::size_t i = 0; i < 12; ++i) {
        const double a = 2.0 * 3.14159265358979 * static_cast<double>(i) / 12.0;
        p.place_robot(i, {0.25 * std::cos(a), 0.25 * std::sin(a)}, a);
    }
    p.place_ball({0.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
    for (auto _ : state) {
        for (int ms = 0; ms < 1000; ++ms) {
            for (std::size_t i = 0; i < 12; ++i) {
                const PlanarState& r = p.robot(i);
                const Eigen::Vector2d in = -r.pos_m.normalized();
                p.push_robot(i, 20.0 * in, 0.1);
            }
            p.step(1e-3);
        }
    }
    state.counters["sim_s/s"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CrowdedSecond)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

std::vector<btVector3> directions() {
    std::mt19937 rng(3);
    std::normal_distribution<float> n(0.0f, 1.0f);
    std::vector<btVector3> out;
    for (int i = 0; i < 1024; ++i) out.emplace_back(n(rng), n(rng), 0.1f * n(rng));
    return out;
}

void support_calls(benchmark::State& state, const btConvexShape& hull) {
    const std::vector<btVector3> dirs = directions();
    for (auto _ : state) {
        for (const btVector3& d : dirs) benchmark::DoNotOptimize(hull.localGetSupportVertexWithoutMarginNonVirtual(d));
    }
    state.counters["calls/s"] =
        benchmark::Counter(static_cast<double>(state.iterations() * dirs.size()), benchmark::Counter::kIsRate);
}

void BM_RobotHullSupport(benchmark::State& state) {
    const RobotHull hull{RobotBody{}};
    support_calls(state, hull);
}
BENCHMARK(BM_RobotHullSupport);

void BM_BulletHullSupport(benchmark::State& state) {
    const RobotHull ours{RobotBody{}};
    btConvexHullShape hull;
    for (int i = 0; i < ours.getNumPoints(); ++i) hull.addPoint(ours.getUnscaledPoints()[i], false);
    hull.recalcLocalAabb();
    support_calls(state, hull);
}
BENCHMARK(BM_BulletHullSupport);

}  // namespace

BENCHMARK_MAIN();
