// Fixed positions, the kickers of our kickoff, free kicks and penalties, and ball placement.
#include <algorithm>
#include <cmath>

#include "ball_handling.hpp"
#include "rd/soccer/geometry.hpp"
#include "skills.hpp"

namespace rd::soccer {

namespace {

using referee::Phase;

constexpr double kSetPlayStandoff_m = 0.25;  // behind the ball while waiting for the start
constexpr double kPlacedWithin_m = 0.08;     // the rules accept 0.15 m
constexpr double kPlacerRetreat_m = 0.3;
constexpr double kPlacerSpeed_mps = 0.8;
constexpr double kPlacerPullSpeed_mps = 0.5;  // backwards, the ball held by the dribbler alone
constexpr double kPlacerCatchWithin_m = 0.4;  // this near the ball, the placer slows to take it
constexpr double kPlacerCatchSpeed_mps = 0.3;
constexpr double kPlacerStill_mps = 0.3;    // let go of the ball below this speed
constexpr double kPushRoom_m = 0.3;         // behind the ball, to line up and push it
constexpr double kPushRoomOutside_m = 0.1;  // ... may lie this far past the field lines
constexpr double kPlacedSpeed_mps = 0.05;   // the ball lies still
constexpr double kKeepHeadingWithin_m = 0.2;
constexpr double kPassArrive_mps = 2.0;
constexpr double kAutoMinOpening_rad = 5.0 * M_PI / 180.0;
constexpr double kForwardKickoff_m = 0.5;  // a kickoff aim at least this far ahead of the ball

}  // namespace

Intent position(const SkillContext& c, const world::Robot& /*me*/, const SkillParams& p) {
    const Situation& s = c.situation;
    Intent in;
    in.target_m = {p[param::kPositionX], p[param::kPositionY]};
    in.heading_rad = p[param::kPositionFaceBall] != 0.0 ? heading_to(in.target_m, s.ball_m)
                                                        : heading_to(in.target_m, s.field.their_goal());
    return in;
}

Intent set_play_kicker(const SkillContext& c, const world::Robot& me, const SkillParams& p, SkillId skill) {
    const Situation& s = c.situation;
    const Phase phase = s.world().referee.game.phase;
    const auto mode = static_cast<SetPlayKick>(static_cast<int>(p[param::kSetPlayKick]));
    const double speed = p[param::kSetPlaySpeed];
    // An indirect free kick may not score directly: pass (or chip to a teammate).
    const bool may_score = !(skill == SkillId::FreeKickTaker && s.world().referee.game.indirect);
    std::pair<Eigen::Vector2d, codec::KickRequest> kick;
    switch (mode) {
        case SetPlayKick::Shoot:
            kick = choose_kick(c, me.id, speed, kPassArrive_mps, 0.0, false, false, may_score);
            break;
        case SetPlayKick::Pass: kick = choose_kick(c, me.id, speed, kPassArrive_mps, 10.0, true, false, false); break;
        case SetPlayKick::Chip:
            kick = choose_kick(c, me.id, speed, kPassArrive_mps, 10.0, true, false, false);
            kick.second = chip_kick(std::min(kick.second.speed_mps, 4.0f));
            break;
        case SetPlayKick::Auto:
            // A blocked kick is chipped, over the robots that crowd it.
            kick = choose_kick(c, me.id, speed, kPassArrive_mps, kAutoMinOpening_rad, true, true, may_score);
            break;
    }
    if (skill == SkillId::PenaltyKicker && may_score) {
        // At the corner farther from their goalkeeper (the robot nearest their goal).
        const Field& f = s.field;
        double keeper_y = 0.0;
        double nearest = 1e9;
        for (const world::Robot& r : s.world().theirs) {
            const double d = (r.pos_m - f.their_goal()).norm();
            if (d < nearest) {
                nearest = d;
                keeper_y = r.pos_m.y();
            }
        }
        const double corner = 0.5 * f.goal_width_m - 2.0 * kBallRadius_m - 0.03;
        kick = {{f.half_length(), keeper_y > 0.0 ? -corner : corner}, straight_kick(speed)};
    }
    if (skill == SkillId::KickoffKicker && kick.first.x() < s.ball_m.x() + kForwardKickoff_m) {
        // The kicker stays in our half until the ball is in play, so a kickoff goes forward:
        // at their goal, chipped when a robot stands on the line.
        kick = choose_kick(c, me.id, speed, kPassArrive_mps, kAutoMinOpening_rad, false, true, true);
    }
    const bool may_kick = (skill == SkillId::KickoffKicker && phase == Phase::Kickoff) ||
                          (skill == SkillId::PenaltyKicker && phase == Phase::Penalty) ||
                          (skill == SkillId::FreeKickTaker && phase == Phase::FreeKick) || phase == Phase::Running;
    if (may_kick) return play_ball(c, me, kick.first, kick.second);
    Intent in;
    Eigen::Vector2d dir = kick.first - s.ball_m;
    if (dir.norm() < 1e-9) dir = Eigen::Vector2d(1.0, 0.0);
    in.target_m = s.ball_m - dir.normalized() * kSetPlayStandoff_m;
    in.heading_rad = angle_of(dir);
    return in;
}

Intent placer(const SkillContext& c, const world::Robot& me) {
    const Situation& s = c.situation;
    const auto& target = s.world().referee.designated_position_m;
    Intent in;
    if (!target || !s.ball_seen) {
        in.target_m = me.pos_m;
        in.heading_rad = me.theta_rad;
        return in;
    }
    const Eigen::Vector2d to_ball = s.ball_m - me.pos_m;
    const double off_target = (s.ball_m - *target).norm();
    if (off_target < kPlacedWithin_m && s.ball_vel_mps.norm() < kPlacedSpeed_mps) {
        // Placed and still: let go and step back so the ball lies free.
        const Eigen::Vector2d away =
            to_ball.norm() > 1e-6 ? Eigen::Vector2d(-to_ball.normalized()) : Eigen::Vector2d(-1, 0);
        in.target_m = s.ball_m + away * kPlacerRetreat_m;
        in.heading_rad = angle_of(to_ball);
        in.ball_clearance_m = kPlacerRetreat_m - 0.05;
        return in;
    }
    // A ball by the wall (out over a line) has no room behind it to push it from: take it
    // from the field side and pull it back on the dribbler, driving backwards.
    const Eigen::Vector2d to_target =
        off_target > 1e-6 ? Eigen::Vector2d((*target - s.ball_m) / off_target) : Eigen::Vector2d(1.0, 0.0);
    const bool pull = !s.field.in_field(s.ball_m - to_target * kPushRoom_m, -kPushRoomOutside_m);
    const double sense = pull ? -1.0 : 1.0;  // the robot faces the target (push) or away from it (pull)
    if (ball_at_front(me, s.ball_m) && off_target < kPlacedWithin_m && me.vel_mps.norm() < kPlacerStill_mps) {
        // There and slow: the dribbler off and still, so the ball comes to rest before we step
        // back (held on a spinning dribbler it jitters and never lies still).
        in.target_m = me.pos_m;
        in.heading_rad = me.theta_rad;
        in.wants_ball = true;
        return in;
    }
    if (ball_at_front(me, s.ball_m)) {
        // Carry it on the dribbler until the ball, not the robot, is on the target; near it,
        // keep the heading (the direction to the target turns wild there).
        const double heading =
            off_target > kKeepHeadingWithin_m ? angle_of(sense * (*target - s.ball_m)) : me.theta_rad;
        in.heading_rad = heading;
        in.target_m = *target - unit(heading) * (kFront_m + kBallRadius_m);
        in.speed_limit_mps = pull ? kPlacerPullSpeed_mps : kPlacerSpeed_mps;
        in.dribbler_radps = static_cast<float>(c.config.dribbler_radps);
        in.wants_ball = true;
        return in;
    }
    // Get behind it (toward the target, or toward the wall to pull it), dribbler on, no kick.
    in = play_ball(c, me, pull ? Eigen::Vector2d(s.ball_m - to_target) : *target, codec::KickRequest{});
    in.kick = codec::KickRequest{};
    in.dribbler_radps = static_cast<float>(c.config.dribbler_radps);
    // To take the ball on the dribbler, not to kick it: the route slows down onto it, where
    // a kicker's straight run at the approach speed knocks it away.
    in.velocity_mps.reset();
    if ((me.pos_m - s.ball_m).norm() < kPlacerCatchWithin_m)
        in.speed_limit_mps = std::min(in.speed_limit_mps, kPlacerCatchSpeed_mps);
    return in;
}

}  // namespace rd::soccer
