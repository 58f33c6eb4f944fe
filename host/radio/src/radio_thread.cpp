#include "rd/radio/radio_thread.hpp"

namespace rd::radio {
namespace {

constexpr int kPollMs = 2;  // the longest the thread waits on the port before it looks for a new frame

}  // namespace

RadioThread::RadioThread(std::unique_ptr<Radio> radio, NowNs now, OnFrame on_frame)
    : radio_(std::move(radio)), now_(std::move(now)), on_frame_(std::move(on_frame)), describe_(radio_->describe()) {
    thread_ = std::thread([this] { run(); });
}

RadioThread::~RadioThread() {
    stop_.store(true);
    wake_.notify_all();
    thread_.join();
}

void RadioThread::send_command(std::span<const std::uint8_t> frame) {
    {
        std::lock_guard lock(mutex_);
        if (command_) ++overwritten_;
        command_.emplace(frame.begin(), frame.end());
    }
    wake_.notify_all();
}

RadioStats RadioThread::stats() const {
    std::lock_guard lock(mutex_);
    RadioStats s = stats_;
    s.replaced += overwritten_;
    return s;
}

bool RadioThread::transport_up() const {
    std::lock_guard lock(mutex_);
    return last_error_.empty();
}

std::vector<std::string> RadioThread::take_notices() {
    std::lock_guard lock(mutex_);
    return std::exchange(notices_, {});
}

void RadioThread::run() {
    RadioEvents events;
    while (!stop_.load()) {
        std::optional<std::vector<std::uint8_t>> command;
        {
            std::lock_guard lock(mutex_);
            command.swap(command_);
        }
        if (command) (void)radio_->send_command(*command);
        events.clear();
        const auto result = radio_->poll(now_(), kPollMs, events);
        for (const ReceivedFrame& f : events.frames) on_frame_(f);
        std::lock_guard lock(mutex_);
        stats_ = radio_->stats();
        for (auto& n : events.notices) notices_.push_back(std::move(n));
        if (!result && result.message() != last_error_) {
            last_error_ = result.message();
            notices_.push_back(last_error_);
        } else if (result) {
            last_error_.clear();
        }
    }
}

}  // namespace rd::radio
