#include "ball_handling.hpp"

#include <algorithm>
#include <cmath>

#include "field_shape_of.hpp"
#include "rd/soccer/geometry.hpp"

namespace rd::soccer {

namespace {

constexpr double kContact_m = kRobotRadius_m + kBallRadius_m + 0.005;  // centre to ball centre, touching
constexpr double kStaging_m = 0.28;  // stand here behind the ball before the last approach
// Off the kick line, and turned from it, by less: aligned (the push steers back onto the
// line). Looser, the ball meets the front off its middle, bounces off before the IR pairs
// see it, and the kick fires at nothing.
constexpr double kAlignedLateral_m = 0.02;
constexpr double kAlignedHeading_rad = 0.08;
constexpr double kArmTimeout_s = 0.5;
constexpr double kArmedOnTheWay_rad = 0.25;

double heading_error(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * M_PI)); }

// The last approach to a still ball drives a proportional velocity, not the planner's
// time-optimal way: that overshoots sideways over these few centimetres, and the robot
// then passes beside the ball instead of through it.
constexpr double kLineUpGain_per_s = 4.0;  // velocity per metre off the target (or the kick line)

Eigen::Vector2d capped(const Eigen::Vector2d& v, double v_max) {
    return v.norm() > v_max ? Eigen::Vector2d(v * (v_max / v.norm())) : v;
}

constexpr double kBeyondLanding_m = kRobotRadius_m + kBallRadius_m + 0.03;
constexpr double kPushing_m = 0.2;
constexpr double kPushingSpeed_mps = 0.5;

constexpr double kOrbitFrom_m = 1.2;      // nearer the ball than this, the robot walks round it ...
constexpr double kOrbitRadius_m = 0.3;    // ... on this circle ...
constexpr double kOrbitStep_rad = 0.7;    // ... this far ahead of where it is
constexpr double kOrbitInField_m = -0.1;  // the circle may leave the field lines by this much (rules: 0.15)

// Where to go next on the way round the ball to the staging point behind it: a step along
// the circle on the shorter side, or the other when the shorter one leaves the field. Asked
// for the far side at once, the route planner dithers where the ball lies by a line or in
// a corner: every way round looks as long, and the robot swings to and fro in front of it.
Eigen::Vector2d round_the_ball(const Field& f, const Eigen::Vector2d& me, const Eigen::Vector2d& ball,
                               const Eigen::Vector2d& staging) {
    const Eigen::Vector2d rel = me - ball;
    if (rel.norm() > kOrbitFrom_m || rel.norm() < 1e-6) return staging;
    const double from = angle_of(rel);
    const double gap = std::remainder(angle_of(staging - ball) - from, 2.0 * M_PI);
    if (std::abs(gap) <= kOrbitStep_rad) return staging;
    const auto stays_in_field = [&](double sense) {
        const double arc = sense * gap > 0.0 ? std::abs(gap) : 2.0 * M_PI - std::abs(gap);
        for (double a = 0.0; a < arc - kOrbitStep_rad; a += 0.15) {  // the last step: to the staging point
            if (!f.in_field(ball + kOrbitRadius_m * unit(from + sense * a), kOrbitInField_m)) return false;
        }
        return true;
    };
    double sense = gap > 0.0 ? 1.0 : -1.0;
    if (!stays_in_field(sense) && stays_in_field(-sense)) sense = -sense;
    return ball + kOrbitRadius_m * unit(from + sense * kOrbitStep_rad);
}

}  // namespace

bool ball_at_front(const world::Robot& me, const Eigen::Vector2d& ball) {
    const Eigen::Vector2d heading = unit(me.theta_rad);
    const Eigen::Vector2d rel = ball - me.pos_m;
    const double ahead = rel.dot(heading);
    const double side = std::abs(rel.x() * heading.y() - rel.y() * heading.x());
    return ahead > kFront_m - 0.01 && ahead < kFront_m + 2.0 * kBallRadius_m + 0.02 && side < 0.04;
}

namespace {}  // namespace

codec::KickRequest straight_kick(double speed_mps) {
    return {codec::KickKind::Straight, static_cast<float>(speed_mps), codec::KickTrigger::WhenBallSensed,
            static_cast<float>(kArmTimeout_s)};
}

codec::KickRequest chip_kick(double speed_mps) {
    return {codec::KickKind::Chip, static_cast<float>(speed_mps), codec::KickTrigger::WhenBallSensed,
            static_cast<float>(kArmTimeout_s)};
}

double heading_to(const Eigen::Vector2d& from, const Eigen::Vector2d& to) { return angle_of(to - from); }

Eigen::Vector2d kick_spot(const Eigen::Vector2d& ball, const Eigen::Vector2d& aim) {
    Eigen::Vector2d dir = aim - ball;
    if (dir.norm() < 1e-9) dir = Eigen::Vector2d(1.0, 0.0);
    return ball - dir.normalized() * kContact_m;
}

double pass_speed(const SkillContext& c, double distance_m, double arrive_speed_mps) {
    const double v = std::sqrt(arrive_speed_mps * arrive_speed_mps + 2.0 * c.config.ball_decel_mps2 * distance_m);
    return std::min(v, c.robot.max_kick_speed_mps);
}

Intent play_ball(const SkillContext& c, const world::Robot& me, const Eigen::Vector2d& aim,
                 const codec::KickRequest& kick) {
    const Situation& s = c.situation;
    Intent in;
    in.wants_ball = true;
    in.dribbler_radps = static_cast<float>(c.config.dribbler_radps);
    const Eigen::Vector2d ball = s.ball_m;
    const double ball_speed = s.ball_vel_mps.norm();
    // A ball on my own dribbler, or that I am pushing, moves because I do: not one to intercept.
    const bool mine = ball_at_front(me, ball) || ((ball - me.pos_m).norm() < kPushing_m &&
                                                  (s.ball_vel_mps - me.vel_mps).norm() < kPushingSpeed_mps);
    if (s.ball_landing_m && !mine) {
        // Chipped: its floor point passes under the robots, so meet it where it comes down,
        // a robot's depth beyond, so that it lands in front of the dribbler, not on the robot.
        const Eigen::Vector2d along =
            s.ball_vel_mps.norm() > 1e-6 ? s.ball_vel_mps.normalized() : Eigen::Vector2d::Zero();
        in.target_m = *s.ball_landing_m + along * kBeyondLanding_m;
        in.heading_rad = heading_to(in.target_m, aim);
        in.kick = kick;
        in.intercept = InterceptDebug{me.id, in.target_m, s.ball_lands_in_s};
        return in;
    }
    if (s.ball_seen && ball_speed > c.config.intercept_min_ball_speed_mps && !mine) {
        motion::InterceptRequest r;
        r.robot = {me.pos_m, me.vel_mps};
        r.limits = c.robot.limits;
        r.ball_pos = ball;
        r.ball_vel = s.ball_vel_mps;
        r.ball_decel_mps2 = c.config.ball_decel_mps2;
        r.aim = aim;
        r.offset_m = c.config.offset_m;
        r.shrink_offset = c.config.shrink_offset;
        r.field = shape_of(s.field);
        r.period_s = c.robot.period_s;
        r.method = c.config.intercept_method;
        r.sample_trajectory = false;  // the skill steers by the command and the meet only
        const motion::InterceptResult meet = motion::intercept(r);
        if (meet.ok) {
            in.target_m = meet.meet;
            in.target_vel_mps = meet.meet_vel;
            in.velocity_mps = meet.command;
            in.heading_rad = heading_to(meet.meet, aim);
            in.kick = kick;
            in.intercept = InterceptDebug{me.id, meet.meet, meet.T};
            return in;
        }
    }
    Eigen::Vector2d dir = aim - ball;
    if (dir.norm() < 1e-9) dir = Eigen::Vector2d(1.0, 0.0);
    dir.normalize();
    const double kick_heading = angle_of(dir);
    in.heading_rad = kick_heading;
    const Eigen::Vector2d rel = me.pos_m - ball;
    const double behind = -rel.dot(dir);  // > 0: on the far side from the aim
    const double lateral = std::abs(rel.x() * dir.y() - rel.y() * dir.x());
    const bool aligned =
        behind > 0.0 && lateral < kAlignedLateral_m && heading_error(me.theta_rad, kick_heading) < kAlignedHeading_rad;
    if (aligned && behind < kStaging_m + 0.05) {
        // Through the ball: the kicker fires when the IR pairs see it.
        in.target_m = ball + dir * 0.05;
        in.speed_limit_mps = c.config.approach_speed_mps;
        // Forward at the approach speed, steering back onto the kick line.
        const Eigen::Vector2d off_line = rel + dir * behind;
        in.velocity_mps =
            capped(dir * c.config.approach_speed_mps - off_line * kLineUpGain_per_s, c.config.approach_speed_mps);
        in.kick = kick;
    } else if (behind > 0.0 && lateral < 0.5 * behind + 0.02) {
        // In the cone behind the ball: line up on the kick spot.
        // Armed already: from behind, the ball reaches the sensor only the right way round.
        in.target_m = kick_spot(ball, aim);
        in.speed_limit_mps = std::max(c.config.approach_speed_mps, 0.5 * c.robot.limits.v_max_mps);
        in.velocity_mps = capped((in.target_m - me.pos_m) * kLineUpGain_per_s, in.speed_limit_mps);
        in.kick = kick;
    } else {
        // Around the ball to the staging point, without touching it; facing the aim
        // already, a ball that reaches the sensor on the way goes the right way: kick it.
        in.target_m = round_the_ball(s.field, me.pos_m, ball, ball - dir * kStaging_m);
        in.ball_clearance_m = kStaging_m - 0.06;
        if (heading_error(me.theta_rad, kick_heading) < kArmedOnTheWay_rad) in.kick = kick;
    }
    return in;
}

}  // namespace rd::soccer
