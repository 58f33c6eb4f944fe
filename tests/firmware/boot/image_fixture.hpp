#pragma once
// Firmware images for the boot tests: a payload of any length, its header, and writing
// a whole image (optionally with its commit mark) straight into an image area.
#include <cstdint>
#include <vector>

#include "boot/image_slot.hpp"
#include "rd/codec/crc32.hpp"
#include "rd/hal/doubles/fake_image_flash.hpp"

namespace rd::fw::test {

inline constexpr std::uint8_t kSimBoard = 3;

struct TestImage {
    codec::ImageHeader header;
    std::vector<std::uint8_t> payload;
};

inline TestImage make_image(std::uint32_t bytes, std::uint32_t version, std::uint8_t board = kSimBoard,
                            std::uint32_t seed = 1) {
    TestImage image;
    image.payload.resize(bytes);
    std::uint32_t x = seed * 2654435761u + 1;
    for (auto& b : image.payload) {
        x = x * 1664525u + 1013904223u;
        b = static_cast<std::uint8_t>(x >> 24);
    }
    image.header = {board, version, bytes, codec::crc32(image.payload), 1767225600u};
    return image;
}

// Completes the operation just started, as a board would.
inline hal::FlashStatus settle(hal::doubles::FakeImageFlash& flash) {
    for (int i = 0; i < 100000; ++i) {
        const auto s = flash.poll();
        if (s != hal::FlashStatus::Busy) return s;
    }
    return hal::FlashStatus::DeviceError;
}

// Erases the blocks over the image and programs header + payload (and the commit mark).
inline bool write_image(hal::doubles::FakeImageFlash& flash, const TestImage& image, bool commit) {
    const SlotLayout layout = layout_of(flash);
    std::vector<std::uint8_t> bytes(codec::kImageHeaderBytes);
    if (!codec::encode_image_header(image.header, bytes)) return false;
    bytes.insert(bytes.end(), image.payload.begin(), image.payload.end());
    bytes.resize(layout.image_span(image.header.payload_bytes), 0xFF);
    for (std::uint32_t at = 0; at < layout.size_bytes;) {
        const auto block = flash.block_at(at);
        if (flash.start_erase(block.offset) != hal::FlashStatus::Ok || settle(flash) != hal::FlashStatus::Ok)
            return false;
        at += block.bytes;
    }
    for (std::uint32_t at = 0; at < bytes.size(); at += layout.unit) {
        const auto unit = std::span<const std::uint8_t>(bytes).subspan(at, layout.unit);
        if (flash.start_program(at, unit) != hal::FlashStatus::Ok || settle(flash) != hal::FlashStatus::Ok)
            return false;
    }
    if (!commit) return true;
    std::vector<std::uint8_t> mark(layout.unit);
    make_mark(SlotMark::Commit, header_crc(image.header), mark);
    return flash.start_program(layout.mark_offset(SlotMark::Commit), mark) == hal::FlashStatus::Ok &&
           settle(flash) == hal::FlashStatus::Ok;
}

class CountingIdle final : public FlashIdle {
   public:
    void wait() override { ++waits; }
    std::uint32_t waits = 0;
};

}  // namespace rd::fw::test
