#include "rd/loop/command_sink.hpp"

namespace rd::loop {

std::string_view name(SinkError e) {
    switch (e) {
        case SinkError::Unavailable: return "transport unavailable";
        case SinkError::Io: return "transport I/O error";
    }
    return "?";
}

Result<Ok, SinkError> InProcessSink::send(const CommandBatch& batch) {
    std::lock_guard lock(mutex_);
    if (capacity_ == 0) return fail(SinkError::Unavailable, "in-process sink without room");
    if (queue_.size() == capacity_) {
        queue_.pop_front();
        ++overwritten_;
    }
    queue_.push_back(batch);
    ++sent_;
    return Ok{};
}

std::optional<CommandBatch> InProcessSink::take() {
    std::lock_guard lock(mutex_);
    if (queue_.empty()) return std::nullopt;
    CommandBatch b = queue_.front();
    queue_.pop_front();
    return b;
}

std::uint64_t InProcessSink::sent() const {
    std::lock_guard lock(mutex_);
    return sent_;
}

std::uint64_t InProcessSink::overwritten() const {
    std::lock_guard lock(mutex_);
    return overwritten_;
}

}  // namespace rd::loop
