#include "rd/vision/udp_receiver.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <utility>

namespace rd::vision {

namespace {

// Reads errno first: building the message may allocate and change it.
std::string errno_text(const std::string& what) {
    const int err = errno;
    return what + ": " + std::strerror(err);
}

}  // namespace

std::string_view name(SocketError e) {
    switch (e) {
        case SocketError::BadAddress: return "bad-address";
        case SocketError::Open: return "open";
        case SocketError::Bind: return "bind";
        case SocketError::Join: return "join";
        case SocketError::Receive: return "receive";
    }
    return "unknown";
}

Result<UdpReceiver, SocketError> UdpReceiver::open(const UdpConfig& config) {
    in_addr group{};
    if (!config.group.empty() &&
        (inet_pton(AF_INET, config.group.c_str(), &group) != 1 || !IN_MULTICAST(ntohl(group.s_addr)))) {
        return fail(SocketError::BadAddress, "not an IPv4 multicast group: " + config.group);
    }
    in_addr iface{};
    iface.s_addr = htonl(INADDR_ANY);
    if (!config.interface_ip.empty() && inet_pton(AF_INET, config.interface_ip.c_str(), &iface) != 1) {
        return fail(SocketError::BadAddress, "not an IPv4 interface address: " + config.interface_ip);
    }
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return fail(SocketError::Open, errno_text("socket"));
    UdpReceiver rx(fd, config.port);  // closes fd on every early return below

    const int one = 1;
    // Several programs (rd, the view, a logger) listen to the same multicast port.
    (void)::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_port = htons(config.port);
    local.sin_addr.s_addr = htonl(INADDR_ANY);
    if (::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
        return fail(SocketError::Bind, errno_text("bind"));
    }
    socklen_t len = sizeof local;
    if (::getsockname(fd, reinterpret_cast<sockaddr*>(&local), &len) == 0) rx.port_ = ntohs(local.sin_port);
    if (!config.group.empty()) {
        ip_mreq req{};
        req.imr_multiaddr = group;
        req.imr_interface = iface;
        if (::setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &req, sizeof req) != 0) {
            return fail(SocketError::Join, errno_text("IP_ADD_MEMBERSHIP " + config.group));
        }
    }
    return rx;
}

UdpReceiver::UdpReceiver(UdpReceiver&& other) noexcept : fd_(std::exchange(other.fd_, -1)), port_(other.port_) {}

UdpReceiver& UdpReceiver::operator=(UdpReceiver&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = std::exchange(other.fd_, -1);
        port_ = other.port_;
    }
    return *this;
}

UdpReceiver::~UdpReceiver() {
    if (fd_ >= 0) ::close(fd_);
}

bool UdpReceiver::wait_any(std::span<const UdpReceiver* const> receivers, int timeout_ms) {
    constexpr std::size_t kMaxSockets = 8;
    std::array<pollfd, kMaxSockets> fds{};
    const std::size_t n = std::min(receivers.size(), kMaxSockets);
    for (std::size_t i = 0; i < n; ++i) fds[i] = pollfd{receivers[i]->fd_, POLLIN, 0};
    return ::poll(fds.data(), static_cast<nfds_t>(n), timeout_ms) > 0;
}

Result<std::optional<std::size_t>, SocketError> UdpReceiver::receive(std::span<std::uint8_t> buffer, int timeout_ms) {
    // Without a wait the non-blocking read alone says whether one waits: one system call, not two.
    if (timeout_ms != 0) {
        pollfd p{fd_, POLLIN, 0};
        const int ready = ::poll(&p, 1, timeout_ms);
        if (ready < 0) {
            if (errno == EINTR) return std::optional<std::size_t>{};
            return fail(SocketError::Receive, errno_text("poll"));
        }
        if (ready == 0) return std::optional<std::size_t>{};
    }
    const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT | MSG_TRUNC);
    if (n < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return std::optional<std::size_t>{};
        return fail(SocketError::Receive, errno_text("recv"));
    }
    const auto size = static_cast<std::size_t>(n);
    if (size > buffer.size()) {
        return fail(SocketError::Receive, "datagram of " + std::to_string(size) + " bytes truncated");
    }
    return std::optional<std::size_t>{size};
}

Result<std::size_t, SocketError> UdpReceiver::receive_waiting(std::span<const std::span<std::uint8_t>> buffers,
                                                              std::span<std::size_t> sizes) {
    constexpr std::size_t kMaxBatch = 16;
    const std::size_t n = std::min({buffers.size(), sizes.size(), kMaxBatch});
    if (n == 0) return std::size_t{0};
    std::array<iovec, kMaxBatch> iov{};
    std::array<mmsghdr, kMaxBatch> messages{};
    for (std::size_t i = 0; i < n; ++i) {
        iov[i] = iovec{buffers[i].data(), buffers[i].size()};
        messages[i].msg_hdr.msg_iov = &iov[i];
        messages[i].msg_hdr.msg_iovlen = 1;
    }
    const int got = ::recvmmsg(fd_, messages.data(), static_cast<unsigned>(n), MSG_DONTWAIT, nullptr);
    if (got < 0) {
        if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return std::size_t{0};
        return fail(SocketError::Receive, errno_text("recvmmsg"));
    }
    for (std::size_t i = 0; i < static_cast<std::size_t>(got); ++i) {
        if ((messages[i].msg_hdr.msg_flags & MSG_TRUNC) != 0)
            return fail(SocketError::Receive,
                        "a datagram larger than " + std::to_string(buffers[i].size()) + " bytes truncated");
        sizes[i] = messages[i].msg_len;
    }
    return static_cast<std::size_t>(got);
}

}  // namespace rd::vision
