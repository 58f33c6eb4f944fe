#pragma once
// A modem's serial port as the host sees it: bytes both ways, no framing. Every
// transport that reaches a Futaba modem (a tty, a USB-serial bridge through libusb,
// rd robot's UDP port, simulated robots in this process) is one of these; the modem
// protocol on top (modem_radio.hpp) is the same for all.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "rd/result.hpp"

namespace rd::radio {

enum class PortError : std::uint8_t {
    NotFound,      // no such device (not plugged in, wrong path or ids)
    Permission,    // the device exists but may not be opened (udev rules, group)
    Busy,          // another program holds it
    KernelDriver,  // a kernel driver holds the USB interface
    Gone,          // it went away while open (unplugged)
    Unsupported,   // it is not a serial port, or not a bridge this code knows
    Io,            // a read or write failed
};
[[nodiscard]] std::string_view name(PortError e);

class SerialPort {
   public:
    virtual ~SerialPort() = default;
    // Waits at most wait_ms for bytes (0: does not wait); 0 bytes when none came.
    [[nodiscard]] virtual Result<std::size_t, PortError> read(std::span<std::uint8_t> out, int wait_ms) = 0;
    // Writes all of `bytes` (waiting for room for a short while) or fails.
    [[nodiscard]] virtual Result<Ok, PortError> write(std::span<const std::uint8_t> bytes) = 0;
    // For messages: "tty:/dev/ttyUSB0 at 115200 baud".
    [[nodiscard]] virtual std::string describe() const = 0;
    // Something the user should hear about (a USB modem unplugged, back again), once.
    [[nodiscard]] virtual std::string take_notice() { return {}; }
};

// A tty in raw mode (8N1, no flow control, no echo) at `baud`, its input flushed: bytes
// that waited in it before we opened it (old telemetry in a pty) are dropped.
[[nodiscard]] Result<std::unique_ptr<SerialPort>, PortError> open_tty(const std::string& path, std::uint32_t baud);
// rd robot --udp's port: each datagram we send is bytes to the modem, each one back
// bytes from it.
[[nodiscard]] Result<std::unique_ptr<SerialPort>, PortError> open_udp(const std::string& host, std::uint16_t port);
// Datagrams from anyone to UDP `port` on every interface (grSim's robot status); it
// cannot write. Busy when another program has the port.
[[nodiscard]] Result<std::unique_ptr<SerialPort>, PortError> open_udp_listener(std::uint16_t port);

}  // namespace rd::radio
