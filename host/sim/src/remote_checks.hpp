#pragma once
// The checks both remote protocols' decoders make of a value before it reaches the
// simulator (private to the decoders).
#include <cmath>
#include <string>

#include "rd/sim/grsim_decoder.hpp"
#include "rd/vision/types.hpp"

namespace rd::sim::detail {

inline Failure<RemoteDecodeError> bad_value(const std::string& what) { return fail(RemoteDecodeError::BadValue, what); }

inline bool finite(double v) { return std::isfinite(v); }
inline bool position(double v) { return std::isfinite(v) && std::abs(v) <= vision::kMaxAbsCoordinate_m; }
inline bool robot_id(std::uint32_t id) { return id <= vision::kMaxRobotId; }

}  // namespace rd::sim::detail
