#include "rd/sim/udp_sender.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <utility>

namespace rd::sim {

Result<UdpSender, SendError> UdpSender::open(const std::string& address) {
    const auto colon = address.rfind(':');
    if (colon == std::string::npos) return fail(SendError::BadAddress, "not HOST:PORT: " + address);
    const std::string port = address.substr(colon + 1);
    char* end = nullptr;
    const long n = std::strtol(port.c_str(), &end, 10);
    if (port.empty() || *end != '\0' || n <= 0 || n > 65535)
        return fail(SendError::BadAddress, "not a port: " + address);
    return open(address.substr(0, colon), static_cast<std::uint16_t>(n));
}

Result<UdpSender, SendError> UdpSender::open(const std::string& host, std::uint16_t port) {
    in_addr a{};
    if (inet_pton(AF_INET, host.c_str(), &a) != 1) return fail(SendError::BadAddress, "not an IPv4 address: " + host);
    UdpSender s;
    s.fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (s.fd_ < 0) return fail(SendError::Socket, std::string("socket: ") + std::strerror(errno));
    const unsigned char ttl = 1;  // multicast stays on this network
    (void)::setsockopt(s.fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
    s.address_ = a.s_addr;
    s.port_ = htons(port);
    return s;
}

UdpSender::UdpSender(UdpSender&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), address_(other.address_), port_(other.port_) {}

UdpSender& UdpSender::operator=(UdpSender&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = std::exchange(other.fd_, -1);
        address_ = other.address_;
        port_ = other.port_;
    }
    return *this;
}

UdpSender::~UdpSender() {
    if (fd_ >= 0) ::close(fd_);
}

sockaddr_in UdpSender::destination() const {
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_addr.s_addr = address_;
    to.sin_port = port_;
    return to;
}

Result<Ok, SendError> UdpSender::send(std::span<const std::uint8_t> bytes) {
    const sockaddr_in to = destination();
    const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
    if (n < 0 || static_cast<std::size_t>(n) != bytes.size())
        return fail(SendError::Send, std::string("sendto: ") + std::strerror(errno));
    return Ok{};
}

Result<Ok, SendError> UdpSender::send(std::span<const std::span<const std::uint8_t>> datagrams) {
    constexpr std::size_t kBatch = 16;
    sockaddr_in to = destination();
    std::array<iovec, kBatch> iov{};
    std::array<mmsghdr, kBatch> msgs{};
    for (std::size_t first = 0; first < datagrams.size();) {
        const std::size_t n = std::min(kBatch, datagrams.size() - first);
        for (std::size_t i = 0; i < n; ++i) {
            const auto bytes = datagrams[first + i];
            iov[i] = {const_cast<std::uint8_t*>(bytes.data()), bytes.size()};  // sendmmsg only reads it
            msgs[i] = {};
            msgs[i].msg_hdr.msg_name = &to;
            msgs[i].msg_hdr.msg_namelen = sizeof to;
            msgs[i].msg_hdr.msg_iov = &iov[i];
            msgs[i].msg_hdr.msg_iovlen = 1;
        }
        const int sent = ::sendmmsg(fd_, msgs.data(), static_cast<unsigned>(n), 0);
        if (sent <= 0) return fail(SendError::Send, std::string("sendmmsg: ") + std::strerror(errno));
        for (std::size_t i = 0; i < static_cast<std::size_t>(sent); ++i)
            if (msgs[i].msg_len != iov[i].iov_len) return fail(SendError::Send, "sendmmsg: a datagram cut short");
        first += static_cast<std::size_t>(sent);
    }
    return Ok{};
}

}  // namespace rd::sim
