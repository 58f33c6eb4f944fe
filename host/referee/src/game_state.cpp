#include "rd/referee/game_state.hpp"

namespace rd::referee {

namespace {

using vision::TeamColor;

constexpr TeamColor Y = TeamColor::Yellow;
constexpr TeamColor B = TeamColor::Blue;

GameState with(Phase phase, std::optional<TeamColor> team = std::nullopt, bool indirect = false) {
    GameState s;
    s.phase = phase;
    s.team = team;
    s.indirect = indirect;
    return s;
}

bool waits_for_ball(Phase p) { return p == Phase::Kickoff || p == Phase::Penalty || p == Phase::FreeKick; }

GameState apply(const GameState& prev, Command c) {
    switch (c) {
        case Command::Halt: return with(Phase::Halt);
        case Command::Stop:
        case Command::GoalYellow:  // deprecated: the game controller follows with STOP
        case Command::GoalBlue:
        // A command newer than this build: keep the distance rules of STOP (always
        // legal, unlike playing on) until a command we know arrives.
        case Command::Unknown: return with(Phase::Stop);
        case Command::ForceStart: return with(Phase::Running);
        case Command::NormalStart:
            if (prev.phase == Phase::PrepareKickoff) return with(Phase::Kickoff, prev.team);
            if (prev.phase == Phase::PreparePenalty) return with(Phase::Penalty, prev.team);
            return with(Phase::Running);
        case Command::PrepareKickoffYellow: return with(Phase::PrepareKickoff, Y);
        case Command::PrepareKickoffBlue: return with(Phase::PrepareKickoff, B);
        case Command::PreparePenaltyYellow: return with(Phase::PreparePenalty, Y);
        case Command::PreparePenaltyBlue: return with(Phase::PreparePenalty, B);
        case Command::DirectFreeYellow: return with(Phase::FreeKick, Y);
        case Command::DirectFreeBlue: return with(Phase::FreeKick, B);
        case Command::IndirectFreeYellow: return with(Phase::FreeKick, Y, true);
        case Command::IndirectFreeBlue: return with(Phase::FreeKick, B, true);
        case Command::TimeoutYellow: return with(Phase::Timeout, Y);
        case Command::TimeoutBlue: return with(Phase::Timeout, B);
        case Command::BallPlacementYellow: return with(Phase::BallPlacement, Y);
        case Command::BallPlacementBlue: return with(Phase::BallPlacement, B);
    }
    return with(Phase::Halt);  // unreachable for decoded messages; halting is the safe answer
}

}  // namespace

std::string_view name(Phase p) {
    switch (p) {
        case Phase::Halt: return "halt";
        case Phase::Stop: return "stop";
        case Phase::PrepareKickoff: return "prepare-kickoff";
        case Phase::Kickoff: return "kickoff";
        case Phase::PreparePenalty: return "prepare-penalty";
        case Phase::Penalty: return "penalty";
        case Phase::FreeKick: return "free-kick";
        case Phase::BallPlacement: return "ball-placement";
        case Phase::Timeout: return "timeout";
        case Phase::Running: return "running";
    }
    return "unknown";
}

GameState on_referee(const GameState& state, const RefereeMessage& message,
                     const std::optional<Eigen::Vector2d>& ball_m) {
    if (state.command_counter && *state.command_counter == message.command_counter) return on_ball(state, ball_m);
    GameState next = apply(state, message.command);
    next.command_counter = message.command_counter;
    if (waits_for_ball(next.phase)) next.ball_at_kick_m = ball_m;
    return next;
}

GameState on_ball(const GameState& state, const std::optional<Eigen::Vector2d>& ball_m) {
    if (!waits_for_ball(state.phase) || !ball_m) return state;
    GameState next = state;
    if (!next.ball_at_kick_m) {
        // The ball was unseen when the kick was allowed: measure from where it first shows.
        next.ball_at_kick_m = ball_m;
        return next;
    }
    if ((*ball_m - *next.ball_at_kick_m).norm() < kBallMovedDistance_m) return next;
    GameState running = with(Phase::Running);
    running.command_counter = state.command_counter;
    return running;
}

}  // namespace rd::referee
