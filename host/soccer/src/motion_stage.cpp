#include "rd/soccer/motion_stage.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "field_shape_of.hpp"
#include "rd/motion/heading.hpp"
#include "rd/motion/robot_command.hpp"
#include "rd/soccer/geometry.hpp"

namespace rd::soccer {

namespace {

constexpr double kCorridorStep_m = 0.2;  // placement corridor as a chain of circles this far apart
constexpr double kFreeWayMargin_m = 0.03;
constexpr double kAreaSampleStep_m = 0.05;
constexpr double kShieldMargin_m = 0.02;
constexpr double kPlannerClearance_m = 0.03;  // RouteRequest::clearance_m
constexpr double kEscapeSlack_m = 0.01;
constexpr double kLeaveBeyond_m = 0.1;  // a robot leaving a defense area aims this far past its edge
constexpr double kMinBallGap_m = kRobotRadius_m + kBallRadius_m + 0.05;  // centre to ball, not touching

constexpr double kSettleWithin_m = 0.25;   // nearer its target than this, a robot steers itself ...
constexpr double kSettleGain_per_s = 4.0;  // ... at this velocity per metre off it

// The planner's time-optimal command, made from a state the vision shows some 30 ms late,
// brakes too late over the last decimetres: the robot swings past its spot and back. In
// proportion instead, never faster than it can still brake from.
std::optional<Eigen::Vector2d> settle_velocity(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                               const motion::Limits& limits) {
    const Eigen::Vector2d off = to - from;
    const double d = off.norm();
    if (d > kSettleWithin_m) return std::nullopt;
    if (d < 1e-9) return Eigen::Vector2d::Zero().eval();
    const double v = std::min({kSettleGain_per_s * d, std::sqrt(2.0 * limits.decel_mps2 * d), limits.v_max_mps});
    return Eigen::Vector2d(off * (v / d));
}

void add_robots(std::vector<motion::Obstacle>& out, const std::vector<world::Robot>& robots, std::uint8_t skip_id,
                bool skip) {
    for (const world::Robot& r : robots) {
        if (skip && r.id == skip_id) continue;
        out.push_back({r.pos_m, r.vel_mps, kRobotRadius_m});
    }
}

// Does the straight way from a to b (a spot, when b is a) keep clear of every obstacle,
// standing where it is?
bool clear_of_obstacles(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const std::vector<motion::Obstacle>& obstacles) {
    return std::all_of(obstacles.begin(), obstacles.end(), [&](const motion::Obstacle& o) {
        return distance_to_segment(o.pos, a, b) >= o.radius_m + kRobotRadius_m + kFreeWayMargin_m;
    });
}

// ... and of the defense areas the robot may not enter?
bool way_free(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::vector<motion::Obstacle>& obstacles,
              const Field& field, const RobotRules& rules) {
    if (!clear_of_obstacles(a, b, obstacles)) return false;
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kAreaSampleStep_m)));
    for (int i = 0; i <= steps; ++i) {
        const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / steps);
        if (!rules.may_enter_our_defense && field.in_our_defense(p, kRobotRadius_m)) return false;
        if (field.in_their_defense(p, kRobotRadius_m + rules.their_defense_margin_m)) return false;
    }
    return true;
}

// Never drive toward a defense area the robot may not enter, or across the line a set
// play draws, faster than it can stop before it: the planner's way is time-optimal and
// may graze them (it knows neither line), and the robot lags its commands.
Eigen::Vector2d shield(const Eigen::Vector2d& v, const Eigen::Vector2d& p, const Field& field, const RobotRules& rules,
                       const std::optional<Eigen::Vector2d>& ball, double decel_mps2) {
    Eigen::Vector2d out = v;
    const auto cap = [&](const Field::Gap& gap) {
        if (gap.distance_m <= 0.0) return;  // inside: the way out is the only way
        const double toward = out.dot(gap.toward);
        const double allowed = std::sqrt(2.0 * decel_mps2 * std::max(0.0, gap.distance_m - kShieldMargin_m));
        if (toward > allowed) out -= (toward - allowed) * gap.toward;
    };
    if (!rules.may_enter_our_defense) cap(field.gap_to_our_defense(p, kRobotRadius_m));
    cap(field.gap_to_their_defense(p, kRobotRadius_m + rules.their_defense_margin_m));
    // The ball's keep-out, the lines of a kickoff (our half) and a penalty (behind the
    // ball): a robot on the wrong side may only move back.
    if (ball && rules.ball_keepout_m && (*ball - p).norm() > 1e-9) {
        cap({std::max(1e-9, (*ball - p).norm() - *rules.ball_keepout_m), (*ball - p).normalized()});
    }
    if (rules.max_x) cap({std::max(1e-9, *rules.max_x - p.x()), {1.0, 0.0}});
    if (rules.min_x) cap({std::max(1e-9, p.x() - *rules.min_x), {-1.0, 0.0}});
    return out;
}

// The nearest spot just outside their defense area's keep-out, along its front and its
// two sides, in steps, that the robot can drive to straight; else the nearest one not
// taken. The nearest edge's point may be taken by another robot, or walled off (their
// team stands in front of its area in a stop), and a way to it goes nowhere.
Eigen::Vector2d way_out_of_their_defense(const Eigen::Vector2d& p, const Field& field, double keepout_m,
                                         const std::vector<motion::Obstacle>& obstacles) {
    const double m = keepout_m + kLeaveBeyond_m;
    std::optional<Eigen::Vector2d> straight;
    std::optional<Eigen::Vector2d> free;
    for (const Eigen::Vector2d& q : field.around_their_defense(m, kAreaSampleStep_m)) {
        const double d = (q - p).norm();
        if (!clear_of_obstacles(q, q, obstacles)) continue;
        if (!free || d < (*free - p).norm()) free = q;
        if (straight && d >= (*straight - p).norm()) continue;
        if (clear_of_obstacles(p, q, obstacles)) straight = q;
    }
    if (straight) return *straight;
    return free.value_or(field.out_of_their_defense(p, m));
}

// A skill asks for the kick it wants; the robot gives no more than it can.
codec::KickRequest within_abilities(codec::KickRequest kick, const RobotAbilities& robot) {
    const double cap = kick.kind == codec::KickKind::Chip ? robot.max_chip_speed_mps : robot.max_kick_speed_mps;
    kick.speed_mps = std::min(kick.speed_mps, static_cast<float>(cap));
    return kick;
}

}  // namespace

codec::RobotCommand MotionStage::command(const Situation& s, const world::Robot& me, const Intent& intent,
                                         const RobotRules& rules, const RobotAbilities& robot,
                                         const RulesConfig& rules_config, bool charge, RobotDebug& debug) {
    debug.target_m = intent.target_m;
    debug.target_heading_rad = intent.heading_rad;
    if (rules.halted) {
        planners_[me.id].reset();
        debug.route_m = {me.pos_m};
        codec::RobotCommand still;  // all zero: nobody moves in halt
        still.robot_id = me.id;
        still.charge_enable = charge;
        return still;
    }
    std::vector<motion::Obstacle> obstacles;
    obstacles.reserve(s.world().ours.size() + s.world().theirs.size() + 8);
    add_robots(obstacles, s.world().ours, me.id, true);
    add_robots(obstacles, s.world().theirs, 0, false);
    // A robot that does not mean to play the ball (or may not) goes around it.
    double ball_clearance = std::max(intent.ball_clearance_m, rules.ball_keepout_m.value_or(0.0));
    if (!intent.wants_ball || !rules.may_touch_ball) ball_clearance = std::max(ball_clearance, kMinBallGap_m);
    // The ball's keep-out is a zone around where it is now, not a moving body to dodge:
    // a robot must not step aside from a shot it could block, and a zone that moves
    // toward a robot must not freeze it (every predicted way would cross it).
    if (s.ball_seen && ball_clearance > kRobotRadius_m) {
        obstacles.push_back({s.ball_m, {0.0, 0.0}, ball_clearance - kRobotRadius_m});
    }
    if (rules.corridor) {
        const auto& [a, b] = *rules.corridor;
        const double len = (b - a).norm();
        const int n = std::max(1, static_cast<int>(std::ceil(len / kCorridorStep_m)));
        for (int i = 0; i <= n; ++i) {
            const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
            obstacles.push_back({p, {0.0, 0.0}, rules.corridor_m - kRobotRadius_m});
        }
    }
    // An obstacle the robot already stands in (the game stopped beside it, a robot
    // bumped into it) is shrunk to just clear of it, so the way out is open and no way
    // leads deeper in.
    for (motion::Obstacle& o : obstacles) {
        const double gap = (o.pos - me.pos_m).norm() - kRobotRadius_m - kPlannerClearance_m - kEscapeSlack_m;
        if (gap < o.radius_m) o.radius_m = std::max(0.0, gap);
    }
    motion::Limits limits = robot.limits;
    limits.v_max_mps = std::min({limits.v_max_mps, rules.speed_limit_mps, intent.speed_limit_mps});

    // A robot inside their defense area's keep-out (it followed its shot, the game
    // stopped around it) leaves it the shortest way first: a way to its spot planned as if
    // the area were open may cross the area, and the stop's grace runs out.
    const double their_keepout_m = kRobotRadius_m + rules.their_defense_margin_m;
    const bool leaving_their_defense = s.field.in_their_defense(me.pos_m, their_keepout_m);
    const Eigen::Vector2d target = leaving_their_defense
                                       ? way_out_of_their_defense(me.pos_m, s.field, their_keepout_m, obstacles)
                                       : intent.target_m;

    // The last decimetres to a spot to stand on, in proportion (see settle_velocity).
    std::optional<Eigen::Vector2d> own = leaving_their_defense ? std::nullopt : intent.velocity_mps;
    if (!own && !leaving_their_defense && !intent.wants_ball && intent.target_vel_mps.isZero() && !intent.leaving) {
        own = settle_velocity(me.pos_m, target, limits);
    }
    Eigen::Vector2d velocity{0.0, 0.0};
    const bool use_own_velocity =
        own && own->norm() <= limits.v_max_mps + 1e-9 && way_free(me.pos_m, target, obstacles, s.field, rules);
    if (use_own_velocity) {
        velocity = *own;
        debug.route_m = {me.pos_m, target};
    } else {
        motion::RouteRequest r;
        r.robot = {me.pos_m, me.vel_mps};
        r.limits = limits;
        r.to = target;
        r.to_vel = !leaving_their_defense && intent.target_vel_mps.norm() <= limits.v_max_mps ? intent.target_vel_mps
                                                                                              : Eigen::Vector2d::Zero();
        r.obstacles = obstacles;
        r.field = shape_of(s.field);
        // Keep the rules' distance to their defense area (stop, free kicks) by growing it.
        r.field.defense_depth_m += rules.their_defense_margin_m;
        r.field.defense_width_m += 2.0 * rules.their_defense_margin_m;
        // A robot standing in a defense area (it started there, or was pushed in) plans as
        // if the area were open: every way out starts inside it.
        const double planner_margin = kRobotRadius_m + kPlannerClearance_m;
        r.avoid_our_defense = !rules.may_enter_our_defense && !s.field.in_our_defense(me.pos_m, planner_margin);
        r.avoid_their_defense = !s.field.in_their_defense(me.pos_m, planner_margin + rules.their_defense_margin_m);
        r.stay_in_field = true;
        r.field_margin_m = -rules_config.field_margin_m;
        r.clearance_m = kPlannerClearance_m;
        r.robot_radius_m = kRobotRadius_m;
        r.period_s = robot.period_s;
        const motion::Route route = planners_[me.id].plan(r);
        velocity = route.command_vel;
        debug.route_m = route.path;
        if (velocity.norm() > limits.v_max_mps) velocity *= limits.v_max_mps / velocity.norm();
    }
    velocity = shield(velocity, me.pos_m, s.field, rules,
                      s.ball_seen ? std::optional<Eigen::Vector2d>(s.ball_m) : std::nullopt, limits.decel_mps2);
    const motion::HeadingPlan turn =
        motion::plan_heading(me.theta_rad, me.omega_radps, intent.heading_rad, robot.angular, robot.period_s);
    motion::Actuators actuators;
    actuators.charge_enable = charge;
    if (rules.may_touch_ball) {
        actuators.dribbler_radps = std::min(intent.dribbler_radps, static_cast<float>(robot.max_dribbler_radps));
        actuators.kick = within_abilities(intent.kick, robot);
    }
    return motion::to_robot_command(me.id, velocity, me.theta_rad, turn.omega_cmd_radps, robot.period_s, actuators);
}

void MotionStage::forget_others(const std::vector<std::uint8_t>& commanded) {
    std::erase_if(planners_, [&](const auto& entry) {
        return std::find(commanded.begin(), commanded.end(), entry.first) == commanded.end();
    });
}

}  // namespace rd::soccer
