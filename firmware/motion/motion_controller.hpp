#pragma once
// Body velocity command -> four wheel velocity loops -> motor duty, at 1 kHz.
//
//   target (link) -> acceleration limit -> inverse kinematics -> motor setpoints
//   -> scale the whole set if any wheel would exceed the duty limit (direction kept)
//   -> per-wheel PI with feed-forward -> scale all duties together if still over.
// Wheel speeds are measured from the wrapping encoder counters through the gear.
#include <array>
#include <cstdint>

#include "config/motion_config.hpp"
#include "control/encoder.hpp"
#include "control/pi_controller.hpp"
#include "control/timing.hpp"
#include "motion/kinematics.hpp"
#include "rd/hal/clock.hpp"
#include "rd/hal/motors.hpp"

namespace rd::fw {

struct MotionStatus {
    BodyVelocity target{};    // as last commanded
    BodyVelocity setpoint{};  // after acceleration limits and saturation scaling
    BodyVelocity measured{};  // forward kinematics of the measured wheel speeds
    WheelSpeeds wheel_setpoint_radps{};
    WheelSpeeds wheel_speed_radps{};  // low-passed
    std::array<float, kWheelCount> duty{};
    bool braking = false;    // failsafe stop in progress or done
    bool saturated = false;  // the command was scaled down this step
    bool wheel_fault = false;
    std::uint8_t stalled_wheels = 0;  // bit i: wheel i
};

class MotionController {
   public:
    explicit MotionController(hal::WheelMotors& motors) : motors_(motors) {}

    [[nodiscard]] bool configure(const MotionConfig& config);
    // A changed configuration while running (a parameter write): the same checks, but
    // the setpoint, loop integrals and stall state are kept; the target is clamped to
    // the new speed limits. The geometry is not changed (it takes effect at configure()).
    [[nodiscard]] bool reconfigure(const MotionConfig& config);
    void set_target(const BodyVelocity& target);
    // Failsafe: ramp the body velocity to zero at the brake deceleration (ends a wheel test).
    void brake();
    // Bench test of one wheel: it follows `speed_radps` (wheel, not motor) ramped at the
    // linear acceleration limit over the wheel radius, the other three are held at zero;
    // the body kinematics are bypassed. Runs until end_wheel_test() or brake().
    void start_wheel_test(std::size_t wheel, float speed_radps);
    void end_wheel_test() { wheel_test_ = false; }
    [[nodiscard]] bool wheel_testing() const { return wheel_test_; }
    void step(hal::Micros now_us);

    [[nodiscard]] const MotionStatus& status() const { return status_; }

   private:
    [[nodiscard]] static bool valid(const MotionConfig& config);
    void limit_acceleration(float dt_s);
    void measure(float dt_s);
    void update_stall(std::size_t wheel, hal::Micros now_us);

    hal::WheelMotors& motors_;
    MotionConfig config_{};
    OmniKinematics kinematics_{};
    std::array<PidController, kWheelCount> pid_{};
    std::array<std::uint16_t, kWheelCount> last_counts_{};
    WheelSpeeds raw_wheel_radps_{};
    std::array<HeldFor, kWheelCount> stall_{};
    hal::Micros last_step_us_ = 0;
    bool started_ = false;
    bool wheel_test_ = false;
    std::size_t test_wheel_ = 0;
    float test_target_radps_ = 0.0f;
    float test_setpoint_radps_ = 0.0f;
    MotionStatus status_{};
};

}  // namespace rd::fw
