#pragma once
// A rolling ball slowing at a constant rate until it stops (and then at rest).
#include <Eigen/Core>
#include <algorithm>
#include <limits>

namespace rd::motion {

class BallRoll {
   public:
    // The speed and the stop time are worked out here once: the intercept asks for the
    // ball's position and velocity at many times.
    BallRoll(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel, double decel_mps2)
        : pos_(pos), vel_(vel), decel_mps2_(decel_mps2), speed_(vel.norm()) {
        if (speed_ == 0) {
            stop_time_ = 0;
        } else {
            stop_time_ = decel_mps2 > 0 ? speed_ / decel_mps2 : std::numeric_limits<double>::infinity();
        }
    }

    [[nodiscard]] const Eigen::Vector2d& pos() const { return pos_; }
    [[nodiscard]] const Eigen::Vector2d& vel() const { return vel_; }
    [[nodiscard]] double decel_mps2() const { return decel_mps2_; }
    [[nodiscard]] double speed() const { return speed_; }
    // Infinite when the ball rolls without slowing.
    [[nodiscard]] double stop_time() const { return stop_time_; }
    [[nodiscard]] Eigen::Vector2d position(double t) const {
        if (speed_ == 0 || t <= 0) return pos_;
        const double tt = std::min(t, stop_time_);
        return pos_ + vel_ * tt - (0.5 * decel_mps2_ * tt * tt / speed_) * vel_;
    }
    [[nodiscard]] Eigen::Vector2d velocity(double t) const {
        if (speed_ == 0 || t >= stop_time_) return {0, 0};
        return vel_ * ((speed_ - decel_mps2_ * std::max(0.0, t)) / speed_);
    }

   private:
    Eigen::Vector2d pos_, vel_;
    double decel_mps2_;
    double speed_;
    double stop_time_;
};

}  // namespace rd::motion
