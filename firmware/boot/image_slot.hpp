#pragma once
// How a firmware image lies in one image area of the code flash (hal::ImageFlash), the
// same for the area the robot runs from and the inactive one a new image is written to:
//
//   [0, 32)              image header, as in the file (rd/codec/firmware_image.hpp)
//   [32, 32 + n)         payload; the last program unit padded with 0xFF
//   [S - 2U, S - U)      commit mark     (inactive area: verified, may be installed)
//   [S - U, S)           installed mark  (inactive area: copied into the running area)
//
// S the area's size, U its program unit (16..256 bytes). A mark is one program unit:
// 8 bytes of name, the image header's CRC-32 and its complement (so a mark belongs to
// one image), the rest 0x5A. A mark counts only if every byte of the unit is exactly
// that: a unit cut short while it was programmed reads as something else, which is "not
// marked". Marks are programmed once, onto erased cells, after what they vouch for.
#include <cstddef>
#include <cstdint>
#include <span>

#include "rd/codec/crc32.hpp"
#include "rd/codec/firmware_image.hpp"
#include "rd/hal/image_flash.hpp"

namespace rd::fw {

inline constexpr std::uint32_t kMinImageUnit = 16;
inline constexpr std::uint32_t kMaxImageUnit = 256;

enum class SlotMark : std::uint8_t { Commit = 0, Installed };

struct SlotLayout {
    std::uint32_t size_bytes = 0;
    std::uint32_t unit = 0;

    [[nodiscard]] bool valid() const {
        return unit >= kMinImageUnit && unit <= kMaxImageUnit && size_bytes % unit == 0 &&
               size_bytes >= 4 * unit + codec::kImageHeaderBytes;
    }
    // Largest payload the area holds beside its header and marks.
    [[nodiscard]] std::uint32_t max_payload() const {
        return size_bytes - 2 * unit - static_cast<std::uint32_t>(codec::kImageHeaderBytes);
    }
    // Bytes of header + payload, rounded up to whole program units.
    [[nodiscard]] std::uint32_t image_span(std::uint32_t payload_bytes) const {
        const std::uint32_t bytes = static_cast<std::uint32_t>(codec::kImageHeaderBytes) + payload_bytes;
        return (bytes + unit - 1) / unit * unit;
    }
    [[nodiscard]] std::uint32_t mark_offset(SlotMark mark) const {
        return size_bytes - (mark == SlotMark::Commit ? 2 : 1) * unit;
    }
};

[[nodiscard]] SlotLayout layout_of(hal::ImageFlash& flash);

// The header CRC-32 (its last four bytes) that marks carry.
[[nodiscard]] std::uint32_t header_crc(const codec::ImageHeader& header);
// Fills `out` (one program unit) with the mark for the image whose header CRC is given.
void make_mark(SlotMark mark, std::uint32_t header_crc, std::span<std::uint8_t> out);

struct SlotImage {
    bool present = false;  // a header that decodes, for this board, that fits the area
    codec::ImageHeader header{};
};
// Reads and checks the header at offset 0 (synchronous reads only).
[[nodiscard]] hal::FlashStatus read_slot_header(hal::ImageFlash& flash, std::uint8_t board, SlotImage& out);
// Whether the mark is there, exactly, for this header.
[[nodiscard]] hal::FlashStatus read_mark(hal::ImageFlash& flash, SlotMark mark, const codec::ImageHeader& header,
                                         bool& marked);

// CRC-32 of the payload, read back a piece at a time (the updater spreads it over ticks;
// the bootloader runs it in one go). Reads at most piece_bytes per step.
class PayloadCheck {
   public:
    void start(const codec::ImageHeader& header) {
        header_ = header;
        done_ = 0;
        state_ = codec::kCrc32Init;
    }
    // Reads the next piece; Ok while there is more or when done (see finished()).
    [[nodiscard]] hal::FlashStatus step(hal::ImageFlash& flash, std::uint32_t piece_bytes);
    [[nodiscard]] bool finished() const { return done_ == header_.payload_bytes; }
    [[nodiscard]] bool matches() const;
    [[nodiscard]] std::uint32_t checked_bytes() const { return done_; }

   private:
    codec::ImageHeader header_{};
    std::uint32_t done_ = 0;
    std::uint32_t state_ = codec::kCrc32Init;
};

// Runs a whole PayloadCheck synchronously (the bootloader's way).
[[nodiscard]] hal::FlashStatus check_payload(hal::ImageFlash& flash, const codec::ImageHeader& header, bool& matches);

// Waits for the operation started before to end, calling `idle` between polls (the
// bootloader feeds the watchdog there); gives up after max_polls (DeviceError).
class FlashIdle {
   public:
    virtual void wait() = 0;

   protected:
    ~FlashIdle() = default;
};
[[nodiscard]] hal::FlashStatus finish_operation(hal::ImageFlash& flash, FlashIdle& idle, std::uint32_t max_polls);

}  // namespace rd::fw
