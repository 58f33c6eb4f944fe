#pragma once
// Golden vectors of the flashing protocol and firmware images (flash_vectors.cpp):
// crc32, image-header, image-error, flash-begin / -data / -control / -status lines, and
// the flash decoders' decode-error lines.
#include <cstdint>
#include <span>

#include "rd/codec/codec_error.hpp"
#include "vector_fields.hpp"

namespace rd::testing::vectors {

// Checks one line of a kind this file knows; false in `known` for any other kind.
[[nodiscard]] bool run_flash_line(const Line& line, Text& report, bool& known);
// Decodes `bytes` with the named flash decoder; false if the name is not one.
[[nodiscard]] bool decode_with_flash_decoder(sv decoder, std::span<const std::uint8_t> bytes, DecodeError& got);

}  // namespace rd::testing::vectors
