#include "rd/soccer/facts.hpp"

#include <algorithm>
#include <cmath>

#include "rd/referee/game_state.hpp"

namespace rd::soccer {

namespace {

constexpr Symbol kSymbols[] = {
#define RD_SOCCER_FACT_SYMBOL(id, name, type, doc) Symbol{name, ValueType::type, doc},
    RD_SOCCER_FACTS(RD_SOCCER_FACT_SYMBOL)
#undef RD_SOCCER_FACT_SYMBOL
};
static_assert(std::size(kSymbols) == kFactCount);

constexpr double kNearGoal_m = 3.0;

// Does a ball at p rolling with v (decelerating) cross our goal line between the posts?
bool toward_our_goal(const Situation& s) {
    const Eigen::Vector2d p = s.ball_m;
    const Eigen::Vector2d v = s.ball_vel_mps;
    if (!s.ball_seen || v.norm() < kBallMovingSpeed_mps || v.x() >= 0.0) return false;
    const double t = (p.x() - s.field.our_goal().x()) / -v.x();
    const double y = p.y() + v.y() * t;
    return std::abs(y) <= 0.5 * s.field.goal_width_m + kBallRadius_m;
}

// The game controller says during a stop what comes next: our free kick lets the taker
// stand on its kick line before the kick is allowed.
bool our_free_kick_next(const world::Snapshot& w) {
    using referee::Command;
    if (!w.referee.last_message || !w.referee.last_message->next_command) return false;
    const Command next = *w.referee.last_message->next_command;
    const bool yellow = next == Command::DirectFreeYellow || next == Command::IndirectFreeYellow;
    const bool blue = next == Command::DirectFreeBlue || next == Command::IndirectFreeBlue;
    return w.our_color == vision::TeamColor::Yellow ? yellow : blue;
}

}  // namespace

const SymbolTable& fact_symbols() {
    static const SymbolTable table{kSymbols};
    return table;
}

FactValues evaluate_facts(const Situation& s, double play_time_s) {
    using referee::Phase;
    const world::Snapshot& w = s.world();
    const referee::GameState& game = w.referee.game;
    const bool ours = w.referee.ours;
    const bool theirs = game.team.has_value() && !ours;
    const Phase phase = game.phase;
    const bool kickoff = phase == Phase::PrepareKickoff || phase == Phase::Kickoff;
    const bool penalty = phase == Phase::PreparePenalty || phase == Phase::Penalty;
    const bool free_kick = phase == Phase::FreeKick;
    const bool placement = phase == Phase::BallPlacement;
    const Eigen::Vector2d ball = s.ball_m;
    const double field_robots = static_cast<double>(w.ours.size()) - (s.keeper_id ? 1.0 : 0.0);
    const auto count_theirs = [&](auto&& pred) {
        return static_cast<double>(std::count_if(w.theirs.begin(), w.theirs.end(), pred));
    };

    FactValues v{};
    const auto set = [&](Fact f, double value) { v[static_cast<std::size_t>(f)] = value; };
    const auto flag = [&](Fact f, bool value) { set(f, value ? 1.0 : 0.0); };
    flag(Fact::Halt, phase == Phase::Halt);
    flag(Fact::Stop, phase == Phase::Stop);
    flag(Fact::Timeout, phase == Phase::Timeout);
    flag(Fact::Running, phase == Phase::Running);
    flag(Fact::PrepareKickoff, phase == Phase::PrepareKickoff);
    flag(Fact::OurKickoff, kickoff && ours);
    flag(Fact::TheirKickoff, kickoff && theirs);
    flag(Fact::OurPenalty, penalty && ours);
    flag(Fact::TheirPenalty, penalty && theirs);
    flag(Fact::OurFreeKick, free_kick && ours);
    flag(Fact::TheirFreeKick, free_kick && theirs);
    flag(Fact::IndirectFreeKick, free_kick && game.indirect);
    flag(Fact::OurFreeKickNext, phase == Phase::Stop && our_free_kick_next(w));
    flag(Fact::OurBallPlacement, placement && ours);
    flag(Fact::TheirBallPlacement, placement && theirs);
    flag(Fact::KickAllowed, phase == Phase::Kickoff || phase == Phase::Penalty || phase == Phase::FreeKick);
    flag(Fact::BallSeen, s.ball_seen);
    set(Fact::BallX, ball.x());
    set(Fact::BallY, ball.y());
    set(Fact::BallVx, s.ball_vel_mps.x());
    set(Fact::BallVy, s.ball_vel_mps.y());
    set(Fact::BallSpeed, s.ball_vel_mps.norm());
    set(Fact::BallDistOurGoal, (ball - s.field.our_goal()).norm());
    set(Fact::BallDistTheirGoal, (ball - s.field.their_goal()).norm());
    flag(Fact::BallMoving, s.ball_vel_mps.norm() > kBallMovingSpeed_mps);
    flag(Fact::BallInOurHalf, s.ball_seen && ball.x() < 0.0);
    flag(Fact::BallInTheirHalf, s.ball_seen && ball.x() > 0.0);
    flag(Fact::BallInOurDefense, s.ball_seen && s.field.in_our_defense(ball));
    flag(Fact::BallInTheirDefense, s.ball_seen && s.field.in_their_defense(ball));
    flag(Fact::BallInField, s.ball_seen && s.field.in_field(ball));
    flag(Fact::BallTowardOurGoal, toward_our_goal(s));
    flag(Fact::WeHaveBall, s.possession == Possession::Ours);
    flag(Fact::TheyHaveBall, s.possession == Possession::Theirs);
    flag(Fact::BallLoose, s.possession == Possession::Loose);
    flag(Fact::BallContested, s.possession == Possession::Contested);
    set(Fact::OurBallDistance, std::min(s.our_ball_distance_m, 1e9));
    set(Fact::TheirBallDistance, std::min(s.their_ball_distance_m, 1e9));
    set(Fact::OurScore, s.our_score);
    set(Fact::TheirScore, s.their_score);
    set(Fact::ScoreDiff, static_cast<double>(s.our_score) - static_cast<double>(s.their_score));
    set(Fact::TimeLeft, s.stage_time_left_s);
    set(Fact::OurRobots, static_cast<double>(w.ours.size()));
    set(Fact::FieldRobots, std::max(0.0, field_robots));
    set(Fact::TheirRobots, static_cast<double>(w.theirs.size()));
    flag(Fact::HaveGoalkeeper, s.keeper_id.has_value());
    set(Fact::TheirInOurHalf, count_theirs([](const world::Robot& r) { return r.pos_m.x() < 0.0; }));
    set(Fact::TheirNearOurGoal,
        count_theirs([&](const world::Robot& r) { return (r.pos_m - s.field.our_goal()).norm() < kNearGoal_m; }));
    set(Fact::PlayTime, play_time_s);
    return v;
}

}  // namespace rd::soccer
