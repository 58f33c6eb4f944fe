#pragma once
// The Futaba modem through a USB-serial bridge, driven from user space with libusb
// (usb:VID:PID[:SERIAL] in --radio): the device is found by its ids or serial number,
// the bridge set to the modem's baud rate and 8N1, and the modem's bytes moved over the
// bridge's bulk endpoints. Three bridges: FTDI (FT232R and kin: vendor requests, two
// status bytes in front of every IN packet), Silicon Labs CP210x (vendor requests) and
// CDC-ACM (the USB class requests). Clean errors when the device is absent, held by
// another program or a kernel driver, or unplugged; after an unplug the port keeps
// looking for the device (every half second) and carries on when it is back.
//
// The USB calls sit behind UsbBackend so the error paths are tested without hardware
// (a fake backend); make_libusb_backend() is the real one.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rd/radio/serial_port.hpp"
#include "rd/result.hpp"

namespace rd::radio {

enum class UsbError : std::uint8_t {
    NoBus,         // libusb could not start (no USB in this machine or container)
    NotFound,      // no such device
    Access,        // not allowed to open it
    Busy,          // its interface is claimed by another program
    KernelDriver,  // a kernel driver has its interface
    Gone,          // it went away (unplugged)
    Timeout,
    Io,
};
[[nodiscard]] std::string_view name(UsbError e);

struct UsbDeviceInfo {
    std::uint16_t vid = 0;
    std::uint16_t pid = 0;
    std::uint8_t bus = 0;
    std::uint8_t address = 0;
    std::optional<std::string> serial;  // nullopt: could not be read (permissions)
};

struct UsbOpenOptions {
    int interface = 0;
    bool detach = false;  // detach a kernel driver that holds the interface (and give it back at close)
};

// An opened device with its interface claimed.
class UsbHandle {
   public:
    virtual ~UsbHandle() = default;
    [[nodiscard]] virtual std::uint16_t in_packet_bytes() const = 0;  // the bulk IN endpoint's packet size
    [[nodiscard]] virtual Result<Ok, UsbError> control_out(std::uint8_t request_type, std::uint8_t request,
                                                           std::uint16_t value, std::uint16_t index,
                                                           std::span<const std::uint8_t> data) = 0;
    // Bytes from the bulk IN endpoint within timeout_ms (0 when none came).
    [[nodiscard]] virtual Result<std::size_t, UsbError> bulk_in(std::span<std::uint8_t> out, int timeout_ms) = 0;
    [[nodiscard]] virtual Result<std::size_t, UsbError> bulk_out(std::span<const std::uint8_t> data,
                                                                 int timeout_ms) = 0;
};

class UsbBackend {
   public:
    virtual ~UsbBackend() = default;
    // The devices with these ids now plugged in.
    [[nodiscard]] virtual Result<std::vector<UsbDeviceInfo>, UsbError> devices(std::uint16_t vid,
                                                                               std::uint16_t pid) = 0;
    [[nodiscard]] virtual Result<std::unique_ptr<UsbHandle>, UsbError> open(const UsbDeviceInfo& device,
                                                                            const UsbOpenOptions& options) = 0;
};

[[nodiscard]] std::unique_ptr<UsbBackend> make_libusb_backend();

enum class UsbBridge : std::uint8_t { Ftdi, Cp210x, CdcAcm };
[[nodiscard]] std::string_view name(UsbBridge bridge);
// The bridge a vendor id means (0403 FTDI, 10c4 Silicon Labs), or CDC-ACM; `chip` overrides.
[[nodiscard]] UsbBridge bridge_for(std::uint16_t vid, std::string_view chip);
// FTDI's baud divisor for FT232R/FT230X/BM parts (3 MHz with eighths): wValue, wIndex.
struct FtdiDivisor {
    std::uint16_t value = 0;
    std::uint16_t index = 0;
    std::uint32_t actual_baud = 0;
};
[[nodiscard]] FtdiDivisor ftdi_divisor(std::uint32_t baud);

struct UsbPortOptions {
    std::uint16_t vid = 0;
    std::uint16_t pid = 0;
    std::optional<std::string> serial;
    std::string chip;  // "", "ftdi", "cp210x", "cdc-acm"
    std::uint32_t baud = 115200;
    UsbOpenOptions open{};
    int reconnect_ms = 500;
};

// The bridge as a SerialPort. Opens at once (errors: NotFound, Permission, Busy,
// KernelDriver, Unsupported, with what to check); later, an unplug is reported once
// (Gone) and the port reconnects when the device is back.
[[nodiscard]] Result<std::unique_ptr<SerialPort>, PortError> open_usb(std::shared_ptr<UsbBackend> backend,
                                                                      const UsbPortOptions& options);

}  // namespace rd::radio
