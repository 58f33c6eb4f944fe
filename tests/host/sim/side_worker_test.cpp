// The side worker runs each job exactly once, by whichever thread comes to it first, and
// returns only when both parts are done: what either part wrote is there afterwards.
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "rd/sim/side_worker.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

TEST_GROUP(SideWorker){};

TEST(SideWorker, EachJobRunsOnceAndBothPartsAreDoneOnReturn) {
    rd::sim::SideWorker side;
    std::vector<int> mine(3000, 0), theirs(3000, 0);
    std::atomic<int> runs{0};
    for (std::size_t i = 0; i < mine.size(); ++i) {
        const int input = static_cast<int>(i);  // written before: the job sees it
        // Now the caller's part is the longer one (the worker takes its job), now the
        // worker's (the caller watches for it): the job is run either way, once.
        const auto spin = std::chrono::microseconds(i % 3 == 0 ? 30 : 0);
        side.run_beside(
            [&] {
                theirs[i] = input + 1;
                runs.fetch_add(1);
                if (i % 3 == 1) std::this_thread::sleep_for(std::chrono::microseconds(30));
            },
            [&] {
                const auto until = std::chrono::steady_clock::now() + spin;
                while (std::chrono::steady_clock::now() < until) {}
                mine[i] = input + 2;
            });
        LONGS_EQUAL(input + 1, theirs[i]);
        LONGS_EQUAL(input + 2, mine[i]);
    }
    LONGS_EQUAL(3000, runs.load());
}

TEST(SideWorker, ComesBackAfterSleepingBetweenJobs) {
    rd::sim::SideWorker side;
    int done = 0;
    for (int i = 0; i < 5; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));  // long past its watch: asleep
        side.run_beside([&] { ++done; }, [] {});
    }
    LONGS_EQUAL(5, done);
}

// Told when the next job comes, the worker naps until shortly before it and watches for it;
// a job sooner than said (it is still napping), much later (it has gone to sleep) or at
// once (the time already past) is run all the same, exactly once, and both parts are done.
TEST(SideWorker, RunsEachJobWhateverTheTimeItWasToldOfTheNext) {
    using Clock = rd::sim::SideWorker::Clock;
    rd::sim::SideWorker side;
    std::atomic<int> runs{0};
    int here = 0;
    const std::chrono::microseconds gap[] = {std::chrono::microseconds(300), std::chrono::microseconds(0),
                                             std::chrono::microseconds(1500), std::chrono::microseconds(-200)};
    for (int i = 0; i < 400; ++i) {
        const auto told = gap[i % 4];
        side.run_beside([&] { runs.fetch_add(1); }, [&] { ++here; }, Clock::now() + told);
        LONGS_EQUAL(i + 1, runs.load());
        // Now as told, now far sooner, now later than its watch lasts.
        const auto wait = i % 3 == 0 ? told : i % 3 == 1 ? std::chrono::microseconds(0) : 2 * told;
        const auto until = Clock::now() + wait;
        while (Clock::now() < until) {}
    }
    LONGS_EQUAL(400, here);
}

// A worker napping on its timer when the match ends: it is stopped at once, not left asleep.
TEST(SideWorker, StopsWhileNapping) {
    using Clock = rd::sim::SideWorker::Clock;
    const auto start = Clock::now();
    {
        rd::sim::SideWorker side;
        side.run_beside([] {}, [] {}, Clock::now() + std::chrono::milliseconds(1));
        side.run_beside([] {}, [] {}, Clock::now() + std::chrono::seconds(30));  // beyond any nap: asleep
    }
    CHECK(Clock::now() - start < std::chrono::seconds(5));
}
