#include "rd/sim/side_worker.hpp"

namespace rd::sim {

SideWorker::SideWorker() : thread_([this] { serve(); }) {}

SideWorker::~SideWorker() {
    {
        const std::lock_guard lock(mutex_);
        quit_ = true;
    }
    wake_.notify_one();
    thread_.join();
}

void SideWorker::run_beside(const std::function<void()>& job, const std::function<void()>& here) {
    {
        const std::lock_guard lock(mutex_);
        job_ = &job;
        busy_ = true;
    }
    wake_.notify_one();
    here();
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return !busy_; });
}

void SideWorker::serve() {
    std::unique_lock lock(mutex_);
    for (;;) {
        wake_.wait(lock, [this] { return quit_ || job_ != nullptr; });
        if (job_ == nullptr) return;  // quit with nothing left to run
        const std::function<void()>* job = job_;
        job_ = nullptr;
        lock.unlock();
        (*job)();
        lock.lock();
        busy_ = false;
        done_.notify_one();
    }
}

}  // namespace rd::sim
