#pragma once
// The game controller's game events, typed: why play stopped, who is at fault, where.
// Decoded by the oneof case (whose field numbers differ from the Type enum's for
// several events); a message without a known case falls back to its type field.
// Positions in metres, vision frame (game events are in metres on the wire).
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rd/vision/types.hpp"

namespace rd::referee {

enum class GameEventType : std::uint8_t {
    Unknown,
    // Ball out of the field (stopping)
    BallLeftFieldTouchLine,
    BallLeftFieldGoalLine,
    AimlessKick,
    // Stopping fouls
    AttackerTooCloseToDefenseArea,
    DefenderInDefenseArea,
    BoundaryCrossing,
    KeeperHeldBall,
    BotDribbledBallTooFar,
    BotPushedBot,
    BotHeldBallDeliberately,
    BotTippedOver,
    BotDroppedParts,
    // Non-stopping fouls
    AttackerTouchedBallInDefenseArea,
    BotKickedBallTooFast,
    BotCrashUnique,
    BotCrashDrawn,
    // Fouls while the ball is out of play
    DefenderTooCloseToKickPoint,
    BotTooFastInStop,
    BotInterferedPlacement,
    // Goals
    PossibleGoal,
    Goal,
    InvalidGoal,
    // Other
    AttackerDoubleTouchedBall,
    PlacementSucceeded,
    PenaltyKickFailed,
    NoProgressInGame,
    PlacementFailed,
    MultipleCards,
    MultipleFouls,
    BotSubstitution,
    ExcessiveBotSubstitution,
    TooManyRobots,
    ChallengeFlag,
    ChallengeFlagHandled,
    EmergencyStop,
    UnsportingBehaviorMinor,
    UnsportingBehaviorMajor,
    // Deprecated by the game controller, still in old logs
    Prepared,
    IndirectGoal,
    ChippedGoal,
    KickTimeout,
    AttackerTouchedOpponentInDefenseArea,
    AttackerTouchedOpponentInDefenseAreaSkipped,
    BotCrashUniqueSkipped,
    BotPushedBotSkipped,
    DefenderInDefenseAreaPartially,
    MultiplePlacementFailures,
};
inline constexpr std::size_t kGameEventTypeCount = 48;
// The game controller's Type name (BALL_LEFT_FIELD_TOUCH_LINE, ...); "UNKNOWN_GAME_EVENT_TYPE".
[[nodiscard]] std::string_view name(GameEventType t);
// The wire numbers: the oneof field and the Type enum value (0 for Unknown).
[[nodiscard]] std::uint32_t oneof_field(GameEventType t);
[[nodiscard]] std::uint32_t type_number(GameEventType t);

struct GameEvent {
    GameEventType type = GameEventType::Unknown;
    // The team the event is about: at fault for fouls, scoring for goals, placing for
    // placements, last touch for ball-out events. None for a drawn crash.
    std::optional<vision::TeamColor> team;
    // The robot: by_bot, kicking_bot (goals), violator (crash, push); bot_yellow for a drawn crash.
    std::optional<std::uint8_t> robot;
    // The other robot: victim (crash, push, touch); bot_blue for a drawn crash.
    std::optional<std::uint8_t> other_robot;
    std::optional<vision::TeamColor> kicking_team;  // goals: differs from team for own goals
    // Where: location (for a dribble, its start; for a goal, where it entered).
    std::optional<Eigen::Vector2d> location_m;
    std::optional<Eigen::Vector2d> kick_location_m;  // aimless kick, goals
    std::optional<Eigen::Vector2d> end_location_m;   // dribble: where the limit was reached
    std::optional<Eigen::Vector2d> ball_location_m;  // where the ball was when the foul happened
    std::optional<double> speed_mps;                 // bot speed, kick speed or crash speed
    std::optional<double> distance_m;                // to the kick point / defense area, left to place, pushed
    std::optional<double> duration_s;                // ball held, waited, time taken
    std::string text;                                // reason (unsporting, penalty failed) or goal message
    std::optional<std::int32_t> wire_type;           // field 40 as sent
    std::optional<std::uint64_t> created_timestamp_us;
    std::string id;
    std::vector<std::string> origins;  // the autoRefs that reported it; empty: the game controller
};

}  // namespace rd::referee
