#include "rd/sim/side_worker.hpp"

#include <sys/prctl.h>

namespace rd::sim {

namespace {

using Clock = SideWorker::Clock;

// How long the caller watches for the worker to finish a job under way before it sleeps.
constexpr auto kWatch = std::chrono::microseconds(200);
// The worker's timer: how much earlier than a job's expected time it wakes (a sleeping
// thread wakes 30-50 us late on this kind of machine, timer slack set aside), how long past
// that time it still watches, and the longest sleep it takes on a timer (the rest: woken).
constexpr auto kWakeEarly = std::chrono::microseconds(60);
constexpr auto kWatchLate = std::chrono::microseconds(100);
constexpr auto kLongestNap = std::chrono::milliseconds(2);
constexpr unsigned long kTimerSlack_ns = 1000;  // the default 50 us would blur the wake-up time

// Watches `counter` until it is no longer `old` or the clock passes `until`; its value then.
// `yielding`: the core goes to any other thread that wants it meanwhile (another match's).
std::uint32_t watch(const std::atomic<std::uint32_t>& counter, std::uint32_t old, Clock::time_point until,
                    bool yielding = false) {
    for (unsigned spins = 0;; ++spins) {
        const std::uint32_t now = counter.load(std::memory_order_acquire);
        if (now != old) return now;
        if (spins % 64 == 63) {
            if (Clock::now() > until) return old;
            if (yielding) std::this_thread::yield();
        }
    }
}

// Sleeps until `counter` is no longer `old` (woken by its notify); its new value.
std::uint32_t sleep_on(const std::atomic<std::uint32_t>& counter, std::uint32_t old) {
    for (;;) {
        counter.wait(old, std::memory_order_acquire);
        const std::uint32_t now = counter.load(std::memory_order_acquire);
        if (now != old) return now;
    }
}

}  // namespace

SideWorker::SideWorker() : thread_([this] { serve(); }) {}

SideWorker::~SideWorker() {
    quit_.store(true, std::memory_order_relaxed);
    posted_.fetch_add(1, std::memory_order_release);
    posted_.notify_one();
    thread_.join();
}

void SideWorker::run_beside(const std::function<void()>& job, const std::function<void()>& here,
                            Clock::time_point next) {
    job_ = &job;
    next_.store(next.time_since_epoch().count(), std::memory_order_relaxed);
    taken_.store(false, std::memory_order_release);
    const std::uint32_t n = posted_.fetch_add(1, std::memory_order_release) + 1;
    posted_.notify_one();  // a system call only if the worker sleeps untimed
    here();
    if (!taken_.exchange(true, std::memory_order_acq_rel)) {
        job();  // the worker has not begun it: done here, sooner than waiting for it to wake
        return;
    }
    std::uint32_t done = done_.load(std::memory_order_acquire);
    const Clock::time_point until = Clock::now() + kWatch;
    while (done != n) {
        const std::uint32_t now = watch(done_, done, until);
        done = now != done ? now : sleep_on(done_, done);
    }
}

std::uint32_t SideWorker::await_job(std::uint32_t seen) {
    // Posted while the worker was busy (it is told of the one after that): no nap.
    if (const std::uint32_t n = posted_.load(std::memory_order_acquire); n != seen) return n;
    const Clock::time_point next{Clock::duration(next_.load(std::memory_order_relaxed))};
    const Clock::time_point now = Clock::now();
    if (next > now && next - now < kLongestNap) {
        std::this_thread::sleep_until(next - kWakeEarly);
        if (const std::uint32_t n = watch(posted_, seen, next + kWatchLate, true); n != seen) return n;
    }
    return sleep_on(posted_, seen);
}

void SideWorker::serve() {
    (void)prctl(PR_SET_TIMERSLACK, kTimerSlack_ns, 0, 0, 0);  // this thread's; none: a later wake-up
    std::uint32_t seen = 0;
    for (;;) {
        seen = await_job(seen);
        if (quit_.load(std::memory_order_relaxed)) return;
        // Won: this job (the latest posted) is ours. Lost: the caller ran it.
        if (!taken_.exchange(true, std::memory_order_acq_rel)) (*job_)();
        done_.store(seen, std::memory_order_release);
        done_.notify_one();
    }
}

}  // namespace rd::sim
