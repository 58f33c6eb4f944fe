#pragma once
// Firmware image files (rd/codec/firmware_image.hpp): the header, then exactly the
// payload it announces. Read back with every check a robot would make, so a bad file is
// refused before anything is sent: not an image, damaged header, truncated, trailing
// bytes, payload CRC-32 wrong.
#include <cstdint>
#include <string>
#include <vector>

#include "rd/codec/firmware_image.hpp"
#include "rd/result.hpp"

namespace rd::flash {

struct ImageFile {
    codec::ImageHeader header{};
    std::vector<std::uint8_t> payload;
};

enum class ImageFileError : std::uint8_t { Read, NotAnImage, Truncated, TooLong, Corrupted, Write };

[[nodiscard]] Result<ImageFile, ImageFileError> read_image_file(const std::string& path);
// Writes header + payload (the header's length and CRC-32 computed here).
[[nodiscard]] Result<codec::ImageHeader, ImageFileError> write_image_file(const std::string& path, std::uint8_t board,
                                                                          std::uint32_t version,
                                                                          std::uint32_t build_time,
                                                                          const std::vector<std::uint8_t>& payload);
// "sim 1.2.3, 44436 bytes, CRC-32 1a2b3c4d"
[[nodiscard]] std::string describe(const codec::ImageHeader& header);

}  // namespace rd::flash
