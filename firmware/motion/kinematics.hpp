#pragma once
// Four-wheel omni kinematics. Wheel i sits at angle theta_i (counter-clockwise from
// the robot's forward axis, x forward, y left) at distance R from the centre and
// drives along the tangent (-sin theta_i, cos theta_i). Its rolling speed is
//   r · w_i = -sin(theta_i) · vx + cos(theta_i) · vy + R · omega
// Forward kinematics is the least-squares inverse of that 4x3 map (the four wheels
// over-determine three body velocities; slip shows up as the residual).
#include <array>

#include "config/omni_geometry.hpp"
#include "rd/hal/motors.hpp"

namespace rd::fw {

using hal::kWheelCount;

struct BodyVelocity {
    float vx_mps = 0.0f;
    float vy_mps = 0.0f;
    float omega_radps = 0.0f;
};

using WheelSpeeds = std::array<float, kWheelCount>;  // wheel (not motor) rad/s

class OmniKinematics {
   public:
    // Returns false (and keeps the previous map) if the geometry is degenerate.
    [[nodiscard]] bool configure(const OmniGeometry& geometry);

    [[nodiscard]] WheelSpeeds to_wheels(const BodyVelocity& body) const;
    [[nodiscard]] BodyVelocity to_body(const WheelSpeeds& wheels) const;

   private:
    std::array<std::array<float, 3>, kWheelCount> inverse_{};  // wheel_i = row_i · (vx, vy, omega)
    std::array<std::array<float, kWheelCount>, 3> forward_{};  // least-squares pseudo-inverse
};

}  // namespace rd::fw
