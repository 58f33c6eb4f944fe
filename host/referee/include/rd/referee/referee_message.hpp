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

#include "rd/result.hpp"
#include "rd/vision/types.hpp"

namespace rd::referee {

// Values are the wire's enum numbers.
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
};

[[nodiscard]] std::string_view name(Stage s);
[[nodiscard]] std::string_view name(Command c);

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

    [[nodiscard]] const TeamInfo& team(vision::TeamColor c) const {
        return c == vision::TeamColor::Yellow ? yellow : blue;
    }
};

enum class RefereeError : std::uint8_t { TooLarge, NotProtobuf, BadValue };
[[nodiscard]] std::string_view name(RefereeError e);

[[nodiscard]] Result<RefereeMessage, RefereeError> decode_referee(std::span<const std::uint8_t> bytes);
// The inverse, for tests, the simulator and recorded-log tools.
[[nodiscard]] std::vector<std::uint8_t> encode_referee(const RefereeMessage& message);

}  // namespace rd::referee
