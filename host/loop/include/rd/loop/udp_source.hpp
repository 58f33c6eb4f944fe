#pragma once
// Live input: SSL-Vision and the game controller on their UDP sockets, each datagram
// stamped with the clock when it is read. The vision datagrams one read finds waiting (a
// frame's cameras) share that time and are one arrival (Packet::arrival).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "rd/loop/clock.hpp"
#include "rd/loop/packet.hpp"
#include "rd/vision/udp_receiver.hpp"

namespace rd::loop {

class UdpSource final : public PacketSource {
   public:
    UdpSource(vision::UdpReceiver& vision, vision::UdpReceiver& referee, const Clock& clock)
        : vision_(vision), referee_(referee), clock_(clock) {}
    [[nodiscard]] Result<SourceStatus, SourceError> next(Packet& out, int wait_ms) override;

    // What is known to be waiting on each socket (its sender says so: the simulator).
    struct Waiting {
        std::size_t vision = 0;
        std::size_t referee = 0;
    };
    // The packet next() would give when the sockets hold `waiting`, without asking one that
    // holds none (a read that finds nothing is a system call for nothing) and reading what
    // waits on a socket in one call; the packet is counted off. Idle when nothing is
    // waiting, or when what is waiting has not come within wait_ms. It never reads more than
    // it is told waits: once `waiting` is down to none it holds nothing, and next() may follow.
    [[nodiscard]] Result<SourceStatus, SourceError> next_waiting(Packet& out, Waiting& waiting, int wait_ms);

   private:
    // One datagram from `rx` if it has one now.
    [[nodiscard]] Result<SourceStatus, SourceError> take(vision::UdpReceiver& rx, PacketKind kind, Packet& out);

    // Datagrams read ahead from one socket in one call, oldest first.
    struct ReadAhead {
        static constexpr std::size_t kSlots = 8;
        std::vector<std::vector<std::uint8_t>> slots;  // the largest UDP datagram each, once used
        std::array<std::size_t, kSlots> sizes{};
        std::size_t head = 0;
        std::size_t count = 0;
        std::int64_t read_ns = 0;  // when they were read: one receive time for all
    };
    [[nodiscard]] Result<SourceStatus, SourceError> take_ahead(vision::UdpReceiver& rx, ReadAhead& ahead,
                                                               std::size_t waiting, PacketKind kind, Packet& out);

    vision::UdpReceiver& vision_;
    vision::UdpReceiver& referee_;
    const Clock& clock_;
    std::array<std::uint8_t, 65536> buffer_{};  // the largest UDP datagram
    bool referee_first_ = false;                // alternate, so neither socket starves the other
    ReadAhead vision_ahead_;
    ReadAhead referee_ahead_;
};

}  // namespace rd::loop
