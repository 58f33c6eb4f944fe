#pragma once
// One motion model of a robot as an extended Kalman filter over (x, y, theta, vx, vy,
// omega, turn), observing (x, y, theta): constant velocity (turn is carried, not used),
// or a coordinated turn (the velocity turns at `turn` while the speed holds). The
// RobotFilter runs both and mixes them (interacting multiple models).
#include <Eigen/Core>

#include "rd/tracker/config.hpp"

namespace rd::tracker {

[[nodiscard]] double wrap_angle(double rad);  // to [-pi, pi)

enum class RobotMotion : std::uint8_t { ConstantVelocity, CoordinatedTurn };

class RobotModelFilter {
   public:
    using State = Eigen::Matrix<double, 7, 1>;
    using Cov = Eigen::Matrix<double, 7, 7>;

    RobotModelFilter() = default;
    RobotModelFilter(RobotMotion motion, const State& x, const Cov& p, double t_s)
        : motion_(motion), x_(x), p_(p), t_s_(t_s) {}

    void predict(double t_s, const RobotConfig& config);
    // Fuses a measurement; returns its log-likelihood under this model (before the update).
    double update(const Eigen::Vector2d& z_m, double theta_rad, bool has_theta, double t_meas_s,
                  const RobotConfig& config);

    [[nodiscard]] const State& state() const { return x_; }
    [[nodiscard]] const Cov& covariance() const { return p_; }
    [[nodiscard]] double time_s() const { return t_s_; }
    void reset(const State& x, const Cov& p) {
        x_ = x;
        p_ = p;
    }

   private:
    void settle(const Cov& kh);

    RobotMotion motion_ = RobotMotion::ConstantVelocity;
    State x_ = State::Zero();
    Cov p_ = Cov::Identity();
    double t_s_ = 0.0;
};

}  // namespace rd::tracker
