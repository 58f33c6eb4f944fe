#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "rd/radio/serial_port.hpp"

namespace rd::radio {
namespace {

class UdpPort final : public SerialPort {
   public:
    UdpPort(int fd, std::string where) : fd_(fd), where_(std::move(where)) {}
    ~UdpPort() override { ::close(fd_); }
    UdpPort(const UdpPort&) = delete;
    UdpPort& operator=(const UdpPort&) = delete;

    Result<std::size_t, PortError> read(std::span<std::uint8_t> out, int wait_ms) override {
        pollfd p{fd_, POLLIN, 0};
        const int ready = ::poll(&p, 1, wait_ms);
        if (ready <= 0) return std::size_t{0};
        const ssize_t n = ::recv(fd_, out.data(), out.size(), 0);
        if (n > 0) return static_cast<std::size_t>(n);
        if (n < 0 && errno == ECONNREFUSED)
            return fail(PortError::NotFound, describe() + ": nothing listens there (is rd robot --udp running?)");
        return std::size_t{0};
    }

    Result<Ok, PortError> write(std::span<const std::uint8_t> bytes) override {
        const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), 0);
        if (n == static_cast<ssize_t>(bytes.size())) return Ok{};
        const int e = errno;
        if (e == ECONNREFUSED)
            return fail(PortError::NotFound, describe() + ": nothing listens there (is rd robot --udp running?)");
        return fail(PortError::Io, describe() + ": send: " + std::strerror(e));
    }

    std::string describe() const override { return "udp:" + where_; }

   private:
    int fd_;
    std::string where_;
};

class UdpListener final : public SerialPort {
   public:
    UdpListener(int fd, std::uint16_t port) : fd_(fd), port_(port) {}
    ~UdpListener() override { ::close(fd_); }
    UdpListener(const UdpListener&) = delete;
    UdpListener& operator=(const UdpListener&) = delete;

    Result<std::size_t, PortError> read(std::span<std::uint8_t> out, int wait_ms) override {
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, wait_ms) <= 0) return std::size_t{0};
        const ssize_t n = ::recv(fd_, out.data(), out.size(), 0);
        return n > 0 ? static_cast<std::size_t>(n) : std::size_t{0};
    }
    Result<Ok, PortError> write(std::span<const std::uint8_t> /*bytes*/) override {
        return fail(PortError::Unsupported, describe() + ": a listening port does not send");
    }
    std::string describe() const override { return "udp:*:" + std::to_string(port_); }

   private:
    int fd_;
    std::uint16_t port_;
};

}  // namespace

Result<std::unique_ptr<SerialPort>, PortError> open_udp_listener(std::uint16_t port) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_ANY);
    const bool ok = fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    const int e = errno;
    if (!ok) {
        if (fd >= 0) ::close(fd);
        const std::string where = "udp:*:" + std::to_string(port);
        if (e == EADDRINUSE) return fail(PortError::Busy, where + ": another program listens there");
        return fail(PortError::Io, where + ": " + std::strerror(e));
    }
    return std::unique_ptr<SerialPort>(std::make_unique<UdpListener>(fd, port));
}

Result<std::unique_ptr<SerialPort>, PortError> open_udp(const std::string& host, std::uint16_t port) {
    const std::string where = host + ":" + std::to_string(port);
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo* found = nullptr;
    if (::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0 || found == nullptr)
        return fail(PortError::NotFound, "udp:" + where + ": cannot resolve " + host);
    const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    const bool ok = fd >= 0 && ::connect(fd, found->ai_addr, found->ai_addrlen) == 0;
    const int e = errno;
    ::freeaddrinfo(found);
    if (!ok) {
        if (fd >= 0) ::close(fd);
        return fail(PortError::Io, "udp:" + where + ": " + std::strerror(e));
    }
    return std::unique_ptr<SerialPort>(std::make_unique<UdpPort>(fd, where));
}

}  // namespace rd::radio
