// The real USB calls (libusb-1.0), behind UsbBackend.
#include <libusb-1.0/libusb.h>

#include "rd/radio/usb.hpp"

namespace rd::radio {
namespace {

UsbError error_of(int code) {
    switch (code) {
        case LIBUSB_ERROR_NO_DEVICE: return UsbError::Gone;
        case LIBUSB_ERROR_NOT_FOUND: return UsbError::NotFound;
        case LIBUSB_ERROR_ACCESS: return UsbError::Access;
        case LIBUSB_ERROR_BUSY: return UsbError::Busy;
        case LIBUSB_ERROR_TIMEOUT: return UsbError::Timeout;
        default: return UsbError::Io;
    }
}

Failure<UsbError> usb_fail(int code, const std::string& what) {
    return fail(error_of(code), what + ": " + libusb_strerror(static_cast<libusb_error>(code)));
}

struct Endpoints {
    std::uint8_t in = 0;
    std::uint8_t out = 0;
    std::uint16_t in_packet = 64;
};

// The first bulk IN and OUT endpoints of the interface's first alternate setting.
bool find_endpoints(libusb_device* device, int interface, Endpoints& found) {
    libusb_config_descriptor* config = nullptr;
    if (libusb_get_active_config_descriptor(device, &config) != 0 || config == nullptr) return false;
    bool ok = false;
    if (interface < config->bNumInterfaces && config->interface[interface].num_altsetting > 0) {
        const libusb_interface_descriptor& alt = config->interface[interface].altsetting[0];
        for (int i = 0; i < alt.bNumEndpoints; ++i) {
            const libusb_endpoint_descriptor& ep = alt.endpoint[i];
            if ((ep.bmAttributes & LIBUSB_TRANSFER_TYPE_MASK) != LIBUSB_TRANSFER_TYPE_BULK) continue;
            if ((ep.bEndpointAddress & LIBUSB_ENDPOINT_IN) != 0) {
                if (found.in == 0) {
                    found.in = ep.bEndpointAddress;
                    found.in_packet = ep.wMaxPacketSize;
                }
            } else if (found.out == 0) {
                found.out = ep.bEndpointAddress;
            }
        }
        ok = found.in != 0 && found.out != 0;
    }
    libusb_free_config_descriptor(config);
    return ok;
}

class LibusbHandle final : public UsbHandle {
   public:
    LibusbHandle(libusb_device_handle* h, std::vector<int> interfaces, std::vector<int> detached, Endpoints endpoints)
        : h_(h), interfaces_(std::move(interfaces)), detached_(std::move(detached)), endpoints_(endpoints) {}
    ~LibusbHandle() override {
        for (const int i : interfaces_) (void)libusb_release_interface(h_, i);
        for (const int i : detached_) (void)libusb_attach_kernel_driver(h_, i);  // give it back
        libusb_close(h_);
    }
    LibusbHandle(const LibusbHandle&) = delete;
    LibusbHandle& operator=(const LibusbHandle&) = delete;

    std::uint16_t in_packet_bytes() const override { return endpoints_.in_packet; }

    Result<Ok, UsbError> control_out(std::uint8_t request_type, std::uint8_t request, std::uint16_t value,
                                     std::uint16_t index, std::span<const std::uint8_t> data) override {
        std::vector<unsigned char> copy(data.begin(), data.end());
        const int r = libusb_control_transfer(h_, request_type, request, value, index, copy.data(),
                                              static_cast<std::uint16_t>(copy.size()), 1000);
        if (r < 0) return usb_fail(r, "control request " + std::to_string(request));
        return Ok{};
    }

    Result<std::size_t, UsbError> bulk_in(std::span<std::uint8_t> out, int timeout_ms) override {
        int got = 0;
        const int r = libusb_bulk_transfer(h_, endpoints_.in, out.data(), static_cast<int>(out.size()), &got,
                                           static_cast<unsigned>(timeout_ms <= 0 ? 1 : timeout_ms));
        if (r == 0 || r == LIBUSB_ERROR_TIMEOUT) return static_cast<std::size_t>(got);
        return usb_fail(r, "reading");
    }

    Result<std::size_t, UsbError> bulk_out(std::span<const std::uint8_t> data, int timeout_ms) override {
        std::vector<unsigned char> copy(data.begin(), data.end());
        int sent = 0;
        const int r = libusb_bulk_transfer(h_, endpoints_.out, copy.data(), static_cast<int>(copy.size()), &sent,
                                           static_cast<unsigned>(timeout_ms));
        if (r == 0 || (r == LIBUSB_ERROR_TIMEOUT && sent > 0)) return static_cast<std::size_t>(sent);
        return usb_fail(r, "writing");
    }

   private:
    libusb_device_handle* h_;
    std::vector<int> interfaces_;
    std::vector<int> detached_;
    Endpoints endpoints_;
};

class LibusbBackend final : public UsbBackend {
   public:
    LibusbBackend() { init_ = libusb_init(&context_); }
    ~LibusbBackend() override {
        if (init_ == 0) libusb_exit(context_);
    }
    LibusbBackend(const LibusbBackend&) = delete;
    LibusbBackend& operator=(const LibusbBackend&) = delete;

    Result<std::vector<UsbDeviceInfo>, UsbError> devices(std::uint16_t vid, std::uint16_t pid) override {
        if (init_ != 0)
            return fail(UsbError::NoBus, std::string("libusb: ") + libusb_strerror(static_cast<libusb_error>(init_)));
        libusb_device** list = nullptr;
        const ssize_t n = libusb_get_device_list(context_, &list);
        if (n < 0) return usb_fail(static_cast<int>(n), "listing USB devices");
        std::vector<UsbDeviceInfo> found;
        for (ssize_t i = 0; i < n; ++i) {
            libusb_device_descriptor d{};
            if (libusb_get_device_descriptor(list[i], &d) != 0 || d.idVendor != vid || d.idProduct != pid) continue;
            UsbDeviceInfo info{vid, pid, libusb_get_bus_number(list[i]), libusb_get_device_address(list[i]), {}};
            libusb_device_handle* h = nullptr;
            if (d.iSerialNumber != 0 && libusb_open(list[i], &h) == 0) {
                unsigned char text[128]{};
                const int len = libusb_get_string_descriptor_ascii(h, d.iSerialNumber, text, sizeof text);
                if (len > 0)
                    info.serial = std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(len));
                libusb_close(h);
            }
            found.push_back(std::move(info));
        }
        libusb_free_device_list(list, 1);
        return found;
    }

    Result<std::unique_ptr<UsbHandle>, UsbError> open(const UsbDeviceInfo& device,
                                                      const UsbOpenOptions& options) override {
        if (init_ != 0) return fail(UsbError::NoBus, "libusb did not start");
        libusb_device** list = nullptr;
        const ssize_t n = libusb_get_device_list(context_, &list);
        if (n < 0) return usb_fail(static_cast<int>(n), "listing USB devices");
        libusb_device* chosen = nullptr;
        for (ssize_t i = 0; i < n && chosen == nullptr; ++i) {
            if (libusb_get_bus_number(list[i]) == device.bus && libusb_get_device_address(list[i]) == device.address)
                chosen = libusb_ref_device(list[i]);
        }
        libusb_free_device_list(list, 1);
        if (chosen == nullptr) return fail(UsbError::Gone, "the device went away");
        auto result = open_device(chosen, options);
        libusb_unref_device(chosen);
        return result;
    }

   private:
    Result<std::unique_ptr<UsbHandle>, UsbError> open_device(libusb_device* device, const UsbOpenOptions& options) {
        libusb_device_handle* h = nullptr;
        if (const int r = libusb_open(device, &h); r != 0) return usb_fail(r, "opening");
        // CDC-ACM keeps its bulk endpoints on the data interface after the control one.
        std::vector<int> interfaces{options.interface};
        Endpoints endpoints;
        if (!find_endpoints(device, options.interface, endpoints)) {
            endpoints = {};
            if (!find_endpoints(device, options.interface + 1, endpoints)) {
                libusb_close(h);
                return fail(UsbError::Io, "no bulk endpoints on interface " + std::to_string(options.interface));
            }
            interfaces.push_back(options.interface + 1);
        }
        std::vector<int> detached;
        std::vector<int> claimed;
        const auto undo = [&] {
            for (const int i : claimed) (void)libusb_release_interface(h, i);
            for (const int i : detached) (void)libusb_attach_kernel_driver(h, i);
            libusb_close(h);
        };
        for (const int i : interfaces) {
            if (libusb_kernel_driver_active(h, i) == 1) {
                if (!options.detach) {
                    undo();
                    return fail(UsbError::KernelDriver,
                                "interface " + std::to_string(i) + " is held by a kernel driver");
                }
                if (const int r = libusb_detach_kernel_driver(h, i); r != 0) {
                    undo();
                    return usb_fail(r, "detaching the kernel driver");
                }
                detached.push_back(i);
            }
            if (const int r = libusb_claim_interface(h, i); r != 0) {
                undo();
                return usb_fail(r, "claiming interface " + std::to_string(i));
            }
            claimed.push_back(i);
        }
        return std::unique_ptr<UsbHandle>(std::make_unique<LibusbHandle>(h, claimed, detached, endpoints));
    }

    libusb_context* context_ = nullptr;
    int init_ = LIBUSB_ERROR_OTHER;
};

}  // namespace

std::unique_ptr<UsbBackend> make_libusb_backend() { return std::make_unique<LibusbBackend>(); }

}  // namespace rd::radio
