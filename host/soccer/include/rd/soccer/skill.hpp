#pragma once
// Skills: what a robot does in its role, given the situation. Each skill proposes an
// intent (where to go, facing where, what to do with the ball); the engine then applies
// the game-state rules to it and plans the route. Skills are pure functions of the
// situation, the role's parameters and the team's assignments this frame.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "rd/codec/command_frame.hpp"
#include "rd/motion/intercept.hpp"
#include "rd/motion/limits.hpp"
#include "rd/soccer/decision.hpp"
#include "rd/soccer/rules.hpp"
#include "rd/soccer/situation.hpp"
#include "rd/soccer/skill_spec.hpp"

namespace rd::soccer {

// What our robots can do (the host configuration file's [robot] section) and how often
// they are commanded.
struct RobotAbilities {
    motion::Limits limits{};
    motion::AngularLimits angular{};
    double max_kick_speed_mps = 6.0;  // the rules allow 6.5 m/s
    double max_chip_speed_mps = 5.0;
    double max_dribbler_radps = 400.0;
    double period_s = 1.0 / 60.0;
};

// The skills' constants (the host configuration file's [soccer.skills] section).
struct SkillConfig {
    double t1_m = 0.30;  // ShootCut / PassCut: advance when the defender is this close to T (paper 4.1 (c))
    double d1_m = 0.20;  // ... by this much toward the threat (eq. (2))
    motion::Method mark_method = motion::Method::Best;
    motion::Method intercept_method = motion::Method::Best;
    double offset_m = 0.09;        // L: the robot meets the ball this far behind it (paper 5)
    bool shrink_offset = true;     // ... less as the robot gets close (paper 5)
    double ball_decel_mps2 = 0.4;  // D_B
    double dribbler_radps = 300.0;
    double goalkeeper_clear_speed_mps = 3.0;
    double intercept_min_ball_speed_mps = 0.4;  // slower balls are approached, not intercepted
    double approach_speed_mps = 1.0;            // the last centimetres to the ball
};

struct TeamMate {
    std::uint8_t id = 0;
    SkillId skill = SkillId::Position;
    Eigen::Vector2d pos_m{0.0, 0.0};
};

struct SkillContext {
    const Situation& situation;
    const SkillConfig& config;
    const RobotAbilities& robot;
    std::span<const TeamMate> team;  // every robot of ours with its skill this frame
    // Their robots most dangerous first (nearest to our goal), the one at the ball and
    // their goalkeeper left out: whom ShootCut / PassCut mark.
    std::span<const std::uint8_t> threats;
    // Good places to receive a pass and shoot from, best first, at least 1 m apart:
    // receivers take them from the front, supporters after the receivers.
    std::span<const Eigen::Vector2d> open_spots;
};

struct Intent {
    Eigen::Vector2d target_m{0.0, 0.0};
    double heading_rad = 0.0;
    Eigen::Vector2d target_vel_mps{0.0, 0.0};
    std::optional<Eigen::Vector2d> velocity_mps;  // the skill's own velocity command (intercept), when the way is free
    double speed_limit_mps = 1e9;
    double ball_clearance_m = 0.0;  // > 0: go around the ball at this distance
    bool wants_ball = false;        // the skill means to touch the ball
    bool leaving = false;           // the robot stands where the rules forbid and is on its way out
    float dribbler_radps = 0.0f;
    codec::KickRequest kick{};
    std::optional<MarkDebug> mark;
    std::optional<InterceptDebug> intercept;
};

[[nodiscard]] Intent run_skill(SkillId skill, const SkillParams& params, const SkillContext& context,
                               const world::Robot& me);
// Where the skill would put a robot now, whoever it is (for role assignment).
[[nodiscard]] Eigen::Vector2d wanted_position(SkillId skill, const SkillParams& params, const SkillContext& context);

// Their robots that ShootCut / PassCut mark, most dangerous first.
[[nodiscard]] std::vector<std::uint8_t> rank_threats(const Situation& s);
// The open spots of the frame (see SkillContext::open_spots).
[[nodiscard]] std::vector<Eigen::Vector2d> rank_open_spots(const Situation& s, std::size_t count);

}  // namespace rd::soccer
