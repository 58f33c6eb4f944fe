#include "rd/codec/crc32.hpp"

namespace rd::codec {
namespace {

struct Table {
    std::uint32_t entries[256];
};

constexpr Table make_table() {
    Table t{};
    for (std::uint32_t byte = 0; byte < 256; ++byte) {
        std::uint32_t crc = byte;
        for (int bit = 0; bit < 8; ++bit) crc = (crc & 1u) ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
        t.entries[byte] = crc;
    }
    return t;
}

// 1 KiB in flash (.rodata): a byte per lookup, the cost the robot pays verifying an image.
constexpr Table kTable = make_table();

}  // namespace

std::uint32_t crc32_update(std::uint32_t state, std::span<const std::uint8_t> data) {
    for (const std::uint8_t byte : data) state = (state >> 8) ^ kTable.entries[(state ^ byte) & 0xFFu];
    return state;
}

}  // namespace rd::codec
