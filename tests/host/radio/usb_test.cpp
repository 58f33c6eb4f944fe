// The USB-serial transport without hardware: a fake backend for every error path (no
// device, several, no permission, busy, a kernel driver, unplugged mid-frame and back),
// the bridges' set-up requests and FTDI's status bytes; and the real libusb backend
// asked for a device that is not there.
#include <deque>
#include <memory>

#include "fake_modem_port.hpp"
#include "rd/radio/modem_radio.hpp"
#include "rd/radio/usb.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using rd::Failure;
using rd::Ok;
using rd::Result;
using rd::radio::PortError;
using rd::radio::UsbBackend;
using rd::radio::UsbDeviceInfo;
using rd::radio::UsbError;
using rd::radio::UsbHandle;
using rd::radio::UsbOpenOptions;

namespace {

struct Control {
    std::uint8_t type;
    std::uint8_t request;
    std::uint16_t value;
    std::uint16_t index;
    std::vector<std::uint8_t> data;
};

struct FakeDevice {
    UsbDeviceInfo info;
    bool present = true;
    std::optional<UsbError> open_error;
    bool kernel_driver = false;
    std::deque<std::vector<std::uint8_t>> in;  // what bulk IN returns, a transfer at a time
    std::vector<std::uint8_t> written;
    std::size_t gone_after_written = 0;  // > 0: unplugged once this many bytes went out
    std::vector<Control> controls;
    bool detached = false;
};

class FakeHandle final : public UsbHandle {
   public:
    explicit FakeHandle(std::shared_ptr<FakeDevice> d) : d_(std::move(d)) {}
    std::uint16_t in_packet_bytes() const override { return 64; }
    Result<Ok, UsbError> control_out(std::uint8_t type, std::uint8_t request, std::uint16_t value, std::uint16_t index,
                                     std::span<const std::uint8_t> data) override {
        if (!d_->present) return rd::fail(UsbError::Gone, "gone");
        d_->controls.push_back({type, request, value, index, {data.begin(), data.end()}});
        return Ok{};
    }
    Result<std::size_t, UsbError> bulk_in(std::span<std::uint8_t> out, int) override {
        if (!d_->present) return rd::fail(UsbError::Gone, "gone");
        if (d_->in.empty()) return std::size_t{0};
        const auto t = d_->in.front();
        d_->in.pop_front();
        std::copy(t.begin(), t.end(), out.begin());
        return t.size();
    }
    Result<std::size_t, UsbError> bulk_out(std::span<const std::uint8_t> data, int) override {
        if (!d_->present) return rd::fail(UsbError::Gone, "gone");
        std::size_t n = data.size();
        if (d_->gone_after_written > 0 && d_->written.size() + n >= d_->gone_after_written) {
            n = d_->gone_after_written - d_->written.size();  // part of the frame, then the plug is pulled
            d_->written.insert(d_->written.end(), data.begin(), data.begin() + static_cast<std::ptrdiff_t>(n));
            d_->present = false;
            d_->gone_after_written = 0;
            return rd::fail(UsbError::Gone, "LIBUSB_ERROR_NO_DEVICE");
        }
        d_->written.insert(d_->written.end(), data.begin(), data.end());
        return n;
    }

   private:
    std::shared_ptr<FakeDevice> d_;
};

class FakeBackend final : public UsbBackend {
   public:
    Result<std::vector<UsbDeviceInfo>, UsbError> devices(std::uint16_t vid, std::uint16_t pid) override {
        std::vector<UsbDeviceInfo> out;
        for (const auto& d : devices_)
            if (d->present && d->info.vid == vid && d->info.pid == pid) out.push_back(d->info);
        return out;
    }
    Result<std::unique_ptr<UsbHandle>, UsbError> open(const UsbDeviceInfo& info, const UsbOpenOptions& o) override {
        for (const auto& d : devices_) {
            if (!d->present || d->info.address != info.address) continue;
            if (d->open_error) return rd::fail(*d->open_error, std::string(rd::radio::name(*d->open_error)));
            if (d->kernel_driver && !o.detach)
                return rd::fail(UsbError::KernelDriver, "interface 0 is held by a kernel driver");
            d->detached = d->kernel_driver;
            return std::unique_ptr<UsbHandle>(std::make_unique<FakeHandle>(d));
        }
        return rd::fail(UsbError::Gone, "the device went away");
    }
    std::shared_ptr<FakeDevice> plug(std::uint16_t vid, std::uint16_t pid, std::optional<std::string> serial) {
        auto d = std::make_shared<FakeDevice>();
        d->info = {vid, pid, 1, static_cast<std::uint8_t>(devices_.size() + 2), std::move(serial)};
        devices_.push_back(d);
        return d;
    }

   private:
    std::vector<std::shared_ptr<FakeDevice>> devices_;
};

rd::radio::UsbPortOptions ftdi_options() {
    rd::radio::UsbPortOptions o;
    o.vid = 0x0403;
    o.pid = 0x6001;
    o.reconnect_ms = 1;
    return o;
}

}  // namespace

TEST_GROUP(UsbTransport) { std::shared_ptr<FakeBackend> usb = std::make_shared<FakeBackend>(); };

TEST(UsbTransport, NoDeviceSaysWhatToCheck) {
    const auto r = rd::radio::open_usb(usb, ftdi_options());
    CHECK(r.error() == PortError::NotFound);
    STRCMP_CONTAINS("usb:0403:6001: no such USB device plugged in", r.message().c_str());
    usb->plug(0x0403, 0x6001, "AAA");
    auto o = ftdi_options();
    o.serial = "BBB";
    const auto other = rd::radio::open_usb(usb, o);
    CHECK(other.error() == PortError::NotFound);
    STRCMP_CONTAINS("there are: AAA", other.message().c_str());
}

TEST(UsbTransport, TwoDevicesNeedASerialNumber) {
    usb->plug(0x0403, 0x6001, "AAA");
    usb->plug(0x0403, 0x6001, "BBB");
    const auto r = rd::radio::open_usb(usb, ftdi_options());
    CHECK_FALSE(r.ok());
    STRCMP_CONTAINS("2 such devices; name one by its serial number (usb:0403:6001:SERIAL): AAA BBB",
                    r.message().c_str());
    auto o = ftdi_options();
    o.serial = "BBB";
    CHECK(rd::radio::open_usb(usb, o).ok());
}

TEST(UsbTransport, PermissionBusyAndKernelDriverAreTold) {
    auto d = usb->plug(0x0403, 0x6001, "A");
    d->open_error = UsbError::Access;
    auto r = rd::radio::open_usb(usb, ftdi_options());
    CHECK(r.error() == PortError::Permission);
    STRCMP_CONTAINS("udev rule", r.message().c_str());
    d->open_error = UsbError::Busy;
    r = rd::radio::open_usb(usb, ftdi_options());
    CHECK(r.error() == PortError::Busy);
    STRCMP_CONTAINS("another program", r.message().c_str());
    d->open_error.reset();
    d->kernel_driver = true;
    r = rd::radio::open_usb(usb, ftdi_options());
    CHECK(r.error() == PortError::KernelDriver);
    STRCMP_CONTAINS("use tty:/dev/ttyUSB0 instead, or add ?detach=1", r.message().c_str());
    auto o = ftdi_options();
    o.open.detach = true;
    CHECK(rd::radio::open_usb(usb, o).ok());
    CHECK(d->detached);
}

TEST(UsbTransport, FtdiIsSetUpAndItsStatusBytesStripped) {
    auto d = usb->plug(0x0403, 0x6001, "A");
    auto port = rd::radio::open_usb(usb, ftdi_options());
    CHECK(port.ok());
    LONGS_EQUAL(6, d->controls.size());
    const Control& baud = d->controls[2];
    LONGS_EQUAL(0x40, baud.type);
    LONGS_EQUAL(0x03, baud.request);
    LONGS_EQUAL(0x001A, baud.value);            // 115200: 3 MHz / 26
    LONGS_EQUAL(0x0008, d->controls[3].value);  // 8N1
    // Two 64-byte packets in one transfer, each behind two status bytes, and a status-only one.
    std::vector<std::uint8_t> transfer;
    for (int p = 0; p < 2; ++p) {
        transfer.push_back(0x01);
        transfer.push_back(0x60);
        for (int i = 0; i < 62; ++i) transfer.push_back(static_cast<std::uint8_t>(p * 62 + i));
    }
    d->in.push_back(transfer);
    d->in.push_back({0x01, 0x60});
    std::array<std::uint8_t, 512> out{};
    auto n = port.value()->read(out, 5);
    LONGS_EQUAL(124, n.value());
    for (int i = 0; i < 124; ++i) LONGS_EQUAL(i, out[static_cast<std::size_t>(i)]);
    LONGS_EQUAL(0, port.value()->read(out, 5).value());
}

TEST(UsbTransport, Cp210xAndCdcAcmSetUps) {
    auto cp = usb->plug(0x10C4, 0xEA60, "C");
    rd::radio::UsbPortOptions o;
    o.vid = 0x10C4;
    o.pid = 0xEA60;
    CHECK(rd::radio::open_usb(usb, o).ok());
    LONGS_EQUAL(4, cp->controls.size());
    LONGS_EQUAL(0x1E, cp->controls[1].request);
    CHECK(cp->controls[1].data == std::vector<std::uint8_t>({0x00, 0xC2, 0x01, 0x00}));  // 115200 LE
    LONGS_EQUAL(0x0800, cp->controls[2].value);                                          // 8 data bits, N, 1
    auto acm = usb->plug(0x1234, 0x5678, "D");
    o.vid = 0x1234;
    o.pid = 0x5678;
    o.baud = 57600;
    CHECK(rd::radio::open_usb(usb, o).ok());
    LONGS_EQUAL(0x21, acm->controls[0].type);
    LONGS_EQUAL(0x20, acm->controls[0].request);
    CHECK(acm->controls[0].data == std::vector<std::uint8_t>({0x00, 0xE1, 0x00, 0x00, 0, 0, 8}));
}

TEST(UsbTransport, FtdiDivisorsAreTheChipsTable) {
    LONGS_EQUAL(0x001A, rd::radio::ftdi_divisor(115200).value);
    LONGS_EQUAL(115385, rd::radio::ftdi_divisor(115200).actual_baud);
    LONGS_EQUAL(0x4138, rd::radio::ftdi_divisor(9600).value);
    LONGS_EQUAL(0xC04E, rd::radio::ftdi_divisor(38400).value);
    LONGS_EQUAL(0x0000, rd::radio::ftdi_divisor(3000000).value);
    LONGS_EQUAL(0x0001, rd::radio::ftdi_divisor(2000000).value);
    LONGS_EQUAL(0x0002, rd::radio::ftdi_divisor(1500000).value);
}

TEST(UsbTransport, UnpluggedMidFrameThenBackTheFrameGoesAgain) {
    auto d = usb->plug(0x0403, 0x6001, "A");
    auto opened = rd::radio::open_usb(usb, ftdi_options());
    CHECK(opened.ok());
    rd::radio::ModemRadio radio(std::move(opened.value()), {});
    const std::vector<std::uint8_t> frame(40, 0x5A);
    (void)radio.send(std::nullopt, frame);
    d->gone_after_written = 20;  // the plug comes out in the middle of the TBN packet
    rd::radio::RadioEvents events;
    const auto first = radio.poll(1'000'000, 0, events);
    CHECK_FALSE(first.ok());
    STRCMP_CONTAINS("unplugged", first.message().c_str());
    LONGS_EQUAL(20, d->written.size());
    // Still out: the port says so and keeps the frame.
    const auto again = radio.poll(2'000'000, 2, events);
    CHECK_FALSE(again.ok());
    d->present = true;  // plugged back in
    d->written.clear();
    d->controls.clear();
    for (int i = 0; i < 5 && d->written.empty(); ++i) (void)radio.poll(3'000'000 + i, 2, events);
    LONGS_EQUAL(6, d->controls.size());                 // set up again
    LONGS_EQUAL(12 + frame.size(), d->written.size());  // the whole packet, from its start
    bool back = false;
    for (const auto& n : events.notices) back = back || n.find("back again") != std::string::npos;
    CHECK(back);
}

TEST(UsbTransport, TheRealBackendFindsNoSuchDevice) {
    // Real libusb calls: the ids ffff:fffe belong to no device (nor does this container
    // have to have a USB bus: then libusb itself says so, and that is "not found" too).
    auto real = std::shared_ptr<UsbBackend>(rd::radio::make_libusb_backend());
    rd::radio::UsbPortOptions o;
    o.vid = 0xFFFF;
    o.pid = 0xFFFE;
    const auto r = rd::radio::open_usb(real, o);
    CHECK(r.error() == PortError::NotFound);
    STRCMP_CONTAINS("usb:ffff:fffe", r.message().c_str());
}
