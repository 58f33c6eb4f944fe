#include "rd/sim/side_worker.hpp"

#include <chrono>

namespace rd::sim {

namespace {

// How long the caller watches for the worker to finish a job under way before it sleeps.
constexpr auto kWatch = std::chrono::microseconds(200);

// Waits until `counter` is no longer `old` (watching it for `watch`, then asleep); returns
// its new value.
std::uint32_t await_change(const std::atomic<std::uint32_t>& counter, std::uint32_t old,
                           std::chrono::microseconds watch) {
    const auto until = std::chrono::steady_clock::now() + watch;
    for (unsigned spins = 0; watch.count() > 0; ++spins) {
        const std::uint32_t now = counter.load(std::memory_order_acquire);
        if (now != old) return now;
        if (spins % 64 == 63 && std::chrono::steady_clock::now() > until) break;
    }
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

void SideWorker::run_beside(const std::function<void()>& job, const std::function<void()>& here) {
    job_ = &job;
    taken_.store(false, std::memory_order_release);
    const std::uint32_t n = posted_.fetch_add(1, std::memory_order_release) + 1;
    posted_.notify_one();
    here();
    if (!taken_.exchange(true, std::memory_order_acq_rel)) {
        job();  // the worker has not begun it: done here, sooner than waiting for it to wake
        return;
    }
    std::uint32_t done = done_.load(std::memory_order_acquire);
    while (done != n) done = await_change(done_, done, kWatch);
}

void SideWorker::serve() {
    std::uint32_t seen = 0;
    for (;;) {
        // Asleep between jobs: a frame's jobs come far apart.
        seen = await_change(posted_, seen, std::chrono::microseconds(0));
        if (quit_.load(std::memory_order_relaxed)) return;
        // Won: this job (the latest posted) is ours. Lost: the caller ran it.
        if (!taken_.exchange(true, std::memory_order_acq_rel)) (*job_)();
        done_.store(seen, std::memory_order_release);
        done_.notify_one();
    }
}

}  // namespace rd::sim
