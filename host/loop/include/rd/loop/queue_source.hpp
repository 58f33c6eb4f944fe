#pragma once
// In-process input: packets pushed by the simulator (with simulated receive times) or
// by another thread (the radio's receive side), taken by the loop in push order.
// Thread-safe; bounded, so a stalled loop cannot eat the machine's memory.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <span>
#include <vector>

#include "rd/loop/packet.hpp"

namespace rd::loop {

class QueueSource final : public PacketSource {
   public:
    explicit QueueSource(std::size_t capacity = 4096) : capacity_(capacity) {}

    // False (and the packet is dropped) when the queue is full or closed.
    bool push(Packet packet);
    // No more pushes: next() reports End once the queue is drained.
    void close();
    [[nodiscard]] std::uint64_t dropped() const;

    [[nodiscard]] Result<SourceStatus, SourceError> next(Packet& out, int wait_ms) override;

   private:
    const std::size_t capacity_;
    mutable std::mutex mutex_;
    std::condition_variable ready_;
    std::deque<Packet> queue_;
    bool closed_ = false;
    std::uint64_t dropped_ = 0;
};

// Several sources as one (e.g. UDP vision + referee and the radio's telemetry): polled in
// turn so none starves; when all are idle, it waits on the first that has not ended.
class MultiSource final : public PacketSource {
   public:
    explicit MultiSource(std::span<PacketSource* const> sources) : sources_(sources) {}
    [[nodiscard]] Result<SourceStatus, SourceError> next(Packet& out, int wait_ms) override;

   private:
    std::span<PacketSource* const> sources_;
    std::vector<bool> ended_;  // per source, sized on first use
    std::size_t turn_ = 0;
};

}  // namespace rd::loop
