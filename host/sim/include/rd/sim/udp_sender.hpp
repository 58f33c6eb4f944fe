#pragma once
// Datagrams out: to the teams' sockets (unicast) and, when asked, to the league's
// addresses for other programs (e.g. 224.5.23.2:10020 as grSim sends vision).
#include <cstdint>
#include <span>
#include <string>

#include <netinet/in.h>

#include "rd/result.hpp"

namespace rd::sim {

enum class SendError : std::uint8_t { BadAddress, Socket, Send };

class UdpSender {
   public:
    // "HOST:PORT" (IPv4; a multicast group is fine).
    [[nodiscard]] static Result<UdpSender, SendError> open(const std::string& address);
    [[nodiscard]] static Result<UdpSender, SendError> open(const std::string& host, std::uint16_t port);
    UdpSender(UdpSender&& other) noexcept;
    UdpSender& operator=(UdpSender&& other) noexcept;
    UdpSender(const UdpSender&) = delete;
    UdpSender& operator=(const UdpSender&) = delete;
    ~UdpSender();

    [[nodiscard]] Result<Ok, SendError> send(std::span<const std::uint8_t> bytes);
    // Several datagrams in this order, in as few system calls as the kernel takes them
    // (sendmmsg: a vision frame's camera packets in one).
    [[nodiscard]] Result<Ok, SendError> send(std::span<const std::span<const std::uint8_t>> datagrams);

   private:
    UdpSender() = default;
    [[nodiscard]] sockaddr_in destination() const;

    int fd_ = -1;
    std::uint32_t address_ = 0;  // network order
    std::uint16_t port_ = 0;     // network order
};

}  // namespace rd::sim
