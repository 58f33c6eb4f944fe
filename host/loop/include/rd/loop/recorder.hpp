#pragma once
// Where the loop records what it received and sent: an SSL log, written either in the
// loop's own thread, or in a thread of its own so that the writer's work (gzip
// compresses a block now and then, taking up to a millisecond) never delays a command.
// Records are written in the order given either way, which is all a replay needs.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <span>
#include <thread>
#include <vector>

#include "rd/log/log_writer.hpp"

namespace rd::loop {

class Recorder {
   public:
    virtual ~Recorder() = default;
    // An error means the log is incomplete from here on; it is reported once it is known.
    [[nodiscard]] virtual Result<Ok, log::LogError> write(std::int64_t ns, log::MessageType type,
                                                          std::span<const std::uint8_t> payload) = 0;
    // Writes out everything pending and closes the file.
    [[nodiscard]] virtual Result<Ok, log::LogError> close() = 0;
};

class DirectRecorder final : public Recorder {
   public:
    explicit DirectRecorder(log::LogWriter writer) : writer_(std::move(writer)) {}
    [[nodiscard]] Result<Ok, log::LogError> write(std::int64_t ns, log::MessageType type,
                                                  std::span<const std::uint8_t> payload) override {
        return writer_.write(ns, type, payload);
    }
    [[nodiscard]] Result<Ok, log::LogError> close() override { return writer_.close(); }

   private:
    log::LogWriter writer_;
};

class ThreadedRecorder final : public Recorder {
   public:
    // write() waits while more than max_pending_bytes are not written yet (a stalled disk
    // slows the loop down rather than losing records or memory).
    explicit ThreadedRecorder(log::LogWriter writer, std::size_t max_pending_bytes = std::size_t{64} << 20);
    ThreadedRecorder(const ThreadedRecorder&) = delete;
    ThreadedRecorder& operator=(const ThreadedRecorder&) = delete;
    ~ThreadedRecorder() override;

    [[nodiscard]] Result<Ok, log::LogError> write(std::int64_t ns, log::MessageType type,
                                                  std::span<const std::uint8_t> payload) override;
    [[nodiscard]] Result<Ok, log::LogError> close() override;

   private:
    struct Item {
        std::int64_t ns;
        log::MessageType type;
        std::vector<std::uint8_t> payload;
    };
    void drain();

    log::LogWriter writer_;
    const std::size_t max_pending_bytes_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Item> queue_;
    std::size_t pending_bytes_ = 0;
    bool closing_ = false;
    std::optional<Failure<log::LogError>> error_;
    std::optional<Result<Ok, log::LogError>> closed_;
    std::thread thread_;  // last: starts once everything above exists
};

}  // namespace rd::loop
