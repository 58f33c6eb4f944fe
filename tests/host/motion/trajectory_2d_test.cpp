// 2-D trajectories: both axes arrive together, the 2-D limits hold, the split beats 45°.
#include <cmath>
#include <numbers>

#include "rd/motion/trajectory_2d.hpp"
#include "support/scenarios.hpp"

// CppUTest last: its leak-detecting new must not reach the standard headers.
#include <CppUTest/TestHarness.h>

using rd::motion::Limits;
using rd::motion::State2D;
using rd::motion::Trajectory2D;

namespace {

void check_limits(const Trajectory2D& t, const State2D& from, const Limits& l) {
    for (double s = 0; s <= t.duration(); s += t.duration() / 64 + 1e-9) {
        CHECK(t.at(s).vel.norm() <= std::max(l.v_max_mps, from.vel.norm()) * (1 + 1e-9) + 1e-12);
        CHECK(t.accel_at(s).norm() <= std::max(l.accel_mps2, l.decel_mps2) * (1 + 1e-9));
    }
}

}  // namespace

TEST_GROUP(Trajectory2D){};

TEST(Trajectory2D, StraightAlongAnAxisUsesTheWholeLimits) {
    const Trajectory2D t = Trajectory2D::plan({{0, 0}, {0, 0}}, {4, 0}, {0, 0}, {2, 3, 3});
    DOUBLES_EQUAL(4.0 / 2 + 2.0 / 3, t.duration(), 1e-9);
}

TEST(Trajectory2D, DiagonalRestToRestMatchesTheStraightLineProfile) {
    // Along the diagonal the equal split is the best one: 4 m at 2 m/s, 3 m/s^2.
    const Eigen::Vector2d to = Eigen::Vector2d(1, 1).normalized() * 4;
    const Trajectory2D t = Trajectory2D::plan({{0, 0}, {0, 0}}, to, {0, 0}, {2, 3, 3});
    DOUBLES_EQUAL(4.0 / 2 + 2.0 / 3, t.duration(), 1e-6);
    CHECK(t.synchronized());
    DOUBLES_EQUAL(t.first_axis().duration(), t.second_axis().duration(), 1e-6);
}

TEST(Trajectory2D, RandomPlansArriveTogetherWithinTheLimits) {
    rd::motion::testing::Random random(3);
    const Limits l{2, 3, 3};
    int synced = 0;
    constexpr int kCases = 2000;
    for (int i = 0; i < kCases; ++i) {
        const State2D from{{random.uniform(-4, 4), random.uniform(-3, 3)},
                           {random.uniform(-1.4, 1.4), random.uniform(-1.4, 1.4)}};
        const Eigen::Vector2d to(random.uniform(-4, 4), random.uniform(-3, 3));
        const Eigen::Vector2d to_vel =
            i % 2 ? Eigen::Vector2d(random.uniform(-1.3, 1.3), random.uniform(-1.3, 1.3)) : Eigen::Vector2d(0, 0);
        const Trajectory2D t = Trajectory2D::plan(from, to, to_vel, l);
        check_limits(t, from, l);
        if (!t.synchronized()) continue;
        ++synced;
        const State2D end = t.at(t.duration());
        CHECK((end.pos - to).norm() < 1e-5);
        CHECK((end.vel - to_vel).norm() < 1e-5);
        // Never slower than the paper's fixed split (45° in the same frame) where that split
        // keeps |v| <= v_max and the planner stays in this frame (the velocities fit it).
        const double bx = std::max(std::abs(from.vel.x()), std::abs(to_vel.x()));
        const double by = std::max(std::abs(from.vel.y()), std::abs(to_vel.y()));
        if (std::hypot(bx, by) > 2) continue;
        const double c = std::numbers::sqrt2 / 2;
        const auto axis = [&](int k) {
            return rd::motion::Profile1D::plan(0, from.vel[k], to[k] - from.pos[k], to_vel[k], 2 * c, 3 * c, 3 * c)
                .duration();
        };
        CHECK(t.duration() <= std::max(axis(0), axis(1)) + 1e-6);
    }
    CHECK(synced > kCases * 95 / 100);
}

TEST(Trajectory2D, StartAboveTheShareOfAnAxisKeepsTheSpeedLimit) {
    // Moving 1.9 m/s along y, going far along x: an axis split that gave y less than its
    // speed would let |v| pass 2 m/s while y brakes.
    const State2D from{{0, 0}, {0.2, 1.9}};
    const Limits l{2, 3, 3};
    const Trajectory2D t = Trajectory2D::plan(from, {4, 0.5}, {0, 0}, l);
    check_limits(t, from, l);
    CHECK((t.at(t.duration()).pos - Eigen::Vector2d(4, 0.5)).norm() < 1e-5);
}

TEST(Trajectory2D, PlanWithDurationTakesExactlyThatLong) {
    Trajectory2D t;
    const State2D from{{0, 0}, {0.5, 0}};
    CHECK(Trajectory2D::plan_with_duration(from, {1, 1}, {0.3, 0.3}, {2, 3, 3}, 0, 3.0, t));
    DOUBLES_EQUAL(3.0, t.duration(), 1e-6);
    CHECK((t.at(3.0).pos - Eigen::Vector2d(1, 1)).norm() < 1e-6);
    CHECK((t.at(3.0).vel - Eigen::Vector2d(0.3, 0.3)).norm() < 1e-6);
    check_limits(t, from, {2, 3, 3});
    CHECK_FALSE(Trajectory2D::plan_with_duration(from, {1, 1}, {0.3, 0.3}, {2, 3, 3}, 0, 0.5, t));
}

// The intercept searches a goal's splits once (two frames side by side) and plans from them:
// the same splits, times and plans as asking by frame angle, and the fastest plan right at
// its time.
TEST(Trajectory2D, SearchedSplitsPlanAsTheirFrames) {
    rd::motion::testing::Random random(4);
    const Limits l{2, 3, 3};
    for (int i = 0; i < 2000; ++i) {
        const State2D from{{random.uniform(-4, 4), random.uniform(-3, 3)},
                           {random.uniform(-2.2, 2.2), random.uniform(-2.2, 2.2)}};
        const Eigen::Vector2d to(random.uniform(-4, 4), random.uniform(-3, 3));
        const Eigen::Vector2d to_vel(random.uniform(-1.5, 1.5), random.uniform(-1.5, 1.5));
        const double frame_a = random.uniform(-3.2, 3.2), frame_b = random.uniform(-3.2, 3.2);
        const auto both = Trajectory2D::search_both(from, to, to_vel, l, frame_a, frame_b);
        for (std::size_t k = 0; k < both.size(); ++k) {
            const double frame = k == 0 ? frame_a : frame_b;
            const Trajectory2D::Split alone = Trajectory2D::search(from, to, to_vel, l, frame);
            CHECK_EQUAL(alone.alpha, both[k].alpha);
            CHECK_EQUAL(alone.first, both[k].first);
            CHECK_EQUAL(alone.second, both[k].second);
            CHECK_EQUAL(Trajectory2D::min_duration(from, to, to_vel, l, frame), alone.slower());
            // Within a microsecond of the fastest time the plan is the fastest one (a plan
            // skipped as too slow would fail here).
            const Trajectory2D fastest = Trajectory2D::plan_in_frame(from, to, to_vel, l, frame);
            for (const double extra : {-0.9e-6, 0.0, 0.9e-6}) {
                Trajectory2D near;
                CHECK_EQUAL(fastest.synchronized(), Trajectory2D::plan_with_duration(from, to, to_vel, l, alone,
                                                                                     fastest.duration() + extra, near));
                if (fastest.synchronized()) CHECK_EQUAL(fastest.duration(), near.duration());
            }
            for (const double extra : {-1e-3, -1.5e-6, -0.5e-6, 0.0, 0.5e-6, 0.4}) {
                const double duration = alone.slower() + extra;
                Trajectory2D by_frame, by_split;
                const bool ok = Trajectory2D::plan_with_duration(from, to, to_vel, l, frame, duration, by_frame);
                CHECK_EQUAL(ok, Trajectory2D::plan_with_duration(from, to, to_vel, l, alone, duration, by_split));
                if (!ok) continue;
                CHECK_EQUAL(by_frame.duration(), by_split.duration());
                CHECK(by_frame.at(0.5 * duration).pos == by_split.at(0.5 * duration).pos);
            }
        }
    }
}

TEST(Trajectory2D, SampleEveryEndsExactlyAtT) {
    const Trajectory2D t = Trajectory2D::plan({{0, 0}, {0, 0}}, {1, 0}, {0, 0}, {2, 3, 3});
    const auto samples = rd::motion::sample_every(t, t.duration(), 0.1);
    DOUBLES_EQUAL(0, samples.front()[0], 0);
    DOUBLES_EQUAL(t.duration(), samples.back()[0], 0);
    DOUBLES_EQUAL(1, samples.back()[1], 1e-9);
    CHECK_EQUAL(static_cast<std::size_t>(std::ceil(t.duration() / 0.1)) + 1, samples.size());
}

TEST(Trajectory2D, HeadingTurnsTheShortWayAround) {
    // From 170° to -170°: 20° counter-clockwise, not 340° clockwise.
    const double deg = std::numbers::pi / 180;
    const rd::motion::HeadingPlan h = rd::motion::plan_heading(170 * deg, 0, -170 * deg, {6, 20}, 1.0 / 60);
    CHECK(h.omega_cmd_radps > 0);
    DOUBLES_EQUAL(2 * std::sqrt(20 * deg / 20), h.duration_s, 1e-9);
    DOUBLES_EQUAL(std::numbers::pi, rd::motion::wrap_angle(-std::numbers::pi), 1e-15);
}
