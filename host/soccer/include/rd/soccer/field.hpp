#pragma once
// The field as the soccer module reasons about it, in the team frame (our goal at -x):
// goals, defense areas, halves, the centre circle, the boundary. Built from the geometry
// the vision sends (or its defaults).
#include <Eigen/Core>

#include <vector>

#include "rd/vision/types.hpp"

namespace rd::soccer {

inline constexpr double kRobotRadius_m = 0.09;  // the paper's robots: 178 mm across
inline constexpr double kBallRadius_m = 0.0215;

struct Field {
    double length_m = 9.0;
    double width_m = 6.0;
    double boundary_m = 0.3;  // run-off beyond the lines, inside the walls
    double goal_width_m = 1.0;
    double goal_depth_m = 0.18;
    double defense_depth_m = 1.0;  // penalty area, measured from the goal line
    double defense_width_m = 2.0;
    double centre_circle_radius_m = 0.5;

    [[nodiscard]] static Field from(const vision::FieldGeometry& g);

    [[nodiscard]] double half_length() const { return 0.5 * length_m; }
    [[nodiscard]] double half_width() const { return 0.5 * width_m; }
    [[nodiscard]] Eigen::Vector2d our_goal() const { return {-half_length(), 0.0}; }
    [[nodiscard]] Eigen::Vector2d their_goal() const { return {half_length(), 0.0}; }

    // Inside the field lines, shrunk by margin (negative: grown).
    [[nodiscard]] bool in_field(const Eigen::Vector2d& p, double margin = 0.0) const;
    // Inside our (-x) / their (+x) defense area grown by margin.
    [[nodiscard]] bool in_our_defense(const Eigen::Vector2d& p, double margin = 0.0) const;
    [[nodiscard]] bool in_their_defense(const Eigen::Vector2d& p, double margin = 0.0) const;
    // The nearest point inside the field lines shrunk by margin.
    [[nodiscard]] Eigen::Vector2d clamp_to_field(const Eigen::Vector2d& p, double margin = 0.0) const;
    // The nearest point outside a defense area grown by margin (p itself when outside).
    [[nodiscard]] Eigen::Vector2d out_of_our_defense(const Eigen::Vector2d& p, double margin) const;
    [[nodiscard]] Eigen::Vector2d out_of_their_defense(const Eigen::Vector2d& p, double margin) const;
    // Points on their defense area grown by margin, `step` apart, along the sides that face
    // the field: its front (from -y to +y), then both sides from the front to the wall.
    [[nodiscard]] std::vector<Eigen::Vector2d> around_their_defense(double margin, double step) const;

    // How far p is from a defense area grown by margin, and the unit vector toward it
    // (distance 0 inside).
    struct Gap {
        double distance_m = 0.0;
        Eigen::Vector2d toward{0.0, 0.0};
    };
    [[nodiscard]] Gap gap_to_our_defense(const Eigen::Vector2d& p, double margin) const;
    [[nodiscard]] Gap gap_to_their_defense(const Eigen::Vector2d& p, double margin) const;
};

}  // namespace rd::soccer
