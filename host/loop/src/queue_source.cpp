#include "rd/loop/queue_source.hpp"

#include <chrono>

namespace rd::loop {

bool QueueSource::push(Packet packet) {
    {
        std::lock_guard lock(mutex_);
        if (closed_ || queue_.size() >= capacity_) {
            ++dropped_;
            return false;
        }
        queue_.push_back(std::move(packet));
    }
    ready_.notify_one();
    return true;
}

void QueueSource::close() {
    {
        std::lock_guard lock(mutex_);
        closed_ = true;
    }
    ready_.notify_all();
}

std::uint64_t QueueSource::dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
}

Result<SourceStatus, SourceError> QueueSource::next(Packet& out, int wait_ms) {
    std::unique_lock lock(mutex_);
    if (queue_.empty() && !closed_ && wait_ms > 0) {
        ready_.wait_for(lock, std::chrono::milliseconds(wait_ms), [&] { return !queue_.empty() || closed_; });
    }
    if (queue_.empty()) return closed_ ? SourceStatus::End : SourceStatus::Idle;
    out = std::move(queue_.front());
    queue_.pop_front();
    return SourceStatus::Packet;
}

Result<SourceStatus, SourceError> MultiSource::next(Packet& out, int wait_ms) {
    ended_.resize(sources_.size(), false);
    for (int pass = 0; pass < 2; ++pass) {
        std::size_t ended = 0;
        for (std::size_t k = 0; k < sources_.size(); ++k) {
            const std::size_t i = (turn_ + k) % sources_.size();
            if (ended_[i]) {
                ++ended;
                continue;
            }
            auto r = sources_[i]->next(out, 0);
            if (!r) return r;
            if (r.value() == SourceStatus::End) {
                ended_[i] = true;
                ++ended;
            } else if (r.value() == SourceStatus::Packet) {
                // The rest of an arrival first, from the same source.
                turn_ = out.arrival == Arrival::More ? i : i + 1;
                return r;
            }
        }
        if (ended == sources_.size()) return SourceStatus::End;
        if (pass == 1 || wait_ms <= 0) break;
        for (std::size_t i = 0; i < sources_.size(); ++i) {
            if (ended_[i]) continue;
            auto r = sources_[i]->next(out, wait_ms);  // the wait; any packet it brings is taken
            if (!r || r.value() == SourceStatus::Packet) return r;
            if (r.value() == SourceStatus::End) ended_[i] = true;
            break;
        }
    }
    return SourceStatus::Idle;
}

}  // namespace rd::loop
