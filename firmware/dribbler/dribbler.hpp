#pragma once
// Dribbler roller speed control: roller rad/s -> motor rad/s through the 1:5.4 gear
// (EC16 motor turns 5.4 times per roller turn) -> PI with feed-forward -> duty.
#include <cstdint>

#include "config/dribbler_config.hpp"
#include "control/encoder.hpp"
#include "control/pi_controller.hpp"
#include "control/timing.hpp"
#include "rd/hal/clock.hpp"
#include "rd/hal/motors.hpp"

namespace rd::fw {

struct DribblerStatus {
    float target_radps = 0.0f;  // roller
    float speed_radps = 0.0f;   // roller, measured
    float duty = 0.0f;
    bool fault = false;  // stalled: stopped until commanded to zero
};

class Dribbler {
   public:
    explicit Dribbler(hal::DribblerMotor& motor) : motor_(motor) {}

    [[nodiscard]] bool configure(const DribblerConfig& config);
    // A changed configuration while running (a parameter write): the same checks, but
    // the roller keeps its target (clamped to the new limit), speed and stall state.
    [[nodiscard]] bool reconfigure(const DribblerConfig& config);
    void set_target(float roller_radps);
    void step(hal::Micros now_us);

    [[nodiscard]] const DribblerStatus& status() const { return status_; }

   private:
    [[nodiscard]] static bool valid(const DribblerConfig& config);

    hal::DribblerMotor& motor_;
    DribblerConfig config_{};
    PidController pid_{};
    std::uint16_t last_count_ = 0;
    bool started_ = false;
    hal::Micros last_step_us_ = 0;
    HeldFor stall_{};
    DribblerStatus status_{};
};

}  // namespace rd::fw
