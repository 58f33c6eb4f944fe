// Planner speed: one intercept solve (target <= 20 us) and one route plan among 11 other
// robots and the ball, over seeded random scenarios. The intercept as `rd plan` answers
// (with the trajectory sampled every period) and as the soccer skill calls it (*Solve: the
// meet and the command only). Counters: p50 / p99 / max of single
// calls in this thread's CPU time (a shared machine's preemption left out; the clock read
// itself, measured first, is subtracted).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <vector>

#include "rd/motion/intercept.hpp"
#include "rd/motion/route.hpp"
#include "support/scenarios.hpp"

namespace {

using rd::motion::testing::Random;

constexpr std::size_t kScenarios = 1024;

double cpu_ns() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
}

double clock_overhead_ns() {
    std::vector<double> d;
    for (int i = 0; i < 2001; ++i) {
        const double a = cpu_ns();
        d.push_back(cpu_ns() - a);
    }
    std::sort(d.begin(), d.end());
    return d[d.size() / 2];
}

// Runs `call(i)` over the scenarios in turn.
template <typename F>
void run(benchmark::State& state, F&& call) {
    static const double overhead = clock_overhead_ns();
    std::vector<double> ns;
    ns.reserve(1 << 16);
    std::size_t i = 0;
    for (auto _ : state) {
        const double t0 = cpu_ns();
        call(i++ % kScenarios);
        const double t1 = cpu_ns();
        if (ns.size() < ns.capacity()) ns.push_back(t1 - t0 - overhead);
    }
    std::sort(ns.begin(), ns.end());
    if (!ns.empty()) {
        state.counters["cpu_p50_us"] = ns[ns.size() / 2] * 1e-3;
        state.counters["cpu_p99_us"] = ns[ns.size() * 99 / 100] * 1e-3;
        state.counters["cpu_max_us"] = ns.back() * 1e-3;
    }
}

std::vector<rd::motion::InterceptRequest> intercepts(rd::motion::Method method, bool sample_trajectory = true) {
    Random random(11);
    std::vector<rd::motion::InterceptRequest> out;
    for (std::size_t i = 0; i < kScenarios; ++i) {
        out.push_back(rd::motion::testing::random_scenario(random, method));
        out.back().sample_trajectory = sample_trajectory;
    }
    return out;
}

void BM_InterceptBest(benchmark::State& state) {
    const auto requests = intercepts(rd::motion::Method::Best);
    run(state, [&](std::size_t i) { benchmark::DoNotOptimize(rd::motion::intercept(requests[i])); });
}
BENCHMARK(BM_InterceptBest);

void BM_InterceptPaper(benchmark::State& state) {
    const auto requests = intercepts(rd::motion::Method::Paper);
    run(state, [&](std::size_t i) { benchmark::DoNotOptimize(rd::motion::intercept(requests[i])); });
}
BENCHMARK(BM_InterceptPaper);

void BM_InterceptBestSolve(benchmark::State& state) {
    const auto requests = intercepts(rd::motion::Method::Best, false);
    run(state, [&](std::size_t i) { benchmark::DoNotOptimize(rd::motion::intercept(requests[i])); });
}
BENCHMARK(BM_InterceptBestSolve);

struct RouteScene {
    rd::motion::RouteRequest request;
    std::vector<rd::motion::Obstacle> obstacles;
};

// Our robot, 5 team mates and 6 opponents (a third of them moving), and the ball.
std::vector<RouteScene> route_scenes() {
    Random random(12);
    std::vector<RouteScene> out(kScenarios);
    const auto point = [&] { return Eigen::Vector2d(random.uniform(-4.2, 4.2), random.uniform(-2.8, 2.8)); };
    for (RouteScene& s : out) {
        for (int k = 0; k < 11; ++k) {
            const Eigen::Vector2d v = k % 3 == 0 ? Eigen::Vector2d(random.uniform(-1.5, 1.5), random.uniform(-1.5, 1.5))
                                                 : Eigen::Vector2d(0, 0);
            s.obstacles.push_back({point(), v, 0.09});
        }
        s.request.robot = {point(), {random.uniform(-1, 1), random.uniform(-1, 1)}};
        s.request.to = point();
        s.request.avoid_ball = true;
        s.request.ball.pos = point();
    }
    for (RouteScene& s : out) s.request.obstacles = s.obstacles;
    return out;
}

void BM_RoutePlan12Robots(benchmark::State& state) {
    const auto scenes = route_scenes();
    rd::motion::RoutePlanner planner;
    run(state, [&](std::size_t i) { benchmark::DoNotOptimize(planner.plan(scenes[i].request)); });
}
BENCHMARK(BM_RoutePlan12Robots);

void BM_Trajectory2D(benchmark::State& state) {
    Random random(13);
    std::vector<std::pair<rd::motion::State2D, Eigen::Vector2d>> cases;
    for (std::size_t i = 0; i < kScenarios; ++i) {
        cases.push_back(
            {{{random.uniform(-4, 4), random.uniform(-3, 3)}, {random.uniform(-1, 1), random.uniform(-1, 1)}},
             {random.uniform(-4, 4), random.uniform(-3, 3)}});
    }
    run(state, [&](std::size_t i) {
        benchmark::DoNotOptimize(rd::motion::Trajectory2D::plan(cases[i].first, cases[i].second, {0, 0}, {}));
    });
}
BENCHMARK(BM_Trajectory2D);

}  // namespace

BENCHMARK_MAIN();
