#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <utility>

#include "rd/radio/serial_port.hpp"

namespace rd::radio {
namespace {

constexpr int kWriteWaitMs = 500;

speed_t termios_speed(std::uint32_t baud) {
    constexpr std::array<std::pair<std::uint32_t, speed_t>, 18> kSpeeds{{{300, B300},
                                                                         {600, B600},
                                                                         {1200, B1200},
                                                                         {2400, B2400},
                                                                         {4800, B4800},
                                                                         {9600, B9600},
                                                                         {19200, B19200},
                                                                         {38400, B38400},
                                                                         {57600, B57600},
                                                                         {115200, B115200},
                                                                         {230400, B230400},
                                                                         {460800, B460800},
                                                                         {500000, B500000},
                                                                         {576000, B576000},
                                                                         {921600, B921600},
                                                                         {1000000, B1000000},
                                                                         {2000000, B2000000},
                                                                         {4000000, B4000000}}};
    for (const auto& [rate, code] : kSpeeds)
        if (rate == baud) return code;
    return B0;
}

PortError error_of(int e) {
    switch (e) {
        case ENOENT:
        case ENODEV:
        case ENXIO: return PortError::NotFound;
        case EACCES:
        case EPERM: return PortError::Permission;
        case EBUSY: return PortError::Busy;
        case EIO: return PortError::Gone;  // a USB tty unplugged while open
        default: return PortError::Io;
    }
}

class TtyPort final : public SerialPort {
   public:
    TtyPort(int fd, std::string path, std::uint32_t baud) : fd_(fd), path_(std::move(path)), baud_(baud) {}
    ~TtyPort() override { ::close(fd_); }
    TtyPort(const TtyPort&) = delete;
    TtyPort& operator=(const TtyPort&) = delete;

    Result<std::size_t, PortError> read(std::span<std::uint8_t> out, int wait_ms) override {
        pollfd p{fd_, POLLIN, 0};
        const int ready = ::poll(&p, 1, wait_ms);
        if (ready < 0) return errno == EINTR ? Result<std::size_t, PortError>(std::size_t{0}) : failure("poll");
        if (ready == 0) return std::size_t{0};
        if ((p.revents & (POLLERR | POLLNVAL)) != 0)
            return fail(PortError::Gone, describe() + ": the device went away");
        const ssize_t n = ::read(fd_, out.data(), out.size());
        if (n > 0) return static_cast<std::size_t>(n);
        if (n == 0 || errno == EIO) return fail(PortError::Gone, describe() + ": the device went away");
        if (errno == EAGAIN || errno == EINTR) return std::size_t{0};
        return failure("read");
    }

    Result<Ok, PortError> write(std::span<const std::uint8_t> bytes) override {
        while (!bytes.empty()) {
            const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
            if (n > 0) {
                bytes = bytes.subspan(static_cast<std::size_t>(n));
                continue;
            }
            if (n < 0 && errno == EINTR) continue;
            if (n < 0 && errno != EAGAIN) return failure("write");
            pollfd p{fd_, POLLOUT, 0};
            if (::poll(&p, 1, kWriteWaitMs) <= 0)
                return fail(PortError::Io, describe() + ": writing blocked for " + std::to_string(kWriteWaitMs) +
                                               " ms (flow control? nothing reading the other end?)");
        }
        return Ok{};
    }

    std::string describe() const override { return "tty:" + path_ + " at " + std::to_string(baud_) + " baud"; }

   private:
    Failure<PortError> failure(const char* what) const {
        const int e = errno;
        return fail(error_of(e), describe() + ": " + what + ": " + std::strerror(e));
    }

    int fd_;
    std::string path_;
    std::uint32_t baud_;
};

}  // namespace

std::string_view name(PortError e) {
    switch (e) {
        case PortError::NotFound: return "not found";
        case PortError::Permission: return "permission denied";
        case PortError::Busy: return "busy";
        case PortError::KernelDriver: return "held by a kernel driver";
        case PortError::Gone: return "gone";
        case PortError::Unsupported: return "unsupported";
        case PortError::Io: return "I/O error";
    }
    return "?";
}

Result<std::unique_ptr<SerialPort>, PortError> open_tty(const std::string& path, std::uint32_t baud) {
    const speed_t speed = termios_speed(baud);
    if (speed == B0)
        return fail(PortError::Unsupported,
                    "tty:" + path + ": " + std::to_string(baud) + " baud is not a rate termios knows");
    const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        const int e = errno;
        std::string hint;
        if (e == ENOENT) hint = " (is the modem plugged in? ls /dev/ttyUSB* /dev/ttyACM*)";
        if (e == EACCES) hint = " (add yourself to the dialout group, or a udev rule)";
        return fail(error_of(e), "tty:" + path + ": " + std::strerror(e) + hint);
    }
    // An exclusive open: a second program on the same modem would split its replies.
    // (Not fatal if refused.)
    (void)::ioctl(fd, TIOCEXCL);
    termios tio{};
    if (::tcgetattr(fd, &tio) != 0) {
        const int e = errno;
        ::close(fd);
        return fail(PortError::Unsupported, "tty:" + path + ": not a serial port (" + std::strerror(e) + ")");
    }
    ::cfmakeraw(&tio);
    tio.c_cflag |= CLOCAL | CREAD;
    tio.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS | CSTOPB | PARENB);
    tio.c_cc[VMIN] = 0;
    tio.c_cc[VTIME] = 0;
    (void)::cfsetispeed(&tio, speed);
    (void)::cfsetospeed(&tio, speed);
    if (::tcsetattr(fd, TCSANOW, &tio) != 0) {
        const int e = errno;
        ::close(fd);
        return fail(PortError::Unsupported, "tty:" + path + ": cannot set raw mode: " + std::strerror(e));
    }
    (void)::tcflush(fd, TCIOFLUSH);  // nothing old: what waited in the tty before we opened it
    return std::unique_ptr<SerialPort>(std::make_unique<TtyPort>(fd, path, baud));
}

}  // namespace rd::radio
