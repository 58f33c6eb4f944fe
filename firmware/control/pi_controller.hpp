#pragma once
// Velocity PI(D) with feed-forward, output saturation and anti-windup, shared by
// the wheel and dribbler loops. Pure: no HAL, no time source; the caller passes dt.
#include <algorithm>
#include <cmath>

namespace rd::fw {

struct PidGains {
    float kp = 0.0f;              // duty per (rad/s) of error
    float ki = 0.0f;              // duty per (rad/s · s)
    float kd = 0.0f;              // duty per (rad/s²) of error change
    float kff = 0.0f;             // duty per (rad/s) of setpoint
    float integral_limit = 0.5f;  // |ki · integral| never exceeds this duty
    float output_limit = 1.0f;    // |duty| never exceeds this
};

class PidController {
   public:
    void configure(const PidGains& gains) {
        gains_ = gains;
        reset();
    }
    // New gains while running: the integral (kept in duty units) carries over, within
    // the new limit, so a retuned loop does not jump.
    void set_gains(const PidGains& gains) {
        gains_ = gains;
        integral_ = std::clamp(integral_, -gains.integral_limit, gains.integral_limit);
    }
    void reset() {
        integral_ = 0.0f;
        previous_error_ = 0.0f;
        has_previous_ = false;
    }

    // Unclamped duty the setpoint alone asks for (used to scale a whole body command).
    [[nodiscard]] float feed_forward(float setpoint) const { return gains_.kff * setpoint; }

    // One control step. `allow_integrate` is false when the caller has already had to
    // scale this loop's output down: integrating then would only wind up.
    float step(float setpoint, float measured, float dt_s, bool allow_integrate = true) {
        const float error = setpoint - measured;
        const float derivative = has_previous_ ? (error - previous_error_) / dt_s : 0.0f;
        previous_error_ = error;
        has_previous_ = true;

        const float unclamped_without_i = gains_.kff * setpoint + gains_.kp * error + gains_.kd * derivative;
        const float candidate = integral_ + gains_.ki * error * dt_s;
        const float pushed = unclamped_without_i + candidate;
        // Conditional integration: do not grow the integral further into saturation.
        const bool into_saturation =
            (pushed > gains_.output_limit && error > 0.0f) || (pushed < -gains_.output_limit && error < 0.0f);
        if (allow_integrate && !into_saturation) {
            integral_ = std::clamp(candidate, -gains_.integral_limit, gains_.integral_limit);
        }
        const float out = unclamped_without_i + integral_;
        unclamped_ = out;
        saturated_ = std::fabs(out) > gains_.output_limit;
        return std::clamp(out, -gains_.output_limit, gains_.output_limit);
    }

    [[nodiscard]] float integral() const { return integral_; }
    [[nodiscard]] bool saturated() const { return saturated_; }
    // The last output before clamping (for scaling several loops together).
    [[nodiscard]] float unclamped_output() const { return unclamped_; }
    [[nodiscard]] const PidGains& gains() const { return gains_; }

   private:
    PidGains gains_{};
    float integral_ = 0.0f;  // already in duty units (ki folded in)
    float previous_error_ = 0.0f;
    bool has_previous_ = false;
    float unclamped_ = 0.0f;
    bool saturated_ = false;
};

}  // namespace rd::fw
