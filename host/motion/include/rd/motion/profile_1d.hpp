#pragma once
// Time-optimal 1-D motion profile (bang-bang with a speed limit): from (x0, v0) to
// (x1, v1) with |v| <= v_max, |a| <= accel while the speed grows and <= decel while it
// shrinks. Any start and end velocity: a start above v_max first brakes to it; when the
// end cannot be met directly the profile overshoots and comes back. At most five
// constant-acceleration segments (a ramp is split where the velocity crosses zero).
#include <array>
#include <cmath>
#include <cstddef>

namespace rd::motion {

struct State1D {
    double pos = 0, vel = 0;
};

class Profile1D {
   public:
    struct Segment {
        double duration_s = 0;
        double accel_mps2 = 0;
    };

    // v1 is clamped to [-v_max, v_max]; non-positive limits are treated as tiny positive ones.
    [[nodiscard]] static Profile1D plan(double x0, double v0, double x1, double v1, double v_max, double accel,
                                        double decel);
    // The duration plan() would give, without building the profile.
    [[nodiscard]] static double min_time(double x0, double v0, double x1, double v1, double v_max, double accel,
                                         double decel);
    // A profile of exactly `duration` seconds (>= the time-optimal one): ramp to a lower
    // cruise velocity, hold it, ramp to v1. False when no such profile exists.
    [[nodiscard]] static bool plan_with_duration(double x0, double v0, double x1, double v1, double v_max, double accel,
                                                 double decel, double duration, Profile1D& out);
    // A profile made of given segments (durations >= 0), e.g. the paper's Fig. 8 / Fig. 9 profiles.
    [[nodiscard]] static Profile1D from_segments(double x0, double v0, const Segment* segments, std::size_t count);

    [[nodiscard]] double duration() const { return duration_; }
    // t < 0 gives the start state; after the end the end state moves on at the end velocity.
    [[nodiscard]] State1D at(double t) const;
    [[nodiscard]] double accel_at(double t) const;
    [[nodiscard]] State1D start() const { return start_; }
    [[nodiscard]] State1D end() const { return end_; }
    [[nodiscard]] std::size_t segment_count() const { return count_; }
    [[nodiscard]] const Segment& segment(std::size_t i) const { return segments_[i]; }

   private:
    static constexpr std::size_t kMaxSegments = 6;
    static Profile1D build(double x0, double v0, double peak, double cruise, double v1, double accel, double decel);
    void push(double duration, double accel);
    void finish();

    std::array<Segment, kMaxSegments> segments_{};
    std::array<State1D, kMaxSegments> segment_start_{};
    std::array<double, kMaxSegments> segment_t0_{};
    std::size_t count_ = 0;
    State1D start_{}, end_{};
    double duration_ = 0;
};

// The rate of a velocity change that moves the speed away from zero is accel, towards
// zero decel; a change across zero is two such changes.
[[nodiscard]] inline double ramp_rate(double from, double to, double accel, double decel) {
    const bool speeding_up = (to > from) ? (from >= 0) : (from <= 0);
    return speeding_up ? accel : decel;
}
// Shortest time of a velocity change from a to b (ramping at accel / decel, split at zero).
// Inline, as the next one: the planners' innermost loops call them.
[[nodiscard]] inline double ramp_time(double a, double b, double accel, double decel) {
    if ((a < 0 && b > 0) || (a > 0 && b < 0)) return std::abs(a) / decel + std::abs(b) / accel;
    return std::abs(b - a) / ramp_rate(a, b, accel, decel);
}
// Distance covered during that change.
[[nodiscard]] inline double ramp_distance(double a, double b, double accel, double decel) {
    if ((a < 0 && b > 0) || (a > 0 && b < 0)) {
        return 0.5 * a * (std::abs(a) / decel) + 0.5 * b * (std::abs(b) / accel);
    }
    return 0.5 * (a + b) * std::abs(b - a) / ramp_rate(a, b, accel, decel);
}

}  // namespace rd::motion
