#pragma once
// Where the host's end of rd robot's simulated modem is exposed: a pseudo-terminal
// (the host opens it like the real modem's tty) or a UDP port. Both move bytes without
// blocking; the host's tool sees exactly what a real modem's serial port would carry.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace rd::robot {

class HostPort {
   public:
    virtual ~HostPort() = default;
    // What the host has written, up to out.size() bytes; 0 if nothing.
    [[nodiscard]] virtual std::size_t read(std::span<std::uint8_t> out) = 0;
    // Bytes for the host; returns how many were taken (fewer if its buffer is full).
    [[nodiscard]] virtual std::size_t write(std::span<const std::uint8_t> bytes) = 0;
    // The first line rd robot prints: "pty: /dev/pts/N" or "udp: ADDRESS:PORT".
    [[nodiscard]] virtual std::string describe() const = 0;
    // True once when a host has just attached (opened the pty): bytes for the host held
    // back before that are old and are dropped.
    [[nodiscard]] virtual bool take_attached() { return false; }
};

struct PortResult {
    std::unique_ptr<HostPort> port;
    std::string error;  // when port is null
};

// A new pseudo-terminal pair in raw mode at `baud` (the termios speed a client sees);
// the slave side is held open, so the line discipline never echoes and reads never fail.
[[nodiscard]] PortResult open_pty(std::uint32_t baud);
// A UDP socket on address:port: each datagram received is bytes from the host; bytes
// for the host go to whoever sent the last datagram.
[[nodiscard]] PortResult open_udp(const std::string& address, std::uint16_t port);

}  // namespace rd::robot
