#pragma once
// A second thread for the other team's host loop. The two teams' loops are independent
// within a vision frame (each reads its own socket and writes its own modem), so running
// them side by side gives the same bytes as running them one after the other: the match
// stays deterministic, and a frame costs the slower team's time instead of both.

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace rd::sim {

class SideWorker {
   public:
    SideWorker();
    ~SideWorker();
    SideWorker(const SideWorker&) = delete;
    SideWorker& operator=(const SideWorker&) = delete;

    // Runs `job` on the worker and `here` on the calling thread; returns when both are done.
    void run_beside(const std::function<void()>& job, const std::function<void()>& here);

   private:
    void serve();

    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    const std::function<void()>* job_ = nullptr;
    bool busy_ = false;
    bool quit_ = false;
    std::thread thread_;  // last: it starts once the members it uses exist
};

}  // namespace rd::sim
