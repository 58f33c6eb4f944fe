#pragma once
// The ball-playing core the attacking skills share: meet a rolling ball (the paper's
// moving-ball intercept), or walk around a still ball to stand behind it toward the aim
// and push through it with the kick armed on the ball sensor.
#include <Eigen/Core>

#include "rd/soccer/skill.hpp"

namespace rd::soccer {

// Kick kind and speed for a shot or pass of `speed` toward `aim`.
[[nodiscard]] codec::KickRequest straight_kick(double speed_mps);
[[nodiscard]] codec::KickRequest chip_kick(double speed_mps);

// Plays the ball toward `aim` with `kick`.
[[nodiscard]] Intent play_ball(const SkillContext& c, const world::Robot& me, const Eigen::Vector2d& aim,
                               const codec::KickRequest& kick);

// Where the robot stands to kick a still ball toward aim (its centre, touching the ball).
[[nodiscard]] Eigen::Vector2d kick_spot(const Eigen::Vector2d& ball, const Eigen::Vector2d& aim);

// The ball speed at the kick so it still has `arrive_speed` after `distance` (rolling at
// the configured deceleration), capped at the configured maximum.
[[nodiscard]] double pass_speed(const SkillContext& c, double distance_m, double arrive_speed_mps);

inline constexpr double kFront_m = 0.08;  // robot centre to its flat front (dribbler, IR pairs)

// Is the ball on my dribbler (touching the front, near its middle)?
[[nodiscard]] bool ball_at_front(const world::Robot& me, const Eigen::Vector2d& ball);

// Faces p from q.
[[nodiscard]] double heading_to(const Eigen::Vector2d& from, const Eigen::Vector2d& to);

}  // namespace rd::soccer
