#include "rd/sim/field_config.hpp"

namespace rd::sim {

FieldConfig division_b() { return FieldConfig{}; }

FieldConfig division_a() {
    FieldConfig f;
    f.length_m = 12.0;
    f.width_m = 9.0;
    f.goal_width_m = 1.8;
    f.penalty_depth_m = 1.8;
    f.penalty_width_m = 3.6;
    f.penalty_mark_m = 8.0;
    f.robots_per_team = 11;
    return f;
}

FieldConfig field_2012() {
    FieldConfig f;
    f.length_m = 6.05;
    f.width_m = 4.05;
    f.goal_width_m = 0.7;
    f.boundary_width_m = 0.25;
    f.penalty_depth_m = 0.8;
    f.penalty_width_m = 0.35 + 2.0 * 0.8;
    f.penalty_mark_m = 0.75;
    f.robots_per_team = 5;
    return f;
}

std::optional<FieldConfig> field_preset(std::string_view name) {
    if (name == "division-b") return division_b();
    if (name == "division-a") return division_a();
    if (name == "2012") return field_2012();
    return std::nullopt;
}

}  // namespace rd::sim
