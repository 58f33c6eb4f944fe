#pragma once
// The simulated field: its size (SI, the vision frame: x along the length, origin at the
// centre) and how many robots a side. Division B is the default; Division A and the 2012
// field (RoboDragons' year) are the other presets.
#include <cstddef>
#include <optional>
#include <string_view>

namespace rd::sim {

struct FieldConfig {
    double length_m = 9.0;
    double width_m = 6.0;
    double goal_width_m = 1.0;
    double goal_depth_m = 0.18;
    double goal_height_m = 0.155;
    double goal_wall_m = 0.02;      // thickness of the goal's walls
    double boundary_width_m = 0.3;  // field lines to the walls
    double penalty_depth_m = 1.0;   // defense area, from the goal line
    double penalty_width_m = 2.0;   // along the goal line
    double center_circle_radius_m = 0.5;
    double line_thickness_m = 0.01;
    double penalty_mark_m = 6.0;  // from the goal's centre
    double wall_height_m = 0.5;   // the boundary walls (a chip above them leaves the model)
    std::size_t robots_per_team = 6;
};

[[nodiscard]] FieldConfig division_b();
[[nodiscard]] FieldConfig division_a();
// The 2012 field (6.05 m x 4.05 m, 0.7 m goals). Its defense area was two quarter circles
// (radius 0.8 m) joined by a 0.35 m line; here it is the rectangle around them.
[[nodiscard]] FieldConfig field_2012();
// "division-b", "division-a", "2012".
[[nodiscard]] std::optional<FieldConfig> field_preset(std::string_view name);

}  // namespace rd::sim
