#pragma once
// The named world facts play files are written in (their requirement, keep, done, abort
// and score expressions): game phase and whose turn, the ball, who has it, score, time,
// robots available, and how long the current play has run. One table: the name a play
// file uses, its type, what it means.
#include <array>
#include <cstddef>

#include "rd/soccer/expression.hpp"
#include "rd/soccer/situation.hpp"

namespace rd::soccer {

// X(enumerator, name in play files, type, meaning)
#define RD_SOCCER_FACTS(X)                                                                                     \
    X(Halt, "halt", Bool, "the referee halted the game: nobody moves")                                         \
    X(Stop, "stop", Bool, "the game is stopped: keep 0.5 m from the ball, at most 1.5 m/s")                    \
    X(Timeout, "timeout", Bool, "a team's timeout")                                                            \
    X(Running, "running", Bool, "normal play: anyone may play the ball")                                       \
    X(PrepareKickoff, "prepare_kickoff", Bool, "a kickoff is being prepared (either team)")                    \
    X(OurKickoff, "our_kickoff", Bool, "our kickoff, prepared or allowed, until the ball moves")               \
    X(TheirKickoff, "their_kickoff", Bool, "their kickoff, prepared or allowed, until the ball moves")         \
    X(OurPenalty, "our_penalty", Bool, "our penalty kick, prepared or allowed")                                \
    X(TheirPenalty, "their_penalty", Bool, "their penalty kick, prepared or allowed")                          \
    X(OurFreeKick, "our_free_kick", Bool, "our free kick, until the ball moves")                               \
    X(TheirFreeKick, "their_free_kick", Bool, "their free kick, until the ball moves")                         \
    X(IndirectFreeKick, "indirect_free_kick", Bool, "the free kick is indirect (no goal from it directly)")    \
    X(OurFreeKickNext, "our_free_kick_next", Bool, "stopped, and the referee's next command is our free kick") \
    X(OurBallPlacement, "our_ball_placement", Bool, "we place the ball at the designated position")            \
    X(TheirBallPlacement, "their_ball_placement", Bool, "they place the ball")                                 \
    X(KickAllowed, "kick_allowed", Bool, "a kickoff, penalty or free kick may be taken now")                   \
    X(BallSeen, "ball_seen", Bool, "the tracker has the ball")                                                 \
    X(BallX, "ball.x", Number, "ball x [m], team frame (our goal at -x)")                                      \
    X(BallY, "ball.y", Number, "ball y [m]")                                                                   \
    X(BallVx, "ball.vx", Number, "ball velocity x [m/s]")                                                      \
    X(BallVy, "ball.vy", Number, "ball velocity y [m/s]")                                                      \
    X(BallSpeed, "ball.speed", Number, "ball speed [m/s]")                                                     \
    X(BallDistOurGoal, "ball.dist_our_goal", Number, "ball to the centre of our goal [m]")                     \
    X(BallDistTheirGoal, "ball.dist_their_goal", Number, "ball to the centre of their goal [m]")               \
    X(BallMoving, "ball_moving", Bool, "ball faster than 0.2 m/s")                                             \
    X(BallInOurHalf, "ball_in_our_half", Bool, "ball at x < 0")                                                \
    X(BallInTheirHalf, "ball_in_their_half", Bool, "ball at x > 0")                                            \
    X(BallInOurDefense, "ball_in_our_defense", Bool, "ball inside our defense area")                           \
    X(BallInTheirDefense, "ball_in_their_defense", Bool, "ball inside their defense area")                     \
    X(BallInField, "ball_in_field", Bool, "ball inside the field lines")                                       \
    X(BallTowardOurGoal, "ball_toward_our_goal", Bool, "ball rolling on a line that enters our goal")          \
    X(WeHaveBall, "we_have_ball", Bool, "one of ours controls the ball, none of theirs is close")              \
    X(TheyHaveBall, "they_have_ball", Bool, "one of theirs controls the ball, none of ours is close")          \
    X(BallLoose, "ball_loose", Bool, "nobody controls the ball")                                               \
    X(BallContested, "ball_contested", Bool, "both teams are at the ball")                                     \
    X(OurBallDistance, "our.dist_ball", Number, "our nearest robot to the ball [m]")                           \
    X(TheirBallDistance, "their.dist_ball", Number, "their nearest robot to the ball [m]")                     \
    X(OurScore, "score.ours", Number, "our goals")                                                             \
    X(TheirScore, "score.theirs", Number, "their goals")                                                       \
    X(ScoreDiff, "score.diff", Number, "our goals minus theirs")                                               \
    X(TimeLeft, "time_left_s", Number, "time left in the stage [s] (1e9 when unknown)")                        \
    X(OurRobots, "robots.ours", Number, "our robots on the field, goalkeeper included")                        \
    X(FieldRobots, "robots.field", Number, "our robots on the field apart from the goalkeeper")                \
    X(TheirRobots, "robots.theirs", Number, "their robots on the field")                                       \
    X(HaveGoalkeeper, "have_goalkeeper", Bool, "our goalkeeper is on the field")                               \
    X(TheirInOurHalf, "their.in_our_half", Number, "their robots at x < 0")                                    \
    X(TheirNearOurGoal, "their.near_our_goal", Number, "their robots within 3 m of our goal")                  \
    X(PlayTime, "play_time_s", Number, "how long the current play has run [s] (0 for a candidate)")

enum class Fact : std::size_t {
#define RD_SOCCER_FACT_ENUM(id, name, type, doc) id,
    RD_SOCCER_FACTS(RD_SOCCER_FACT_ENUM)
#undef RD_SOCCER_FACT_ENUM
};

inline constexpr std::size_t kFactCount = 0
#define RD_SOCCER_FACT_COUNT(id, name, type, doc) +1
    RD_SOCCER_FACTS(RD_SOCCER_FACT_COUNT)
#undef RD_SOCCER_FACT_COUNT
    ;

using FactValues = std::array<double, kFactCount>;

[[nodiscard]] const SymbolTable& fact_symbols();

// Every fact of the frame; play_time_s is the current play's age (the selector sets it).
[[nodiscard]] FactValues evaluate_facts(const Situation& situation, double play_time_s = 0.0);

inline constexpr double kBallMovingSpeed_mps = 0.2;

}  // namespace rd::soccer
