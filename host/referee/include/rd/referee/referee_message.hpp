#pragma once
// The game controller's Referee message after conversion at the boundary (metres,
// microsecond timestamps kept as integers), and its decoder.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rd/referee/game_event.hpp"
#include "rd/result.hpp"
#include "rd/vision/types.hpp"

namespace rd::referee {

// Values are the wire's enum numbers; Unknown stands for a number this build does not
// know (a newer game controller), which the message reports in `unknown`.
enum class Stage : std::uint8_t {
    NormalFirstHalfPre = 0,
    NormalFirstHalf,
    NormalHalfTime,
    NormalSecondHalfPre,
    NormalSecondHalf,
    ExtraTimeBreak,
    ExtraFirstHalfPre,
    ExtraFirstHalf,
    ExtraHalfTime,
    ExtraSecondHalfPre,
    ExtraSecondHalf,
    PenaltyShootoutBreak,
    PenaltyShootout,
    PostGame,
    Unknown = 255,
};

enum class Command : std::uint8_t {
    Halt = 0,
    Stop,
    NormalStart,
    ForceStart,
    PrepareKickoffYellow,
    PrepareKickoffBlue,
    PreparePenaltyYellow,
    PreparePenaltyBlue,
    DirectFreeYellow,
    DirectFreeBlue,
    IndirectFreeYellow,
    IndirectFreeBlue,
    TimeoutYellow,
    TimeoutBlue,
    GoalYellow,
    GoalBlue,
    BallPlacementYellow,
    BallPlacementBlue,
    Unknown = 255,
};

enum class MatchType : std::uint8_t { Unknown = 0, GroupPhase, EliminationPhase, Friendly };
enum class HullColor : std::uint8_t { Unknown = 0, Dark, Light };

[[nodiscard]] std::string_view name(Stage s);
[[nodiscard]] std::string_view name(Command c);
[[nodiscard]] std::string_view name(MatchType m);
[[nodiscard]] std::string_view name(HullColor h);

struct TeamInfo {
    std::string name;
    std::uint32_t score = 0;
    std::uint32_t red_cards = 0;
    std::uint32_t yellow_cards = 0;
    std::uint32_t timeouts_left = 0;
    std::uint32_t timeout_time_us = 0;
    std::uint8_t goalkeeper_id = 0;
    bool can_place_ball = true;  // false also once the team reached its ball placement failures
    bool bot_substitution_intent = false;
    std::optional<std::uint32_t> max_allowed_bots;
    std::vector<std::uint32_t> yellow_card_times_us;  // time left on each active yellow card
    std::optional<std::uint32_t> foul_counter;
    std::optional<std::uint32_t> ball_placement_failures;
    bool ball_placement_failures_reached = false;
    bool bot_substitution_allowed = false;  // may substitute robots now
    std::optional<std::uint32_t> bot_substitutions_left;
    std::optional<std::uint32_t> bot_substitution_time_left_us;
    HullColor hull_color = HullColor::Unknown;
};

// Enum numbers this build does not know, as sent.
struct UnknownValues {
    std::optional<std::int32_t> stage;
    std::optional<std::int32_t> command;
    std::optional<std::int32_t> next_command;
    std::optional<std::int32_t> match_type;
    std::uint32_t game_events = 0;  // events with neither a known oneof case nor a known type
    [[nodiscard]] bool any() const { return stage || command || next_command || match_type || game_events != 0; }
};

struct RefereeMessage {
    std::uint64_t packet_timestamp_us = 0;
    Stage stage = Stage::NormalFirstHalfPre;
    std::optional<std::int64_t> stage_time_left_us;
    Command command = Command::Halt;
    std::uint32_t command_counter = 0;
    std::uint64_t command_timestamp_us = 0;
    TeamInfo yellow;
    TeamInfo blue;
    std::optional<Eigen::Vector2d> designated_position_m;  // vision frame
    std::optional<bool> blue_team_on_positive_half;
    std::optional<Command> next_command;
    std::optional<std::int64_t> current_action_time_remaining_us;  // negative once the action overran
    std::string source_identifier;                                 // of the game controller that sent it ("" if none)
    MatchType match_type = MatchType::Unknown;
    std::vector<GameEvent> game_events;  // since the game last ran; cleared when it continues
    std::string status_message;          // for the spectators: e.g. why play stopped
    UnknownValues unknown;

    [[nodiscard]] const TeamInfo& team(vision::TeamColor c) const {
        return c == vision::TeamColor::Yellow ? yellow : blue;
    }
};

inline constexpr std::size_t kMaxGameEvents = 64;  // more in one message are dropped

enum class RefereeError : std::uint8_t { TooLarge, NotProtobuf, BadValue };
[[nodiscard]] std::string_view name(RefereeError e);

[[nodiscard]] Result<RefereeMessage, RefereeError> decode_referee(std::span<const std::uint8_t> bytes);
// The inverse, for tests, the simulator and recorded-log tools.
[[nodiscard]] std::vector<std::uint8_t> encode_referee(const RefereeMessage& message);

}  // namespace rd::referee
