#pragma once
// Geometry messages (current and 2010) -> FieldGeometry, cameras and ball models.
#include "rd/vision/decode.hpp"
#include "ssl_vision_geometry.pb.h"
#include "ssl_vision_geometry_legacy.pb.h"

namespace rd::vision::detail {

struct Geometry {
    FieldGeometry field;
    std::vector<CameraInfo> cameras;
    std::optional<BallModels> ball_models;
};

[[nodiscard]] Result<Geometry, DecodeError> convert(const proto::SSL_GeometryData& g);
[[nodiscard]] Result<Geometry, DecodeError> convert(const proto::legacy::SSL_GeometryData& g);

// The shape a line or arc stands for: its type if it has a known one, else its name.
[[nodiscard]] FieldShape shape_of(bool has_type, int type, const std::string& name);

}  // namespace rd::vision::detail
