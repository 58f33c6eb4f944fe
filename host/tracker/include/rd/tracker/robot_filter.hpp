#pragma once
// One robot's track: two motion models run side by side and mixed by how well each
// predicts the detections (an interacting multiple model filter): constant velocity
// for straight driving (with or without spinning), a coordinated turn for curves and
// circles. The estimate is their weighted mix. Theta stays in [-pi, pi).
#include <Eigen/Core>
#include <array>

#include "rd/tracker/config.hpp"
#include "rd/tracker/robot_model_filter.hpp"

namespace rd::tracker {

class RobotFilter {
   public:
    RobotFilter() = default;
    // A new track at rest with an uncertain velocity.
    RobotFilter(const Eigen::Vector2d& pos_m, double theta_rad, double t_s, const RobotConfig& config);

    void predict(double t_s, const RobotConfig& config);
    // has_theta false: SSL-Vision sent no orientation; only the position is fused.
    void update(const Eigen::Vector2d& z_m, double theta_rad, bool has_theta, double t_meas_s,
                const RobotConfig& config);
    [[nodiscard]] double distance_m(const Eigen::Vector2d& z_m, double t_meas_s) const;

    [[nodiscard]] Eigen::Vector2d pos_m() const { return x_.head<2>(); }
    [[nodiscard]] double theta_rad() const { return x_(2); }
    [[nodiscard]] Eigen::Vector2d vel_mps() const { return x_.segment<2>(3); }
    [[nodiscard]] double omega_radps() const { return x_(5); }
    [[nodiscard]] double turn_radps() const { return x_(6); }  // how fast the velocity turns
    [[nodiscard]] double turn_probability() const { return mu_[1]; }
    [[nodiscard]] double time_s() const { return t_s_; }

   private:
    void mix(double dt, const RobotConfig& config);
    void combine();

    std::array<RobotModelFilter, 2> models_;  // constant velocity, coordinated turn
    std::array<double, 2> mu_{0.5, 0.5};
    RobotModelFilter::State x_ = RobotModelFilter::State::Zero();
    double t_s_ = 0.0;
};

}  // namespace rd::tracker
