#include "rd/loop/recorder.hpp"

namespace rd::loop {

ThreadedRecorder::ThreadedRecorder(log::LogWriter writer, std::size_t max_pending_bytes)
    : writer_(std::move(writer)), max_pending_bytes_(max_pending_bytes), thread_([this] { drain(); }) {}

ThreadedRecorder::~ThreadedRecorder() { (void)close(); }

Result<Ok, log::LogError> ThreadedRecorder::write(std::int64_t ns, log::MessageType type,
                                                  std::span<const std::uint8_t> payload) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return pending_bytes_ <= max_pending_bytes_ || error_ || closing_; });
    if (error_) return *error_;
    if (closing_) return fail(log::LogError::Io, "recording already closed");
    queue_.push_back({ns, type, {payload.begin(), payload.end()}});
    pending_bytes_ += payload.size();
    lock.unlock();
    changed_.notify_all();
    return Ok{};
}

void ThreadedRecorder::drain() {
    std::unique_lock lock(mutex_);
    for (;;) {
        changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
        if (queue_.empty()) return;  // closing, and everything is written
        Item item = std::move(queue_.front());
        queue_.pop_front();
        lock.unlock();
        auto r = writer_.write(item.ns, item.type, item.payload);
        lock.lock();
        pending_bytes_ -= item.payload.size();
        if (!r && !error_) error_ = Failure<log::LogError>{r.error(), r.message()};
        changed_.notify_all();
    }
}

Result<Ok, log::LogError> ThreadedRecorder::close() {
    {
        std::lock_guard lock(mutex_);
        if (closed_) return *closed_;
        closing_ = true;
    }
    changed_.notify_all();
    thread_.join();
    auto r = writer_.close();
    std::lock_guard lock(mutex_);
    if (error_) {
        closed_ = *error_;
    } else if (!r) {
        closed_ = r;
    } else {
        closed_ = Ok{};
    }
    return *closed_;
}

}  // namespace rd::loop
