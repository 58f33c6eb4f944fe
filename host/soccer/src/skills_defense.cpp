// Goalkeeper, ShootCut, PassCut (paper 4), defender and wall.
#include <algorithm>
#include <cmath>

#include "ball_handling.hpp"
#include "rd/motion/mark.hpp"
#include "rd/soccer/geometry.hpp"
#include "skills.hpp"

namespace rd::soccer {

namespace {

constexpr double kKeeperLine_m = 0.12;  // the keeper's line in front of the goal line
constexpr double kKeeperArc_m = 0.45;   // its farthest step toward the ball on the bisector
constexpr double kWallSpacing_m = 2.0 * kRobotRadius_m + 0.02;
constexpr double kDefenderGap_m = 0.08;  // outside the defense area's edge

// Point at distance r from the goal centre toward p, inside the defense area.
Eigen::Vector2d on_goal_arc(const Field& f, const Eigen::Vector2d& toward, double r) {
    const Eigen::Vector2d g = f.our_goal();
    Eigen::Vector2d d = toward - g;
    if (d.x() < 0.05) d.x() = 0.05;  // never behind the goal line
    return g + d.normalized() * r;
}

// Where a ball at p rolling with v crosses the line x = x_line, if it gets there.
std::optional<double> crossing_y(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double x_line) {
    if (v.x() >= -1e-6) return std::nullopt;
    const double t = (x_line - p.x()) / v.x();
    if (t < 0.0) return std::nullopt;
    return p.y() + v.y() * t;
}

// The point where the line from the ball to our goal centre leaves our defense area
// grown by `margin` (the front or a side), shifted sideways along that edge by `shift`.
Eigen::Vector2d defense_edge_point(const Field& f, const Eigen::Vector2d& ball, double margin, double shift) {
    const Eigen::Vector2d g = f.our_goal();
    const double front_x = -f.half_length() + f.defense_depth_m + margin;
    const double half_w = 0.5 * f.defense_width_m + margin;
    Eigen::Vector2d d = ball - g;
    if (d.x() < 0.05) d.x() = 0.05;
    // Scale d to reach the front line, or a side line if that comes first.
    const double t_front = (front_x - g.x()) / d.x();
    const double t_side = std::abs(d.y()) > 1e-9 ? half_w / std::abs(d.y()) : 1e9;
    if (t_front <= t_side) return {front_x, std::clamp(g.y() + d.y() * t_front + shift, -half_w, half_w)};
    const double side_y = d.y() > 0.0 ? half_w : -half_w;
    return {std::clamp(g.x() + d.x() * t_side - (d.y() > 0.0 ? shift : -shift), g.x() + 0.1, front_x), side_y};
}

// Slot 1 in the middle, then alternately to either side.
double slot_offset(int slot, double spacing) {
    if (slot <= 1) return 0.0;
    const int k = slot / 2;
    return (slot % 2 == 0 ? 1.0 : -1.0) * spacing * k;
}

const world::Robot* their_robot(const Situation& s, std::span<const std::uint8_t> threats, double rank) {
    const auto i = static_cast<std::size_t>(std::max(1.0, rank)) - 1;
    return i < threats.size() ? s.theirs(threats[i]) : nullptr;
}

}  // namespace

Intent goalkeeper(const SkillContext& c, const world::Robot& me) {
    const Situation& s = c.situation;
    const Field& f = s.field;
    const bool their_penalty = (s.world().referee.game.phase == referee::Phase::PreparePenalty ||
                                s.world().referee.game.phase == referee::Phase::Penalty) &&
                               !s.world().referee.ours;
    Intent in;
    in.heading_rad = heading_to(me.pos_m, s.ball_m);
    const double line_x = -f.half_length() + (their_penalty ? kRobotRadius_m : kKeeperLine_m);
    const double post_y = 0.5 * f.goal_width_m - kRobotRadius_m;
    // A ball on its way into the goal: to where it crosses the keeper's line.
    if (const auto y = crossing_y(s.ball_m, s.ball_vel_mps, line_x);
        y && s.ball_vel_mps.norm() > 0.3 && std::abs(*y) < 0.5 * f.goal_width_m + 0.2) {
        in.target_m = {line_x, std::clamp(*y, -post_y, post_y)};
        return in;
    }
    if (their_penalty) {
        in.target_m = {line_x, std::clamp(s.ball_m.y() * 0.3, -post_y, post_y)};
        return in;
    }
    // A slow ball in our defense area: clear it, away from their robots.
    const bool running = s.world().referee.game.phase == referee::Phase::Running;
    if (running && s.ball_seen && f.in_our_defense(s.ball_m) && s.ball_vel_mps.norm() < 0.5 &&
        s.their_ball_distance_m > 0.4) {
        const Eigen::Vector2d aim = {0.0, s.ball_m.y() >= 0.0 ? f.half_width() : -f.half_width()};
        return play_ball(c, me, aim, chip_kick(c.config.goalkeeper_clear_speed_mps));
    }
    // Otherwise on the bisector of the goal as the ball sees it, stepping out as it nears.
    const double dist = (s.ball_m - f.our_goal()).norm();
    const double r = std::clamp(kKeeperArc_m * (1.0 - (dist - 1.0) / 4.0), kKeeperLine_m, kKeeperArc_m);
    in.target_m = on_goal_arc(f, s.ball_m, r);
    in.target_m.y() = std::clamp(in.target_m.y(), -post_y - 0.1, post_y + 0.1);
    return in;
}

Intent mark(const SkillContext& c, const world::Robot& me, const SkillParams& p, MarkDebug::Kind kind) {
    const Situation& s = c.situation;
    const world::Robot* threat = their_robot(s, c.threats, p[param::kThreatRank]);
    Intent in;
    if (threat == nullptr) {  // nobody to mark: guard the ball-goal line
        in.target_m = defense_edge_point(s.field, s.ball_m, kRobotRadius_m + kDefenderGap_m, 0.0);
        in.heading_rad = heading_to(in.target_m, s.ball_m);
        return in;
    }
    const Eigen::Vector2d anchor = kind == MarkDebug::Kind::ShootCut ? s.field.our_goal() : s.ball_m;
    motion::MarkRequest r;
    r.anchor = anchor;
    r.threat = threat->pos_m;
    r.defender = me.pos_m;
    r.t1_m = c.config.t1_m;
    r.d1_m = c.config.d1_m;
    r.method = c.config.mark_method;
    r.min_threat_distance_m = 2.0 * kRobotRadius_m + 0.05;
    in.target_m = motion::mark_target(r);
    in.heading_rad = heading_to(in.target_m, kind == MarkDebug::Kind::ShootCut ? threat->pos_m : s.ball_m);
    in.mark = MarkDebug{kind, me.id, anchor, threat->pos_m, in.target_m};
    return in;
}

Intent defender(const SkillContext& c, const world::Robot& /*me*/, const SkillParams& p) {
    const Situation& s = c.situation;
    Intent in;
    const int slot = static_cast<int>(p[param::kSlot]);
    in.target_m =
        defense_edge_point(s.field, s.ball_m, kRobotRadius_m + kDefenderGap_m, slot_offset(slot, kWallSpacing_m));
    in.heading_rad = heading_to(in.target_m, s.ball_m);
    return in;
}

Intent wall(const SkillContext& c, const world::Robot& /*me*/, const SkillParams& p, double distance_m) {
    const Situation& s = c.situation;
    Intent in;
    Eigen::Vector2d to_goal = s.field.our_goal() - s.ball_m;
    if (to_goal.norm() < 1e-6) to_goal = Eigen::Vector2d(-1.0, 0.0);
    to_goal.normalize();
    const Eigen::Vector2d side(-to_goal.y(), to_goal.x());
    const int slot = static_cast<int>(p[param::kSlot]);
    in.target_m = s.ball_m + to_goal * distance_m + side * slot_offset(slot, kWallSpacing_m);
    in.heading_rad = heading_to(in.target_m, s.ball_m);
    return in;
}

}  // namespace rd::soccer
