#include <fcntl.h>
#include <sys/inotify.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "rd/robot/host_port.hpp"

namespace rd::robot {
namespace {

std::string os_error(const std::string& what) { return what + ": " + std::strerror(errno); }

// The termios speed constant for a baud rate, or B0 when it has none (the line still
// runs at `baud` in the model; only what stty shows differs).
speed_t termios_speed(std::uint32_t baud) {
    constexpr std::array<std::pair<std::uint32_t, speed_t>, 12> kSpeeds{{{1200, B1200},
                                                                         {2400, B2400},
                                                                         {4800, B4800},
                                                                         {9600, B9600},
                                                                         {19200, B19200},
                                                                         {38400, B38400},
                                                                         {57600, B57600},
                                                                         {115200, B115200},
                                                                         {230400, B230400},
                                                                         {460800, B460800},
                                                                         {921600, B921600},
                                                                         {1000000, B1000000}}};
    for (const auto& [rate, speed] : kSpeeds)
        if (rate == baud) return speed;
    return B0;
}

// The pty's slave side stays open here (so its line settings hold and nothing echoes),
// which also means bytes for the host would pile up in it while no host has it open, and
// the next host to open it would read old telemetry first. A real serial port drops what
// comes while nobody has it open, and this one does the same: inotify tells when a host
// opens or closes the slave; while none has it, bytes for the host are dropped, and at an
// open what is left in the slave's input queue is flushed.
class PtyPort final : public HostPort {
   public:
    PtyPort(int master, int slave, int watch, std::string path)
        : master_(master), slave_(slave), watch_(watch), path_(std::move(path)) {}
    ~PtyPort() override {
        if (watch_ >= 0) ::close(watch_);
        ::close(slave_);
        ::close(master_);
    }
    PtyPort(const PtyPort&) = delete;
    PtyPort& operator=(const PtyPort&) = delete;

    std::size_t read(std::span<std::uint8_t> out) override {
        follow_hosts();
        const ssize_t n = ::read(master_, out.data(), out.size());
        return n > 0 ? static_cast<std::size_t>(n) : 0;  // EAGAIN: nothing written
    }
    std::size_t write(std::span<const std::uint8_t> bytes) override {
        follow_hosts();
        if (watch_ >= 0 && hosts_ <= 0) return bytes.size();  // nobody has the port open: gone, as on a tty
        const ssize_t n = ::write(master_, bytes.data(), bytes.size());
        return n > 0 ? static_cast<std::size_t>(n) : 0;  // EAGAIN: the host is not reading
    }
    bool take_attached() override { return std::exchange(attached_, false); }
    std::string describe() const override { return "pty: " + path_; }

   private:
    void follow_hosts() {
        if (watch_ < 0) return;
        alignas(inotify_event) std::array<char, 1024> buffer{};
        for (;;) {
            const ssize_t n = ::read(watch_, buffer.data(), buffer.size());
            if (n <= 0) return;
            for (ssize_t at = 0; at < n;) {
                inotify_event event{};
                std::memcpy(&event, buffer.data() + at, sizeof event);
                if ((event.mask & IN_OPEN) != 0) {
                    ++hosts_;
                    (void)::tcflush(slave_, TCIFLUSH);  // what waited for a reader is old now
                    attached_ = true;
                }
                if ((event.mask & (IN_CLOSE_WRITE | IN_CLOSE_NOWRITE)) != 0) --hosts_;
                at += static_cast<ssize_t>(sizeof(inotify_event) + event.len);
            }
        }
    }

    int master_;
    int slave_;
    int watch_;  // inotify on the slave's path; -1 if the system refused it (then nothing is dropped)
    int hosts_ = 0;
    bool attached_ = false;
    std::string path_;
};

}  // namespace

PortResult open_pty(std::uint32_t baud) {
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0) return {nullptr, os_error("posix_openpt")};
    if (::grantpt(master) != 0 || ::unlockpt(master) != 0) {
        const std::string e = os_error("grantpt/unlockpt");
        ::close(master);
        return {nullptr, e};
    }
    const char* name = ::ptsname(master);
    if (name == nullptr) {
        const std::string e = os_error("ptsname");
        ::close(master);
        return {nullptr, e};
    }
    const std::string path = name;
    const int slave = ::open(path.c_str(), O_RDWR | O_NOCTTY);
    if (slave < 0) {
        const std::string e = os_error("open " + path);
        ::close(master);
        return {nullptr, e};
    }
    termios tio{};
    if (::tcgetattr(slave, &tio) == 0) {
        ::cfmakeraw(&tio);
        if (const speed_t s = termios_speed(baud); s != B0) {
            (void)::cfsetispeed(&tio, s);
            (void)::cfsetospeed(&tio, s);
        }
        (void)::tcsetattr(slave, TCSANOW, &tio);
    }
    const int flags = ::fcntl(master, F_GETFL);
    if (flags < 0 || ::fcntl(master, F_SETFL, flags | O_NONBLOCK) != 0) {
        const std::string e = os_error("fcntl");
        ::close(slave);
        ::close(master);
        return {nullptr, e};
    }
    // Watched after our own open, so only the hosts' opens and closes count.
    int watch = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (watch >= 0 && ::inotify_add_watch(watch, path.c_str(), IN_OPEN | IN_CLOSE_WRITE | IN_CLOSE_NOWRITE) < 0) {
        ::close(watch);
        watch = -1;
    }
    return {std::make_unique<PtyPort>(master, slave, watch, path), ""};
}

}  // namespace rd::robot
