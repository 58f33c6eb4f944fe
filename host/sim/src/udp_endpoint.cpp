#include "rd/sim/udp_endpoint.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace rd::sim {

Result<UdpEndpoint, SendError> UdpEndpoint::bind(const std::string& bind_ip, std::uint16_t port) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    if (inet_pton(AF_INET, bind_ip.c_str(), &a.sin_addr) != 1)
        return fail(SendError::BadAddress, "not an IPv4 address: " + bind_ip);
    UdpEndpoint e;
    e.fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (e.fd_ < 0) return fail(SendError::Socket, std::string("socket: ") + std::strerror(errno));
    if (::bind(e.fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0)
        return fail(SendError::Socket, "bind " + bind_ip + ":" + std::to_string(port) + ": " + std::strerror(errno) +
                                           (errno == EADDRINUSE ? " (is another simulator running?)" : ""));
    socklen_t len = sizeof a;
    (void)::getsockname(e.fd_, reinterpret_cast<sockaddr*>(&a), &len);
    e.port_ = ntohs(a.sin_port);
    return e;
}

UdpEndpoint::UdpEndpoint(UdpEndpoint&& other) noexcept : fd_(std::exchange(other.fd_, -1)), port_(other.port_) {}

UdpEndpoint& UdpEndpoint::operator=(UdpEndpoint&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = std::exchange(other.fd_, -1);
        port_ = other.port_;
    }
    return *this;
}

UdpEndpoint::~UdpEndpoint() {
    if (fd_ >= 0) ::close(fd_);
}

std::optional<std::size_t> UdpEndpoint::receive(std::span<std::uint8_t> buffer, Peer& from) {
    sockaddr_in a{};
    socklen_t len = sizeof a;
    const ssize_t n = ::recvfrom(fd_, buffer.data(), buffer.size(), MSG_TRUNC, reinterpret_cast<sockaddr*>(&a), &len);
    if (n < 0) return std::nullopt;
    from.address = a.sin_addr.s_addr;
    from.port = a.sin_port;
    return static_cast<std::size_t>(n);
}

void UdpEndpoint::answer(const Peer& to, std::span<const std::uint8_t> bytes) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = to.address;
    a.sin_port = to.port;
    // An answer nobody waits for is no error.
    (void)::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&a), sizeof a);
}

}  // namespace rd::sim
