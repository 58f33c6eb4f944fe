#pragma once
// 2-D trajectory: two 1-D time-optimal profiles along the axes of a frame, synchronised
// so that both arrive together. The limits are split between the axes by an angle alpha
// (v_max cos alpha / v_max sin alpha, and the same for accel and decel), so |v| <= v_max
// and |a| <= max(accel, decel) hold for the 2-D vectors, not only per axis; alpha is
// searched so that the two axes need the same time (the paper's fixed split is alpha = 45°).
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <vector>

#include "rd/motion/heading.hpp"
#include "rd/motion/limits.hpp"
#include "rd/motion/profile_1d.hpp"

namespace rd::motion {

struct State2D {
    Eigen::Vector2d pos{0, 0}, vel{0, 0};
};

class Trajectory2D {
   public:
    // In the field's x / y axes.
    [[nodiscard]] static Trajectory2D plan(const State2D& from, const Eigen::Vector2d& to_pos,
                                           const Eigen::Vector2d& to_vel, const Limits& limits);
    // In a frame turned by frame_angle (its first axis along (cos, sin)).
    [[nodiscard]] static Trajectory2D plan_in_frame(const State2D& from, const Eigen::Vector2d& to_pos,
                                                    const Eigen::Vector2d& to_vel, const Limits& limits,
                                                    double frame_angle);
    // The duration plan_in_frame() would give (the slower axis of the best split), without
    // building the profiles or stretching the faster one.
    [[nodiscard]] static double min_duration(const State2D& from, const Eigen::Vector2d& to_pos,
                                             const Eigen::Vector2d& to_vel, const Limits& limits, double frame_angle);
    // A plan that takes exactly `duration` (>= the synchronised plan's): both axes of that
    // plan stretched to it with their shares of the limits. False when one cannot be.
    [[nodiscard]] static bool plan_with_duration(const State2D& from, const Eigen::Vector2d& to_pos,
                                                 const Eigen::Vector2d& to_vel, const Limits& limits,
                                                 double frame_angle, double duration, Trajectory2D& out);

    // The best split of the limits in a frame, which the plans above are made from: search it
    // once to ask for a goal's min_duration() and then plan it (the intercept does, many times).
    struct Split {
        Eigen::Vector2d along{1, 0};
        Eigen::Vector2d d{0, 0}, v0{0, 0}, v1{0, 0};  // in the frame
        double alpha = 0;
        double first = 0, second = 0;  // times
        bool first_at_rest = false, second_at_rest = false;
        [[nodiscard]] double gap() const { return first - second; }
        // The gap on a log scale, nearer linear in alpha (an axis' time grows like 1/share).
        [[nodiscard]] double log_gap() const;
        [[nodiscard]] double slower() const { return std::max(first, second); }
    };
    [[nodiscard]] static Split search(const State2D& from, const Eigen::Vector2d& to_pos, const Eigen::Vector2d& to_vel,
                                      const Limits& limits, double frame_angle);
    // search() in two frames, side by side (faster than one after the other; the same splits).
    [[nodiscard]] static std::array<Split, 2> search_both(const State2D& from, const Eigen::Vector2d& to_pos,
                                                          const Eigen::Vector2d& to_vel, const Limits& limits,
                                                          double frame_a, double frame_b);
    // plan_with_duration() from the split search() gave for the same from, to_pos, to_vel and limits.
    [[nodiscard]] static bool plan_with_duration(const State2D& from, const Eigen::Vector2d& to_pos,
                                                 const Eigen::Vector2d& to_vel, const Limits& limits,
                                                 const Split& split, double duration, Trajectory2D& out);
    // Two given 1-D profiles along unit axis `along` and its left normal, from `origin`.
    [[nodiscard]] static Trajectory2D from_axes(const Eigen::Vector2d& origin, const Eigen::Vector2d& along,
                                                const Profile1D& first, const Profile1D& second);

    [[nodiscard]] double duration() const { return duration_; }
    // After the end the end state moves on at the end velocity.
    [[nodiscard]] State2D at(double t) const;
    [[nodiscard]] Eigen::Vector2d accel_at(double t) const;
    // Both axes end within a microsecond of each other (false only when the end velocity
    // leaves no split of the limits that lets the slower axis catch up).
    [[nodiscard]] bool synchronized() const { return synchronized_; }
    [[nodiscard]] const Profile1D& first_axis() const { return first_; }
    [[nodiscard]] const Profile1D& second_axis() const { return second_; }

   private:
    class SplitSearch;
    static Trajectory2D plan_split(const Split& s, const State2D& from, const Limits& limits);
    Eigen::Vector2d origin_{0, 0};
    Eigen::Vector2d along_{1, 0};
    Profile1D first_, second_;
    double duration_ = 0;
    double alpha_ = 0.25 * 3.141592653589793;  // the split of the limits (first axis: cos)
    bool synchronized_ = true;
};

}  // namespace rd::motion

namespace rd::motion {

// [t, x, y, vx, vy] every period_s from 0, the last exactly at T (T >= 0, period_s > 0).
[[nodiscard]] std::vector<std::array<double, 5>> sample_every(const Trajectory2D& trajectory, double T,
                                                              double period_s);

}  // namespace rd::motion
