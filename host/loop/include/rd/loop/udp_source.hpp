#pragma once
// Live input: SSL-Vision and the game controller on their UDP sockets, each datagram
// stamped with the clock when it is read.
#include <array>
#include <cstdint>

#include "rd/loop/clock.hpp"
#include "rd/loop/packet.hpp"
#include "rd/vision/udp_receiver.hpp"

namespace rd::loop {

class UdpSource final : public PacketSource {
   public:
    UdpSource(vision::UdpReceiver& vision, vision::UdpReceiver& referee, const Clock& clock)
        : vision_(vision), referee_(referee), clock_(clock) {}
    [[nodiscard]] Result<SourceStatus, SourceError> next(Packet& out, int wait_ms) override;

   private:
    // One datagram from `rx` if it has one now.
    [[nodiscard]] Result<SourceStatus, SourceError> take(vision::UdpReceiver& rx, PacketKind kind, Packet& out);

    vision::UdpReceiver& vision_;
    vision::UdpReceiver& referee_;
    const Clock& clock_;
    std::array<std::uint8_t, 65536> buffer_{};  // the largest UDP datagram
    bool referee_first_ = false;                // alternate, so neither socket starves the other
};

}  // namespace rd::loop
