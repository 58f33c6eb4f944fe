#pragma once
// A firmware image as rd flash sends it and the bootloader stores it: a 32-byte header,
// then the payload (the board's code, linked to run where the bootloader installs it;
// for the sim board, which runs native code, any bytes). All fields big-endian:
//
//   offset  size  field
//   0       4     magic "RDFW"
//   4       1     format (kImageFormat)
//   5       1     board id (BoardId): an image runs on one board only
//   6       2     header size (kImageHeaderBytes)
//   8       4     version: major << 16 | minor << 8 | patch (below 2^24)
//   12      4     payload length in bytes (at least 1)
//   16      4     payload CRC-32 (crc32.hpp)
//   20      4     build time, seconds since 1970 (informational)
//   24      4     reserved, 0
//   28      4     header CRC-32 over bytes 0..27
#include <cstddef>
#include <cstdint>
#include <span>

namespace rd::codec {

inline constexpr std::size_t kImageHeaderBytes = 32;
inline constexpr std::uint8_t kImageFormat = 1;
inline constexpr std::uint8_t kImageMagic[4] = {'R', 'D', 'F', 'W'};
inline constexpr std::uint32_t kMaxImageVersion = 0x00FFFFFFu;

enum class BoardId : std::uint8_t { Gen5 = 1, Sh2aSim = 2, Sim = 3 };
[[nodiscard]] const char* board_name(std::uint8_t board);  // "gen5", "sh2a-sim", "sim", or "unknown"
[[nodiscard]] bool board_from_name(const char* name, BoardId& out);

struct ImageHeader {
    std::uint8_t board = 0;
    std::uint32_t version = 0;
    std::uint32_t payload_bytes = 0;
    std::uint32_t payload_crc = 0;
    std::uint32_t build_time = 0;

    [[nodiscard]] bool operator==(const ImageHeader&) const = default;
};

enum class ImageError : std::uint8_t {
    Ok = 0,
    TooShort,      // fewer than kImageHeaderBytes
    BadMagic,      // not an image
    BadFormat,     // a format this code does not read, or another header size
    BadHeaderCrc,  // the header is damaged
    BadField,      // version above kMaxImageVersion, empty payload, reserved bits set
};
[[nodiscard]] const char* to_string(ImageError error);

[[nodiscard]] constexpr std::uint32_t make_version(std::uint32_t major, std::uint32_t minor, std::uint32_t patch) {
    return (major & 0xFFu) << 16 | (minor & 0xFFu) << 8 | (patch & 0xFFu);
}
// "major.minor.patch" into out (at least 12 bytes); returns out.
const char* format_version(std::uint32_t version, std::span<char> out);

// Writes the 32 header bytes (computing the header CRC); false if out is too small or a
// field is out of range.
[[nodiscard]] bool encode_image_header(const ImageHeader& header, std::span<std::uint8_t> out);
[[nodiscard]] ImageError decode_image_header(std::span<const std::uint8_t> in, ImageHeader& header);

}  // namespace rd::codec
