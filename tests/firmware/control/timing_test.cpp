#include "control/timing.hpp"

#include <CppUTest/TestHarness.h>

using rd::fw::HeldFor;
using rd::fw::timed_out;

TEST_GROUP(Timing){};

TEST(Timing, TimedOutAtExactlyTheTimeoutNotBefore) {
    CHECK_FALSE(timed_out(1'249'999u, 1'000'000u, 250));
    CHECK(timed_out(1'250'000u, 1'000'000u, 250));
    CHECK(timed_out(5'000'000u, 1'000'000u, 250));
    CHECK(timed_out(7u, 7u, 0));  // a zero timeout has always passed
}

TEST(Timing, TimedOutInMicroseconds) {
    CHECK_FALSE(rd::fw::timed_out_us(1'000'259u, 1'000'000u, 260));
    CHECK(rd::fw::timed_out_us(1'000'260u, 1'000'000u, 260));
}

TEST(Timing, TimedOutAcrossTheClockWrap) {
    const rd::hal::Micros since = 0xFFFF'FF00u;      // 256 us before the wrap
    CHECK_FALSE(timed_out(0x0000'0100u, since, 1));  // 512 us later
    CHECK(timed_out(0x0000'02E8u, since, 1));        // 1000 us later
}

TEST(Timing, HeldForCountsFromTheFirstStepOfTheRun) {
    HeldFor held;
    CHECK_FALSE(held.update(true, 10'000u, 5));
    CHECK(held.holding());
    CHECK_FALSE(held.update(true, 14'999u, 5));
    CHECK(held.update(true, 15'000u, 5));
    CHECK(held.update(true, 90'000u, 5));
}

TEST(Timing, HeldForStartsOverAfterABreak) {
    HeldFor held;
    CHECK_FALSE(held.update(true, 0u, 5));
    CHECK_FALSE(held.update(false, 4'000u, 5));
    CHECK_FALSE(held.holding());
    CHECK_FALSE(held.update(true, 6'000u, 5));  // 6 ms after the first start, 0 after the restart
    CHECK_FALSE(held.update(true, 10'999u, 5));
    CHECK(held.update(true, 11'000u, 5));
}

TEST(Timing, HeldForNeverReportsAConditionThatDoesNotHoldNow) {
    HeldFor held;
    CHECK_FALSE(held.update(false, 0u, 0));
    CHECK(held.update(true, 1u, 0));
    CHECK_FALSE(held.update(false, 100'000u, 0));
}
