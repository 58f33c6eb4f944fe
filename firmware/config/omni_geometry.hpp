#pragma once
// Where the four omni wheels sit (motion/kinematics.hpp): part of the motion configuration.
#include <array>

#include "rd/hal/motors.hpp"

namespace rd::fw {

struct OmniGeometry {
    // Front-left, back-left, back-right, front-right. Defaults: front wheels 31°, back
    // wheels 45° from the lateral axis (TIGERs-style figures); a board parameter.
    std::array<float, hal::kWheelCount> wheel_angle_rad{1.0297443f, 2.3561945f, 3.9269908f, 5.2534410f};
    float wheel_radius_m = 0.028f;       // 56 mm omni wheels
    float wheel_base_radius_m = 0.078f;  // centre to wheel contact
};

}  // namespace rd::fw
