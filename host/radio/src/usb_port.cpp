#include <chrono>
#include <thread>

#include "rd/radio/usb.hpp"

namespace rd::radio {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kWriteTimeoutMs = 500;

// FTDI vendor requests (libftdi's names) and their values.
constexpr std::uint8_t kFtdiOut = 0x40;  // vendor, device, host to device
constexpr std::uint8_t kFtdiReset = 0x00;
constexpr std::uint8_t kFtdiModemCtrl = 0x01;
constexpr std::uint8_t kFtdiFlowCtrl = 0x02;
constexpr std::uint8_t kFtdiBaudRate = 0x03;
constexpr std::uint8_t kFtdiData = 0x04;
constexpr std::uint8_t kFtdiLatency = 0x09;
constexpr std::uint16_t kFtdi8N1 = 0x0008;
constexpr std::uint16_t kFtdiDtrRtsHigh = 0x0303;
constexpr std::uint16_t kFtdiLatencyMs = 2;  // the bridge holds IN data at most this long
constexpr std::size_t kFtdiStatusBytes = 2;  // at the start of every IN packet
// Silicon Labs CP210x (AN571).
constexpr std::uint8_t kCp210xOut = 0x41;  // vendor, interface, host to device
constexpr std::uint8_t kCp210xIfcEnable = 0x00;
constexpr std::uint8_t kCp210xLineCtl = 0x03;
constexpr std::uint8_t kCp210xMhs = 0x07;
constexpr std::uint8_t kCp210xBaudRate = 0x1E;
constexpr std::uint16_t kCp210x8N1 = 0x0800;
constexpr std::uint16_t kCp210xDtrRts = 0x0303;
// CDC-ACM (USB CDC PSTN subclass).
constexpr std::uint8_t kCdcOut = 0x21;  // class, interface, host to device
constexpr std::uint8_t kCdcSetLineCoding = 0x20;
constexpr std::uint8_t kCdcSetControlLineState = 0x22;

PortError port_error(UsbError e) {
    switch (e) {
        case UsbError::NoBus:
        case UsbError::NotFound: return PortError::NotFound;
        case UsbError::Access: return PortError::Permission;
        case UsbError::Busy: return PortError::Busy;
        case UsbError::KernelDriver: return PortError::KernelDriver;
        case UsbError::Gone: return PortError::Gone;
        case UsbError::Timeout:
        case UsbError::Io: return PortError::Io;
    }
    return PortError::Io;
}

std::string hex4(std::uint16_t v) {
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string s(4, '0');
    for (int i = 3; i >= 0; --i, v = static_cast<std::uint16_t>(v >> 4))
        s[static_cast<std::size_t>(i)] = kDigits[v & 0xF];
    return s;
}

Result<Ok, UsbError> configure(UsbHandle& h, UsbBridge bridge, std::uint32_t baud, int interface) {
    const auto iface = static_cast<std::uint16_t>(interface);
    const auto le32 = [](std::uint32_t v) {
        return std::array<std::uint8_t, 4>{static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8),
                                           static_cast<std::uint8_t>(v >> 16), static_cast<std::uint8_t>(v >> 24)};
    };
    const std::span<const std::uint8_t> none;
    switch (bridge) {
        case UsbBridge::Ftdi: {
            const auto port = static_cast<std::uint16_t>(iface + 1);  // FTDI counts its ports from 1
            const FtdiDivisor d = ftdi_divisor(baud);
            for (const auto& [request, value, index] : {std::array<std::uint16_t, 3>{kFtdiReset, 0, port},
                                                        {kFtdiFlowCtrl, 0, port},
                                                        {kFtdiBaudRate, d.value, d.index},
                                                        {kFtdiData, kFtdi8N1, port},
                                                        {kFtdiLatency, kFtdiLatencyMs, port},
                                                        {kFtdiModemCtrl, kFtdiDtrRtsHigh, port}}) {
                if (auto r = h.control_out(kFtdiOut, static_cast<std::uint8_t>(request), value, index, none); !r)
                    return r;
            }
            return Ok{};
        }
        case UsbBridge::Cp210x: {
            const auto rate = le32(baud);
            if (auto r = h.control_out(kCp210xOut, kCp210xIfcEnable, 1, iface, none); !r) return r;
            if (auto r = h.control_out(kCp210xOut, kCp210xBaudRate, 0, iface, rate); !r) return r;
            if (auto r = h.control_out(kCp210xOut, kCp210xLineCtl, kCp210x8N1, iface, none); !r) return r;
            return h.control_out(kCp210xOut, kCp210xMhs, kCp210xDtrRts, iface, none);
        }
        case UsbBridge::CdcAcm: {
            const auto rate = le32(baud);
            const std::array<std::uint8_t, 7> coding{rate[0], rate[1], rate[2], rate[3], 0, 0, 8};  // 1 stop, no parity
            if (auto r = h.control_out(kCdcOut, kCdcSetLineCoding, 0, iface, coding); !r) return r;
            return h.control_out(kCdcOut, kCdcSetControlLineState, 0x0003, iface, none);
        }
    }
    return Ok{};
}

class UsbSerialPort final : public SerialPort {
   public:
    UsbSerialPort(std::shared_ptr<UsbBackend> backend, UsbPortOptions options)
        : backend_(std::move(backend)),
          options_(std::move(options)),
          bridge_(bridge_for(options_.vid, options_.chip)) {}

    Result<Ok, PortError> connect() {
        auto listed = backend_->devices(options_.vid, options_.pid);
        if (!listed) return fail(port_error(listed.error()), where() + ": " + listed.message());
        std::vector<UsbDeviceInfo> matching;
        for (const auto& d : listed.value())
            if (!options_.serial || d.serial == options_.serial) matching.push_back(d);
        if (matching.empty()) {
            std::string others;
            if (options_.serial) {
                for (const auto& d : listed.value()) others += " " + d.serial.value_or("(serial unreadable)");
            }
            return fail(PortError::NotFound,
                        where() + ": no such USB device plugged in" +
                            (others.empty() ? std::string(" (lsusb lists what is)") : "; there are:" + others));
        }
        if (matching.size() > 1) {
            std::string serials;
            for (const auto& d : matching) serials += " " + d.serial.value_or("(unreadable)");
            return fail(PortError::Busy, where() + ": " + std::to_string(matching.size()) +
                                             " such devices; name one by its serial number (usb:" + hex4(options_.vid) +
                                             ":" + hex4(options_.pid) + ":SERIAL):" + serials);
        }
        auto opened = backend_->open(matching.front(), options_.open);
        if (!opened) {
            std::string hint;
            switch (opened.error()) {
                case UsbError::Access: hint = " (a udev rule giving you the device, or run as root)"; break;
                case UsbError::Busy: hint = " (another program has it: another rd, or a serial terminal)"; break;
                case UsbError::KernelDriver:
                    hint = " (the kernel's serial driver has it: use tty:/dev/ttyUSB0 instead, or add ?detach=1)";
                    break;
                default: break;
            }
            return fail(port_error(opened.error()), where() + ": " + opened.message() + hint);
        }
        handle_ = std::move(opened.value());
        if (auto c = configure(*handle_, bridge_, options_.baud, options_.open.interface); !c) {
            handle_.reset();
            return fail(port_error(c.error()),
                        where() + ": setting up the " + std::string(name(bridge_)) + " bridge: " + c.message());
        }
        return Ok{};
    }

    Result<std::size_t, PortError> read(std::span<std::uint8_t> out, int wait_ms) override {
        if (!handle_ && !reconnect(wait_ms)) return std::size_t{0};
        const auto got = handle_->bulk_in(std::span(buffer_), wait_ms);
        if (!got) return lost(got.error(), got.message());
        return take_payload(std::span(buffer_).first(got.value()), out);
    }

    Result<Ok, PortError> write(std::span<const std::uint8_t> bytes) override {
        if (!handle_ && !reconnect(0))
            return fail(PortError::Gone, where() + ": unplugged; waiting for it to come back");
        while (!bytes.empty()) {
            const auto sent = handle_->bulk_out(bytes, kWriteTimeoutMs);
            if (!sent) {
                auto r = lost(sent.error(), sent.message());
                return fail(r.error(), r.message());
            }
            if (sent.value() == 0) return fail(PortError::Io, where() + ": the bridge takes no data (flow control?)");
            bytes = bytes.subspan(sent.value());
        }
        return Ok{};
    }

    std::string describe() const override {
        return where() + " (" + std::string(name(bridge_)) + ") at " + std::to_string(options_.baud) + " baud";
    }
    std::string take_notice() override { return std::exchange(notice_, {}); }

   private:
    std::string where() const {
        return "usb:" + hex4(options_.vid) + ":" + hex4(options_.pid) + (options_.serial ? ":" + *options_.serial : "");
    }

    // FTDI puts two status bytes at the start of every IN packet; the others send data only.
    std::size_t take_payload(std::span<const std::uint8_t> in, std::span<std::uint8_t> out) const {
        if (bridge_ != UsbBridge::Ftdi) {
            const std::size_t n = std::min(in.size(), out.size());
            std::copy_n(in.begin(), n, out.begin());
            return n;
        }
        const std::size_t packet = std::max<std::size_t>(handle_->in_packet_bytes(), kFtdiStatusBytes + 1);
        std::size_t n = 0;
        for (std::size_t at = 0; at < in.size(); at += packet) {
            const auto chunk = in.subspan(at, std::min(packet, in.size() - at));
            for (std::size_t i = kFtdiStatusBytes; i < chunk.size() && n < out.size(); ++i) out[n++] = chunk[i];
        }
        return n;
    }

    Result<std::size_t, PortError> lost(UsbError e, const std::string& message) {
        if (e == UsbError::Timeout) return std::size_t{0};
        if (e != UsbError::Gone) return fail(port_error(e), where() + ": " + message);
        handle_.reset();
        last_attempt_ = Clock::now();
        return fail(PortError::Gone,
                    where() + ": unplugged; looking for it every " + std::to_string(options_.reconnect_ms) + " ms");
    }

    bool reconnect(int wait_ms) {
        const auto due = last_attempt_ + std::chrono::milliseconds(options_.reconnect_ms);
        if (Clock::now() < due) {
            std::this_thread::sleep_until(std::min(due, Clock::now() + std::chrono::milliseconds(wait_ms)));
            if (Clock::now() < due) return false;
        }
        last_attempt_ = Clock::now();
        if (!connect()) return false;
        notice_ = where() + ": back again";
        return true;
    }

    std::shared_ptr<UsbBackend> backend_;
    UsbPortOptions options_;
    UsbBridge bridge_;
    std::unique_ptr<UsbHandle> handle_;
    std::array<std::uint8_t, 1024> buffer_{};
    Clock::time_point last_attempt_{};
    std::string notice_;
};

}  // namespace

std::string_view name(UsbError e) {
    switch (e) {
        case UsbError::NoBus: return "no USB";
        case UsbError::NotFound: return "not found";
        case UsbError::Access: return "access denied";
        case UsbError::Busy: return "busy";
        case UsbError::KernelDriver: return "held by a kernel driver";
        case UsbError::Gone: return "gone";
        case UsbError::Timeout: return "timeout";
        case UsbError::Io: return "I/O error";
    }
    return "?";
}

std::string_view name(UsbBridge bridge) {
    switch (bridge) {
        case UsbBridge::Ftdi: return "FTDI";
        case UsbBridge::Cp210x: return "CP210x";
        case UsbBridge::CdcAcm: return "CDC-ACM";
    }
    return "?";
}

UsbBridge bridge_for(std::uint16_t vid, std::string_view chip) {
    if (chip == "ftdi") return UsbBridge::Ftdi;
    if (chip == "cp210x") return UsbBridge::Cp210x;
    if (chip == "cdc-acm") return UsbBridge::CdcAcm;
    if (vid == 0x0403) return UsbBridge::Ftdi;
    if (vid == 0x10C4) return UsbBridge::Cp210x;
    return UsbBridge::CdcAcm;
}

FtdiDivisor ftdi_divisor(std::uint32_t baud) {
    // libftdi's ftdi_to_clkbits for the 3 MHz (48 MHz / 16) parts: eighths of the divisor,
    // coded in the top bits as 0, 1/2, 1/4, 1/8, 3/8, 5/8, 3/4, 7/8.
    static constexpr std::uint32_t kFracCode[8] = {0, 3, 2, 4, 1, 5, 6, 7};
    constexpr std::uint32_t kClock = 48'000'000;
    if (baud == 0) baud = 1;
    std::uint32_t encoded = 0;
    std::uint32_t actual = 0;
    if (baud >= kClock / 16) {
        encoded = 0;
        actual = kClock / 16;
    } else if (baud >= kClock / 24) {
        encoded = 1;
        actual = kClock / 24;
    } else if (baud >= kClock / 32) {
        encoded = 2;
        actual = kClock / 32;
    } else {
        const std::uint32_t sixteenths = kClock / baud;
        std::uint32_t eighths = (sixteenths + 1) / 2;
        if (eighths > 0x1FFFF) eighths = 0x1FFFF;
        actual = (kClock / eighths + 1) / 2;
        encoded = (eighths >> 3) | (kFracCode[eighths & 7] << 14);
    }
    return {static_cast<std::uint16_t>(encoded & 0xFFFF), static_cast<std::uint16_t>(encoded >> 16), actual};
}

Result<std::unique_ptr<SerialPort>, PortError> open_usb(std::shared_ptr<UsbBackend> backend,
                                                        const UsbPortOptions& options) {
    auto port = std::make_unique<UsbSerialPort>(std::move(backend), options);
    if (auto c = port->connect(); !c) return fail(c.error(), c.message());
    return std::unique_ptr<SerialPort>(std::move(port));
}

}  // namespace rd::radio
