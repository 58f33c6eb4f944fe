// Attacker (shoots at the widest open part of their goal, passes when blocked),
// receiver and supporter.
#include <algorithm>
#include <cmath>

#include "ball_handling.hpp"
#include "rd/soccer/geometry.hpp"
#include "skills.hpp"

namespace rd::soccer {

namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kPassMinClearance_m = 0.12;
constexpr double kPassMinDistance_m = 0.8;
constexpr double kPassMaxDistance_m = 5.5;
constexpr double kReceiveCone_m = 0.6;  // a ball whose line passes this close is coming to me
constexpr double kShotLaneHalfWidth_m = 0.6;
constexpr double kMinChipOpening_rad = 3.0 * kDegToRad;  // a chip bounces: less accurate than a shot

std::vector<Circle> blockers(const Situation& s, std::optional<std::uint8_t> except_ours) {
    std::vector<Circle> out;
    for (const world::Robot& r : s.world().theirs) out.push_back({r.pos_m, kRobotRadius_m});
    for (const world::Robot& r : s.world().ours) {
        if (!except_ours || r.id != *except_ours) out.push_back({r.pos_m, kRobotRadius_m});
    }
    return out;
}

// A chip flies over the robots this near the kicker (its flight is 2 m at the most; a robot
// stands 0.15 m high) and rolls on: a chip shot sees only the robots beyond.
constexpr double kChipCarry_m = 1.5;
constexpr double kChipShotRange_m = 5.0;  // farther, the rolling ball is too slow to beat anyone to the goal

std::vector<Circle> beyond_chip(const std::vector<Circle>& all, const Eigen::Vector2d& ball) {
    std::vector<Circle> out;
    for (const Circle& c : all) {
        if ((c.centre - ball).norm() > kChipCarry_m) out.push_back(c);
    }
    return out;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> their_posts(const Field& f) {
    const double hw = 0.5 * f.goal_width_m;
    return {{f.half_length(), -hw}, {f.half_length(), hw}};
}

}  // namespace

std::optional<Eigen::Vector2d> best_pass_target(const SkillContext& c, std::uint8_t me) {
    const Situation& s = c.situation;
    const std::vector<Circle> obstacles = blockers(s, me);
    const auto [a, b] = their_posts(s.field);
    std::optional<Eigen::Vector2d> best;
    double best_score = -1e9;
    for (const TeamMate& m : c.team) {
        if (m.id == me || m.skill == SkillId::Goalkeeper) continue;
        const double d = (m.pos_m - s.ball_m).norm();
        if (d < kPassMinDistance_m || d > kPassMaxDistance_m) continue;
        // In our half, never back toward our goal: a pass intercepted there is a shot at it.
        if (s.ball_m.x() < 0.0 && m.pos_m.x() < s.ball_m.x()) continue;
        const double clearance = line_clearance(s.ball_m, m.pos_m, obstacles);
        if (clearance < kPassMinClearance_m) continue;
        const auto opening = widest_opening(m.pos_m, a, b, obstacles);
        const double score = std::min(clearance, 1.0) + (opening ? opening->angle_rad * 3.0 : 0.0) + 0.1 * m.pos_m.x();
        if (score > best_score) {
            best_score = score;
            best = m.pos_m;
        }
    }
    return best;
}

std::pair<Eigen::Vector2d, codec::KickRequest> choose_kick(const SkillContext& c, std::uint8_t me, double shoot_speed,
                                                           double pass_arrive_speed, double min_opening_rad,
                                                           bool may_pass, bool may_chip, bool may_score) {
    const Situation& s = c.situation;
    const auto [a, b] = their_posts(s.field);
    const std::vector<Circle> in_the_way = blockers(s, me);
    const auto opening = widest_opening(s.ball_m, a, b, in_the_way);
    if (may_score && opening && opening->angle_rad >= min_opening_rad) {
        return {opening->centre(), straight_kick(std::min(shoot_speed, c.robot.max_kick_speed_mps))};
    }
    const double chip_speed = c.robot.max_chip_speed_mps;
    if (may_score && may_chip && (s.field.their_goal() - s.ball_m).norm() < kChipShotRange_m) {
        // Blocked only near the ball (robots crowding it): over them at the goal.
        const auto over = widest_opening(s.ball_m, a, b, beyond_chip(in_the_way, s.ball_m));
        if (over && over->angle_rad >= std::max(min_opening_rad, kMinChipOpening_rad)) {
            return {over->centre(), chip_kick(chip_speed)};
        }
    }
    if (may_pass || !may_score) {
        if (const auto target = best_pass_target(c, me)) {
            const double d = (*target - s.ball_m).norm();
            return {*target, straight_kick(pass_speed(c, d, pass_arrive_speed))};
        }
    }
    // Blocked: over the robots standing in the way, as far as a chip goes.
    if (may_chip && may_score) return {s.field.their_goal(), chip_kick(chip_speed)};
    if (may_score) return {opening ? opening->centre() : s.field.their_goal(), straight_kick(shoot_speed)};
    // Nowhere to pass and no goal allowed: play it forward toward a corner.
    return {{s.field.half_length() - 1.0, s.ball_m.y() >= 0.0 ? 1.5 : -1.5}, chip_kick(chip_speed)};
}

Intent attacker(const SkillContext& c, const world::Robot& me, const SkillParams& p) {
    const auto [aim, kick] = choose_kick(c, me.id, p[param::kAttackerShootSpeed], p[param::kAttackerPassSpeed],
                                         p[param::kAttackerMinOpening] * kDegToRad, p[param::kAttackerPass] != 0.0,
                                         p[param::kAttackerChipWhenBlocked] != 0.0, true);
    return play_ball(c, me, aim, kick);
}

namespace {

std::size_t receivers_in_team(const SkillContext& c) {
    return static_cast<std::size_t>(
        std::count_if(c.team.begin(), c.team.end(), [](const TeamMate& m) { return m.skill == SkillId::Receiver; }));
}

Eigen::Vector2d spot(const SkillContext& c, std::size_t index) {
    if (c.open_spots.empty()) return {0.5 * c.situation.field.half_length(), 0.0};
    return c.open_spots[std::min(index, c.open_spots.size() - 1)];
}

// Is the ball rolling toward p (its line passes within kReceiveCone_m, ahead of it)?
bool ball_coming_to(const Situation& s, const Eigen::Vector2d& p) {
    const Eigen::Vector2d v = s.ball_vel_mps;
    if (!s.ball_seen || v.norm() < 0.5) return false;
    const Eigen::Vector2d rel = p - s.ball_m;
    if (rel.dot(v) <= 0.0) return false;
    const double miss = std::abs(rel.x() * v.y() - rel.y() * v.x()) / v.norm();
    return miss < kReceiveCone_m;
}

}  // namespace

Intent receiver(const SkillContext& c, const world::Robot& me, const SkillParams& p) {
    const Situation& s = c.situation;
    if (ball_coming_to(s, me.pos_m)) {
        // One touch: meet the pass and shoot.
        const auto [aim, kick] = choose_kick(c, me.id, c.robot.max_kick_speed_mps, 2.0, 0.0, false, false, true);
        return play_ball(c, me, aim, kick);
    }
    Intent in;
    in.target_m = spot(c, static_cast<std::size_t>(p[param::kReceiverSlot]) - 1);
    in.heading_rad = heading_to(in.target_m, s.ball_m);
    in.dribbler_radps = static_cast<float>(c.config.dribbler_radps);
    return in;
}

Intent support(const SkillContext& c, const world::Robot& me, const SkillParams& p) {
    const Situation& s = c.situation;
    if (ball_coming_to(s, me.pos_m) && s.world().referee.game.phase == referee::Phase::Running) {
        const auto [aim, kick] = choose_kick(c, me.id, c.robot.max_kick_speed_mps, 2.0, 0.0, false, false, true);
        return play_ball(c, me, aim, kick);
    }
    Intent in;
    in.target_m = spot(c, receivers_in_team(c) + static_cast<std::size_t>(p[param::kSlot]) - 1);
    in.heading_rad = heading_to(in.target_m, s.ball_m);
    return in;
}

std::vector<Eigen::Vector2d> rank_open_spots(const Situation& s, std::size_t count) {
    const Field& f = s.field;
    const auto [a, b] = their_posts(f);
    const std::vector<Circle> them = [&] {
        std::vector<Circle> out;
        for (const world::Robot& r : s.world().theirs) out.push_back({r.pos_m, kRobotRadius_m});
        return out;
    }();
    struct Scored {
        Eigen::Vector2d p;
        double score;
    };
    std::vector<Scored> spots;
    constexpr double kStep_m = 0.5;
    for (double x = -0.5; x <= f.half_length() - 0.5; x += kStep_m) {
        for (double y = -f.half_width() + 0.5; y <= f.half_width() - 0.5 + 1e-9; y += kStep_m) {
            const Eigen::Vector2d p(x, y);
            if (f.in_their_defense(p, kRobotRadius_m + 0.3)) continue;
            const double from_ball = (p - s.ball_m).norm();
            if (from_ball < 1.0) continue;
            // Never in the way of a shot from the ball at their goal.
            if (distance_to_segment(p, s.ball_m, f.their_goal()) < kShotLaneHalfWidth_m) continue;
            const auto opening = widest_opening(p, a, b, them);
            const double clearance = std::min(line_clearance(s.ball_m, p, them), 1.0);
            double nearest_them = 3.0;
            for (const Circle& c : them) nearest_them = std::min(nearest_them, (c.centre - p).norm());
            const double score = (opening ? 4.0 * opening->angle_rad : 0.0) + 0.8 * clearance + 0.3 * nearest_them -
                                 0.15 * std::abs(from_ball - 2.5) - 0.05 * std::abs(y);
            spots.push_back({p, score});
        }
    }
    std::stable_sort(spots.begin(), spots.end(), [](const Scored& l, const Scored& r) { return l.score > r.score; });
    std::vector<Eigen::Vector2d> out;
    for (const Scored& sc : spots) {
        if (out.size() >= count) break;
        const bool apart =
            std::all_of(out.begin(), out.end(), [&](const Eigen::Vector2d& q) { return (q - sc.p).norm() >= 1.0; });
        if (apart) out.push_back(sc.p);
    }
    return out;
}

}  // namespace rd::soccer
