#pragma once
// Where the commands go: one broadcast command frame per batch (all our robots, one
// snapshot's decision). The radio transports implement CommandSink (Futaba modem on a
// tty or USB, the simulator's robots, grSim); InProcessSink keeps the batches for tests
// and in-process consumers.
#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <span>
#include <string_view>

#include "rd/codec/command_frame.hpp"
#include "rd/result.hpp"

namespace rd::loop {

struct CommandBatch {
    std::uint64_t snapshot_sequence = 0;                             // the world snapshot this batch answers
    std::int64_t sent_ns = 0;                                        // host clock when it left
    codec::CommandFrame frame;                                       // as the robots decode it (wire precision)
    std::array<std::uint8_t, codec::kMaxCommandFrameBytes> bytes{};  // the encoded frame the radio sends
    std::size_t size = 0;

    [[nodiscard]] std::span<const std::uint8_t> encoded() const { return std::span(bytes).first(size); }
};

enum class SinkError : std::uint8_t {
    Unavailable,  // no transport or device right now (unplugged, busy)
    Io,           // the transport failed while sending
};
[[nodiscard]] std::string_view name(SinkError e);

class CommandSink {
   public:
    virtual ~CommandSink() = default;
    // Hands one batch to the transport; an error means the robots will not get it.
    [[nodiscard]] virtual Result<Ok, SinkError> send(const CommandBatch& batch) = 0;
};

// Keeps the last `capacity` batches sent; a consumer (the simulator, a test) takes them.
// Thread-safe.
class InProcessSink final : public CommandSink {
   public:
    explicit InProcessSink(std::size_t capacity = 1024) : capacity_(capacity) {}
    [[nodiscard]] Result<Ok, SinkError> send(const CommandBatch& batch) override;
    // The oldest batch not yet taken.
    [[nodiscard]] std::optional<CommandBatch> take();
    [[nodiscard]] std::uint64_t sent() const;
    [[nodiscard]] std::uint64_t overwritten() const;  // batches nobody took before the queue was full

   private:
    const std::size_t capacity_;
    mutable std::mutex mutex_;
    std::deque<CommandBatch> queue_;
    std::uint64_t sent_ = 0;
    std::uint64_t overwritten_ = 0;
};

}  // namespace rd::loop
