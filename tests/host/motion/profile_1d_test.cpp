// 1-D time-optimal profiles: hand-worked cases and properties over random ones.
#include <cmath>

#include "rd/motion/profile_1d.hpp"
#include "support/scenarios.hpp"

// CppUTest last: its leak-detecting new must not reach the standard headers.
#include <CppUTest/TestHarness.h>

using rd::motion::Profile1D;

namespace {

void check_ends(const Profile1D& p, double x1, double v1) {
    const auto end = p.at(p.duration());
    DOUBLES_EQUAL(x1, end.pos, 1e-9);
    DOUBLES_EQUAL(v1, end.vel, 1e-9);
    // The segments themselves (not only the stored end) reach it.
    const auto before = p.at(p.duration() * (1 - 1e-12));
    DOUBLES_EQUAL(x1, before.pos, 1e-6);
    DOUBLES_EQUAL(v1, before.vel, 1e-6);
}

}  // namespace

TEST_GROUP(Profile1D){};

TEST(Profile1D, RestToRestTriangle) {
    const Profile1D p = Profile1D::plan(0, 0, 1, 0, 2, 3, 3);
    DOUBLES_EQUAL(2 * std::sqrt(1.0 / 3.0), p.duration(), 1e-12);  // peak sqrt(3) < 2
    check_ends(p, 1, 0);
    DOUBLES_EQUAL(3, p.accel_at(0.1), 0);
    DOUBLES_EQUAL(-3, p.accel_at(p.duration() - 0.1), 0);
}

TEST(Profile1D, RestToRestTrapezoid) {
    const Profile1D p = Profile1D::plan(1, 0, -3, 0, 2, 3, 3);  // 4 m back: cruise at -2
    DOUBLES_EQUAL(4.0 / 2 + 2.0 / 3, p.duration(), 1e-12);
    DOUBLES_EQUAL(-2, p.at(1.0).vel, 1e-12);
    check_ends(p, -3, 0);
}

TEST(Profile1D, AsymmetricLimitsUseAccelSpeedingUpAndDecelSlowingDown) {
    // v_p^2/(2*2) + v_p^2/(2*4) = 3  ->  v_p = sqrt(8); T = v_p/2 + v_p/4.
    const Profile1D p = Profile1D::plan(0, 0, 3, 0, 10, 2, 4);
    DOUBLES_EQUAL(std::sqrt(8.0) * 0.75, p.duration(), 1e-12);
    DOUBLES_EQUAL(2, p.accel_at(0.5), 0);
    DOUBLES_EQUAL(-4, p.accel_at(p.duration() - 0.1), 0);
    check_ends(p, 3, 0);
}

TEST(Profile1D, OvershootsAndComesBackWhenTooFastToStop) {
    // Stopping from 2 m/s takes 2/3 s and 2/3 m; then 0.5667 m back, rest to rest.
    const Profile1D p = Profile1D::plan(0, 2, 0.1, 0, 2, 3, 3);
    DOUBLES_EQUAL(2.0 / 3 + 2 * std::sqrt((2.0 / 3 - 0.1) / 3), p.duration(), 1e-12);
    DOUBLES_EQUAL(2.0 / 3, p.at(2.0 / 3).pos, 1e-12);
    check_ends(p, 0.1, 0);
}

TEST(Profile1D, StartAboveTheSpeedLimitBrakesToItFirst) {
    const Profile1D p = Profile1D::plan(0, 3, 10, 0, 2, 3, 3);
    // 3 -> 2 in 1/3 s (0.8333 m), 2 -> 0 in 2/3 s (0.6667 m), cruise the rest at 2 m/s.
    DOUBLES_EQUAL(1.0 / 3 + (10 - 1.5) / 2 + 2.0 / 3, p.duration(), 1e-12);
    DOUBLES_EQUAL(-3, p.accel_at(0.1), 0);
    check_ends(p, 10, 0);
}

TEST(Profile1D, EndVelocityCrossingZeroSplitsTheRamp) {
    // From +1 to -1 m/s with no net displacement: 1/3 s braking, 1/3 s speeding up backwards.
    const Profile1D p = Profile1D::plan(0, 1, 0, -1, 2, 3, 3);
    DOUBLES_EQUAL(2.0 / 3, p.duration(), 1e-12);
    check_ends(p, 0, -1);
}

TEST(Profile1D, EndVelocityIsClampedToTheLimit) {
    const Profile1D p = Profile1D::plan(0, 0, 5, 3, 2, 3, 3);
    DOUBLES_EQUAL(2, p.end().vel, 0);
}

TEST(Profile1D, AfterTheEndMovesOnAtTheEndVelocity) {
    const Profile1D p = Profile1D::plan(0, 0, 1, 1, 2, 3, 3);
    const auto s = p.at(p.duration() + 0.5);
    DOUBLES_EQUAL(1.5, s.pos, 1e-9);
    DOUBLES_EQUAL(1, s.vel, 1e-12);
    DOUBLES_EQUAL(0, p.at(-1).pos, 0);
}

TEST(Profile1D, RandomProfilesEndRightWithinTheirLimitsAndBeatEveryOtherPeak) {
    rd::motion::testing::Random random(7);
    int stretched_ok = 0;
    constexpr int kCases = 20000;
    for (int i = 0; i < kCases; ++i) {
        const double v_max = random.uniform(0.5, 3), accel = random.uniform(0.5, 5), decel = random.uniform(0.5, 5);
        const double v0 = random.uniform(-1.3, 1.3) * v_max, v1 = random.uniform(-1, 1) * v_max;
        const double x1 = random.uniform(-5, 5);
        const Profile1D p = Profile1D::plan(0, v0, x1, v1, v_max, accel, decel);
        check_ends(p, x1, v1);
        for (double t = 0; t < p.duration(); t += p.duration() / 50) {
            const auto s = p.at(t);
            CHECK(std::abs(s.vel) <= std::max(v_max, std::abs(v0)) + 1e-9);
            const double a = p.accel_at(t);
            const bool speeding_up = a * s.vel > 0;
            if (a != 0) DOUBLES_EQUAL(speeding_up ? accel : decel, std::abs(a), 1e-12);
        }
        // A longer duration is met exactly (when a lower cruise velocity allows it); a shorter
        // one than the optimum never.
        Profile1D stretched;
        if (Profile1D::plan_with_duration(0, v0, x1, v1, v_max, accel, decel, p.duration() * 1.3 + 0.1, stretched)) {
            ++stretched_ok;
            DOUBLES_EQUAL(p.duration() * 1.3 + 0.1, stretched.duration(), 1e-6);
            check_ends(stretched, x1, v1);
        }
        CHECK_FALSE(
            Profile1D::plan_with_duration(0, v0, x1, v1, v_max, accel, decel, p.duration() * 0.9 - 1e-3, stretched));
    }
    CHECK(stretched_ok > kCases * 8 / 10);
}

TEST(Profile1D, PlanWithDurationWaitsWhenAlreadyThere) {
    Profile1D p;
    CHECK(Profile1D::plan_with_duration(2, 0, 2, 0, 2, 3, 3, 1.5, p));
    DOUBLES_EQUAL(1.5, p.duration(), 0);
    DOUBLES_EQUAL(2, p.at(1).pos, 0);
}
