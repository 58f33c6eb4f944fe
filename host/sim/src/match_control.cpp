#include "rd/sim/match_control.hpp"

#include <fmt/format.h>

#include <cmath>
#include <utility>

namespace rd::sim {

MatchControl::MatchControl(const FieldConfig& field, double speed, std::function<void()> while_held)
    : field_(field), speed_(speed), while_held_(std::move(while_held)) {}

void MatchControl::pause() {
    paused_ = true;
    steps_ = 0;
}

void MatchControl::resume() {
    paused_ = false;
    steps_ = 0;
}

void MatchControl::step() {
    paused_ = true;
    ++steps_;
}

void MatchControl::set_speed(double speed) { speed_ = speed; }

std::string MatchControl::place(const Placement& p) {
    if (p.robot_team && p.robot_id >= field_.robots_per_team)
        return fmt::format("place_robot: no robot {} on this field ({} a side)", p.robot_id, field_.robots_per_team);
    // Inside the walls, a robot's radius clear of them.
    const double margin = p.robot_team ? 0.1 : 0.0;
    const double half_x = 0.5 * field_.length_m + field_.boundary_width_m - margin;
    const double half_y = 0.5 * field_.width_m + field_.boundary_width_m - margin;
    if (!p.pos_m.allFinite() || std::abs(p.pos_m.x()) > half_x || std::abs(p.pos_m.y()) > half_y)
        return fmt::format("{}: ({:.2f}, {:.2f}) m is beyond the field's walls",
                           p.robot_team ? "place_robot" : "place_ball", p.pos_m.x(), p.pos_m.y());
    if (p.theta_rad && !std::isfinite(*p.theta_rad)) return "place_robot: theta_rad must be finite";
    placements_.push_back(p);
    return "";
}

std::vector<Placement> MatchControl::take_placements() { return std::exchange(placements_, {}); }

}  // namespace rd::sim
