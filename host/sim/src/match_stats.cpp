#include "rd/sim/match_stats.hpp"

#include <cmath>

namespace rd::sim {

namespace {

constexpr double kShotMinSpeed_mps = 1.0;
constexpr double kPostMargin_m = 0.1;
constexpr double kPassMin_m = 0.5;
constexpr double kInterceptReach_m = 0.3;
constexpr double kMovingBall_mps = 0.5;

std::size_t at(TeamColor t) { return static_cast<std::size_t>(t); }

}  // namespace

void MatchStats::on_kick(const KickRecord& kick, const Eigen::Vector2d& from_m, double attack_sign) {
    TeamStats& s = team_[at(kick.team)];
    ++s.kicks;
    const Eigen::Vector2d v = kick.velocity_mps.head<2>();
    const double goal_x = attack_sign * 0.5 * field_.length_m;
    if (v.norm() >= kShotMinSpeed_mps && v.x() * attack_sign > 0.0) {
        const double t = (goal_x - from_m.x()) / v.x();
        const double y = from_m.y() + t * v.y();
        if (t > 0.0 && std::abs(y) < 0.5 * field_.goal_width_m + kPostMargin_m) ++s.shots;
    }
    kick_ = OpenKick{kick.team, kick.robot_id, from_m};
}

void MatchStats::on_touch(const Touch& touch) {
    if (!kick_) return;
    const OpenKick k = *kick_;
    const bool own = touch.team == k.team;
    if (own && touch.id == k.id && (touch.where_m - k.from_m).norm() < kPassMin_m) return;  // still the kicker's
    kick_.reset();
    if (!touch.in_play) return;
    if (own) {
        if (touch.id != k.id && (touch.where_m - k.from_m).norm() >= kPassMin_m) ++team_[at(k.team)].passes;
        return;
    }
    TeamStats& s = team_[at(touch.team)];
    ++s.intercepts_succeeded;
    ++s.intercepts_tried;  // a touch first is a try too (counted once)
    if (k.tried_by_other) --s.intercepts_tried;
}

void MatchStats::on_ms(const GameController& gc, const BallState& ball, const std::vector<TruthRobot>& robots) {
    if (!gc.running()) {
        if (kick_ && ball.vel_mps.head<2>().norm() < 0.05) kick_.reset();
        return;
    }
    ++in_play_ms_;
    if (const auto last = gc.last_touch()) ++possession_ms_[at(last->team)];
    if (!kick_ || ball.vel_mps.head<2>().norm() < kMovingBall_mps) return;
    if (kick_->tried_by_other) return;
    for (const TruthRobot& r : robots) {
        if (r.team == kick_->team) continue;
        if ((r.state.pos_m - ball.pos_m.head<2>()).norm() < kInterceptReach_m) {
            kick_->tried_by_other = true;
            ++team_[at(r.team)].intercepts_tried;
            return;
        }
    }
}

TeamStats MatchStats::result(TeamColor team, const GameController& gc) const {
    TeamStats s = team_[at(team)];
    s.goals = gc.score(team);
    s.fouls = gc.counters(team).fouls;
    s.legality = gc.counters(team).legality;
    s.placements = gc.counters(team).placements;
    s.foul_types = gc.counters(team).foul_types;
    s.possession =
        in_play_ms_ == 0 ? 0.0 : static_cast<double>(possession_ms_[at(team)]) / static_cast<double>(in_play_ms_);
    return s;
}

}  // namespace rd::sim
