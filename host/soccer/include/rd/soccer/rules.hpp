#pragma once
// The rules of the current game state as constraints on where each robot may be and how
// fast it may go (SSL rules, Division B): the distance to the ball in stop and in their
// set plays, the own half and the centre circle at kickoff, the line behind the ball at a
// penalty, the corridor of a ball placement, the defense areas, the field boundary, the
// speed limit in stop, halt, and no double touch after our kick. Skills propose a target;
// legalize() moves it into the allowed region, and the same constraints go to the route
// planner as obstacles, so the way there is legal too. check() tells whether a position
// breaks one (for the tests and the view).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "rd/soccer/situation.hpp"

namespace rd::soccer {

struct RulesConfig {
    double stop_speed_mps = 1.3;          // the rule: 1.5 m/s; the wheel loops overshoot a step by about 3 %
    double ball_distance_m = 0.65;        // centre to ball in stop / their set plays (rule 0.5 m + robot + margin)
    double their_defense_margin_m = 0.3;  // to their defense area in stop / free kicks (rule 0.2 m; a robot
                                          // braking at a corner of it ran 6 cm past 0.25)
    double defense_margin_m = 0.05;       // a field robot's centre stays this far outside either defense area
    double placement_corridor_m = 0.65;   // from the line ball -> placement position (rule 0.5 m)
    double penalty_line_m = 1.1;          // behind the ball at a penalty (rule 1 m)
    double field_margin_m = -0.15;        // centre may go this far past the field lines (negative: outside)
};

// What one robot must keep to this frame.
struct RobotRules {
    bool halted = false;
    double speed_limit_mps = 1e9;
    std::optional<double> ball_keepout_m;                                 // stay this far from the ball's centre
    std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> corridor;  // placement: the segment to keep away from
    double corridor_m = 0.0;
    bool may_enter_our_defense = false;  // the goalkeeper only
    double their_defense_margin_m = 0.0;
    std::optional<double> max_x;  // own half (kickoff), behind the penalty line
    std::optional<double> min_x;
    bool may_touch_ball = true;  // false: double touch, or not the kick taker
};

enum class RoleKind : std::uint8_t { Goalkeeper, KickTaker, Other };

// ball_taker: the robot allowed to play the ball in a set play of ours (kicker, placer).
// double_touch: this robot kicked our set play and nobody else has touched the ball since.
[[nodiscard]] RobotRules rules_for(const Situation& s, RoleKind kind, bool double_touch, const RulesConfig& config);

// The nearest point to `target` (roughly: constraints are applied in turn) where the robot
// may stand; out of a placement corridor on the side where the robot is (`robot`), so it
// need not cross the corridor to get there.
[[nodiscard]] Eigen::Vector2d legalize(const Eigen::Vector2d& target, const RobotRules& rules, const Situation& s,
                                       const RulesConfig& config,
                                       const std::optional<Eigen::Vector2d>& robot = std::nullopt);

// Which rule a robot at p breaks ("" when none). tolerance_m loosens every distance.
[[nodiscard]] std::string check(const Eigen::Vector2d& p, const RobotRules& rules, const Situation& s,
                                const RulesConfig& config, double tolerance_m = 0.0);

}  // namespace rd::soccer
