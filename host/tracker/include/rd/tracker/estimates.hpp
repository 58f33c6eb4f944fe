#pragma once
// What the tracker knows at one instant, in the vision frame (metres, radians).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>

#include "rd/vision/types.hpp"

namespace rd::tracker {

struct BallEstimate {
    Eigen::Vector2d pos_m{0.0, 0.0};
    Eigen::Vector2d vel_mps{0.0, 0.0};
    double last_seen_s = 0.0;
    // The ball model as estimated: the velocity its spin would roll it at (= vel_mps
    // once it rolls; it slides while they differ), and the decelerations learnt.
    Eigen::Vector2d spin_vel_mps{0.0, 0.0};
    double roll_decel_mps2 = 0.5;
    double slide_decel_mps2 = 3.0;
    // A chipped ball in flight: pos_m is its centre's floor point, height_m its centre's
    // height above a ball on the floor, and where and when it next touches down.
    bool in_flight = false;
    double height_m = 0.0;
    double vz_mps = 0.0;
    std::optional<Eigen::Vector2d> landing_m{};
    double landing_s = 0.0;
    [[nodiscard]] bool sliding() const { return !in_flight && (vel_mps - spin_vel_mps).norm() > 0.01; }
};

struct RobotEstimate {
    Eigen::Vector2d pos_m{0.0, 0.0};
    double theta_rad = 0.0;
    Eigen::Vector2d vel_mps{0.0, 0.0};
    double omega_radps = 0.0;
    double last_seen_s = 0.0;
};

inline constexpr std::size_t kRobotIds = vision::kMaxRobotId + 1;
using TeamEstimates = std::array<std::optional<RobotEstimate>, kRobotIds>;

struct Estimates {
    double t_s = 0.0;  // every estimate below is for this instant (vision clock)
    std::optional<BallEstimate> ball;
    std::array<TeamEstimates, 2> teams;  // indexed by vision::TeamColor

    [[nodiscard]] TeamEstimates& team(vision::TeamColor c) { return teams[static_cast<std::size_t>(c)]; }
    [[nodiscard]] const TeamEstimates& team(vision::TeamColor c) const { return teams[static_cast<std::size_t>(c)]; }
};

}  // namespace rd::tracker
