#pragma once
// A second thread for the other team's host loop. The two teams' loops are independent
// within a vision frame (each reads its own socket and writes its own modem), so running
// them side by side gives the same bytes as running them one after the other: the match
// stays deterministic, and a frame costs the slower team's time instead of both.
//
// Whichever thread comes to the worker's job first runs it: the caller, done with its own
// part, takes it if the worker has not begun it (still waking, or not given a core on a
// busy machine), and otherwise watches for the end of it (a frame's work is far shorter
// than putting a thread to sleep and waking it) before it sleeps.
//
// Told when the next job is expected, the worker wakes itself shortly before it (a timer
// on its own core) and watches for it: the caller hands the job over without waking it,
// which on a virtual machine's idle core costs the caller an interrupt to another
// processor each frame. Woken late, it finds the job done by the caller; a job much
// later than expected finds it asleep, and the caller wakes it as before.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <thread>

namespace rd::sim {

class SideWorker {
   public:
    using Clock = std::chrono::steady_clock;

    SideWorker();
    ~SideWorker();
    SideWorker(const SideWorker&) = delete;
    SideWorker& operator=(const SideWorker&) = delete;

    // Runs `job` on the worker (or here) and `here` on the calling thread; returns when both
    // are done. `next`: when the next job is expected (none: the worker sleeps until woken).
    void run_beside(const std::function<void()>& job, const std::function<void()>& here, Clock::time_point next = {});

   private:
    void serve();
    [[nodiscard]] std::uint32_t await_job(std::uint32_t seen);

    const std::function<void()>* job_ = nullptr;  // written before taken_ is cleared, read once it is won
    std::atomic<bool> taken_{true};               // the job posted last has been begun (by either thread)
    std::atomic<std::uint32_t> posted_{0};        // jobs handed over
    std::atomic<std::uint32_t> done_{0};          // jobs the worker has finished with
    std::atomic<Clock::rep> next_{0};             // when the job after the one posted last is expected
    std::atomic<bool> quit_{false};
    std::thread thread_;  // last: it starts once the members it uses exist
};

}  // namespace rd::sim
