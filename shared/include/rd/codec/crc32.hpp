#pragma once
// CRC-32 as IEEE 802.3, zlib and PNG compute it: reflected polynomial 0xEDB88320,
// initial value and final XOR 0xFFFFFFFF. Check value: crc32("123456789") == 0xCBF43926.
// Incremental: crc32_update() over pieces from kCrc32Init, then crc32_final().
#include <cstdint>
#include <span>

namespace rd::codec {

inline constexpr std::uint32_t kCrc32Init = 0xFFFFFFFFu;

[[nodiscard]] std::uint32_t crc32_update(std::uint32_t state, std::span<const std::uint8_t> data);
[[nodiscard]] constexpr std::uint32_t crc32_final(std::uint32_t state) { return state ^ 0xFFFFFFFFu; }
[[nodiscard]] inline std::uint32_t crc32(std::span<const std::uint8_t> data) {
    return crc32_final(crc32_update(kCrc32Init, data));
}

}  // namespace rd::codec
