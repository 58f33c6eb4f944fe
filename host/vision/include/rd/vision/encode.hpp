#pragma once
// VisionPacket -> SSL_WrapperPacket bytes (SI units in, mm on the wire; every geometry
// field, calibrations, ball models, source). Used by the
// simulator side, by tests and benchmarks; the inverse of decode_vision.
#include <cstdint>
#include <vector>

#include "rd/vision/types.hpp"

namespace rd::vision {

[[nodiscard]] std::vector<std::uint8_t> encode_vision(const VisionPacket& packet);

}  // namespace rd::vision
