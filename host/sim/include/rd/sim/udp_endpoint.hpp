#pragma once
// A UDP socket bound to a port, for requests that want an answer: it reads datagrams
// with their sender (non-blocking) and answers the sender.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "rd/result.hpp"
#include "rd/sim/udp_sender.hpp"

namespace rd::sim {

struct Peer {
    std::uint32_t address = 0;  // network order
    std::uint16_t port = 0;     // network order
};

class UdpEndpoint {
   public:
    // port 0: any free one. bind_ip: "0.0.0.0" for every interface.
    [[nodiscard]] static Result<UdpEndpoint, SendError> bind(const std::string& bind_ip, std::uint16_t port);
    UdpEndpoint(UdpEndpoint&& other) noexcept;
    UdpEndpoint& operator=(UdpEndpoint&& other) noexcept;
    UdpEndpoint(const UdpEndpoint&) = delete;
    UdpEndpoint& operator=(const UdpEndpoint&) = delete;
    ~UdpEndpoint();

    // One waiting datagram's size (and sender), or nullopt if none waits.
    [[nodiscard]] std::optional<std::size_t> receive(std::span<std::uint8_t> buffer, Peer& from);
    void answer(const Peer& to, std::span<const std::uint8_t> bytes);
    [[nodiscard]] std::uint16_t port() const { return port_; }
    [[nodiscard]] int fd() const { return fd_; }

   private:
    UdpEndpoint() = default;
    int fd_ = -1;
    std::uint16_t port_ = 0;  // host order
};

}  // namespace rd::sim
