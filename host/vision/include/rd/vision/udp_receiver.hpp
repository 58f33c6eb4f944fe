#pragma once
// A UDP socket joined to a multicast group (SSL-Vision, game controller), or bound for
// unicast when the group is empty. Non-blocking receive with a bounded wait.
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "rd/result.hpp"

namespace rd::vision {

struct UdpConfig {
    std::string group = "224.5.23.2";  // empty: plain unicast socket
    std::uint16_t port = 10006;        // simulators: 10020; 0: any free port
    std::string interface_ip;          // IPv4 of the interface to join on; empty: any
};

enum class SocketError : std::uint8_t { BadAddress, Open, Bind, Join, Receive };
[[nodiscard]] std::string_view name(SocketError e);

class UdpReceiver {
   public:
    [[nodiscard]] static Result<UdpReceiver, SocketError> open(const UdpConfig& config);
    UdpReceiver(UdpReceiver&& other) noexcept;
    UdpReceiver& operator=(UdpReceiver&& other) noexcept;
    UdpReceiver(const UdpReceiver&) = delete;
    UdpReceiver& operator=(const UdpReceiver&) = delete;
    ~UdpReceiver();

    // Waits at most timeout_ms for one datagram; its size, or nullopt on timeout.
    // Datagrams larger than `buffer` are truncated by the kernel and reported as such.
    [[nodiscard]] Result<std::optional<std::size_t>, SocketError> receive(std::span<std::uint8_t> buffer,
                                                                          int timeout_ms);
    // The datagrams waiting now, up to one per buffer, in one system call (no wait): how
    // many, each one's size in `sizes`. A datagram larger than its buffer is an error.
    [[nodiscard]] Result<std::size_t, SocketError> receive_waiting(std::span<const std::span<std::uint8_t>> buffers,
                                                                   std::span<std::size_t> sizes);
    [[nodiscard]] std::uint16_t local_port() const { return port_; }
    // Waits at most timeout_ms until any of the receivers has a datagram; false on timeout.
    [[nodiscard]] static bool wait_any(std::span<const UdpReceiver* const> receivers, int timeout_ms);

   private:
    UdpReceiver(int fd, std::uint16_t port) : fd_(fd), port_(port) {}
    int fd_ = -1;
    std::uint16_t port_ = 0;
};

}  // namespace rd::vision
