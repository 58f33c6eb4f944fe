#pragma once
// Extended Kalman filter of the ball: state (x, y, vx, vy, rolling deceleration,
// sliding deceleration), so both decelerations are learnt online from the ball's own
// motion. The spin (as the velocity it would roll at) is carried beside the state and
// decides when the ball slides and when it rolls (ball_motion.hpp). The prediction is
// the two-phase model with the walls and robots the ball bounces off; its Jacobian is
// taken numerically, so bounces and the slide-to-roll switch need no special algebra.
#include <Eigen/Core>
#include <span>
#include <vector>

#include "rd/tracker/ball_motion.hpp"
#include "rd/tracker/config.hpp"

namespace rd::tracker {

struct BallWorldModel {
    Walls walls;
    std::span<const Obstacle> robots;
    double k_switch = 5.0 / 7.0;
    double wall_restitution = 0.55;
    double robot_restitution = 0.4;
    double radius_m = 0.0215;
};

class BallFilter {
   public:
    using State = Eigen::Matrix<double, 6, 1>;
    using Cov = Eigen::Matrix<double, 6, 6>;

    BallFilter() = default;
    BallFilter(const BallKinematics& kinematics, const Eigen::Vector4d& sigmas, double roll_decel, double slide_decel,
               const Eigen::Vector2d& decel_sigmas, double t_s);

    // A velocity known better in one direction than the other (a kick's line).
    void set_velocity_covariance(const Eigen::Matrix2d& p) { p_.block<2, 2>(2, 2) = p; }
    // Where the ball is at t_s by the model, without touching the filter (for output).
    [[nodiscard]] BallKinematics extrapolate(double t_s, const BallWorldModel& world) const;
    // Moves the estimate to t_s; a t_s in the past leaves it where it is.
    void predict(double t_s, const BallConfig& config, const BallWorldModel& world);
    // Fuses a position measured at t_meas_s (may be slightly before the filter time:
    // cameras are not synchronised, so the measurement model accounts for the gap).
    void update(const Eigen::Vector2d& z_m, double t_meas_s, const BallConfig& config);
    // Distance to the predicted measurement, and the gate radius at that time.
    [[nodiscard]] double innovation_m(const Eigen::Vector2d& z_m, double t_meas_s) const;
    [[nodiscard]] double gate_m(double t_meas_s, const BallConfig& config) const;
    // The same for another number of standard deviations (no minimum).
    [[nodiscard]] double sigmas_m(double t_meas_s, const BallConfig& config, double sigmas) const;

    [[nodiscard]] Eigen::Vector2d pos_m() const { return x_.head<2>(); }
    [[nodiscard]] Eigen::Vector2d vel_mps() const { return x_.segment<2>(2); }
    [[nodiscard]] double roll_decel_mps2() const { return x_(4); }
    [[nodiscard]] double slide_decel_mps2() const { return x_(5); }
    [[nodiscard]] const Cov& covariance() const { return p_; }
    [[nodiscard]] BallKinematics kinematics() const { return {pos_m(), vel_mps(), spin_vel_}; }
    [[nodiscard]] bool sliding() const { return kinematics().sliding(); }
    [[nodiscard]] double time_s() const { return t_s_; }

   private:
    [[nodiscard]] Eigen::Matrix2d measurement_noise(const BallConfig& config) const;
    [[nodiscard]] BallWorldModel nearby(const BallWorldModel& world, double dt) const;
    mutable std::vector<Obstacle> near_;  // scratch of predict()
    State x_ = State::Zero();
    Cov p_ = Cov::Identity();
    Eigen::Vector2d spin_vel_{0.0, 0.0};
    double t_s_ = 0.0;
};

}  // namespace rd::tracker
