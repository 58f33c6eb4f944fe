#include "rd/referee/referee_message.hpp"

#include <array>
#include <cmath>
#include <vector>

#include "game_event_decode.hpp"
#include "rd/proto/wire_bytes.hpp"
#include "ssl_gc_referee.pb.h"

namespace rd::referee {

namespace {

constexpr std::size_t kMaxPacketBytes = 65507;
constexpr std::size_t kMaxTeamNameBytes = 256;
constexpr std::size_t kMaxStatusBytes = 1024;
constexpr int kMaxYellowCards = 64;

Result<TeamInfo, RefereeError> convert(const proto::Referee::TeamInfo& t) {
    if (t.name().size() > kMaxTeamNameBytes) return fail(RefereeError::BadValue, "team name too long");
    if (t.goalkeeper() > vision::kMaxRobotId) {
        return fail(RefereeError::BadValue, "goalkeeper id " + std::to_string(t.goalkeeper()) + " > 15");
    }
    TeamInfo out;
    out.name = t.name();
    out.score = t.score();
    out.red_cards = t.red_cards();
    out.yellow_cards = t.yellow_cards();
    out.timeouts_left = t.timeouts();
    out.timeout_time_us = t.timeout_time();
    out.goalkeeper_id = static_cast<std::uint8_t>(t.goalkeeper());
    out.can_place_ball = (!t.has_can_place_ball() || t.can_place_ball()) && !t.ball_placement_failures_reached();
    out.bot_substitution_intent = t.bot_substitution_intent();
    if (t.has_max_allowed_bots()) out.max_allowed_bots = t.max_allowed_bots();
    if (t.yellow_card_times_size() > kMaxYellowCards) return fail(RefereeError::BadValue, "too many yellow cards");
    out.yellow_card_times_us.assign(t.yellow_card_times().begin(), t.yellow_card_times().end());
    if (t.has_foul_counter()) out.foul_counter = t.foul_counter();
    if (t.has_ball_placement_failures()) out.ball_placement_failures = t.ball_placement_failures();
    out.ball_placement_failures_reached = t.ball_placement_failures_reached();
    out.bot_substitution_allowed = t.bot_substitution_allowed();
    if (t.has_bot_substitutions_left()) out.bot_substitutions_left = t.bot_substitutions_left();
    if (t.has_bot_substitution_time_left()) out.bot_substitution_time_left_us = t.bot_substitution_time_left();
    if (t.hull_color() == 1 || t.hull_color() == 2) out.hull_color = static_cast<HullColor>(t.hull_color());
    return out;
}

// An enum number: ours when we know it, else Unknown and the number kept for reporting.
template <typename Enum>
Enum known_or(std::int32_t wire, Enum last, std::optional<std::int32_t>& unknown) {
    if (wire >= 0 && wire <= static_cast<std::int32_t>(last)) return static_cast<Enum>(wire);
    unknown = wire;
    return Enum::Unknown;
}

void fill(proto::Referee::TeamInfo& out, const TeamInfo& t) {
    out.set_name(t.name);
    out.set_score(t.score);
    out.set_red_cards(t.red_cards);
    out.set_yellow_cards(t.yellow_cards);
    out.set_timeouts(t.timeouts_left);
    out.set_timeout_time(t.timeout_time_us);
    out.set_goalkeeper(t.goalkeeper_id);
    out.set_can_place_ball(t.can_place_ball);
    if (t.bot_substitution_intent) out.set_bot_substitution_intent(true);
    if (t.max_allowed_bots) out.set_max_allowed_bots(*t.max_allowed_bots);
    for (const auto us : t.yellow_card_times_us) out.add_yellow_card_times(us);
    if (t.foul_counter) out.set_foul_counter(*t.foul_counter);
    if (t.ball_placement_failures) out.set_ball_placement_failures(*t.ball_placement_failures);
    if (t.ball_placement_failures_reached) out.set_ball_placement_failures_reached(true);
    if (t.bot_substitution_allowed) out.set_bot_substitution_allowed(true);
    if (t.bot_substitutions_left) out.set_bot_substitutions_left(*t.bot_substitutions_left);
    if (t.bot_substitution_time_left_us) out.set_bot_substitution_time_left(*t.bot_substitution_time_left_us);
    if (t.hull_color != HullColor::Unknown) out.set_hull_color(static_cast<std::int32_t>(t.hull_color));
}

}  // namespace

std::string_view name(Stage s) {
    static constexpr std::array<std::string_view, 14> names{
        "NORMAL_FIRST_HALF_PRE",  "NORMAL_FIRST_HALF",  "NORMAL_HALF_TIME",
        "NORMAL_SECOND_HALF_PRE", "NORMAL_SECOND_HALF", "EXTRA_TIME_BREAK",
        "EXTRA_FIRST_HALF_PRE",   "EXTRA_FIRST_HALF",   "EXTRA_HALF_TIME",
        "EXTRA_SECOND_HALF_PRE",  "EXTRA_SECOND_HALF",  "PENALTY_SHOOTOUT_BREAK",
        "PENALTY_SHOOTOUT",       "POST_GAME"};
    const auto i = static_cast<std::size_t>(s);
    return i < names.size() ? names[i] : "UNKNOWN";
}

std::string_view name(Command c) {
    static constexpr std::array<std::string_view, 18> names{"HALT",
                                                            "STOP",
                                                            "NORMAL_START",
                                                            "FORCE_START",
                                                            "PREPARE_KICKOFF_YELLOW",
                                                            "PREPARE_KICKOFF_BLUE",
                                                            "PREPARE_PENALTY_YELLOW",
                                                            "PREPARE_PENALTY_BLUE",
                                                            "DIRECT_FREE_YELLOW",
                                                            "DIRECT_FREE_BLUE",
                                                            "INDIRECT_FREE_YELLOW",
                                                            "INDIRECT_FREE_BLUE",
                                                            "TIMEOUT_YELLOW",
                                                            "TIMEOUT_BLUE",
                                                            "GOAL_YELLOW",
                                                            "GOAL_BLUE",
                                                            "BALL_PLACEMENT_YELLOW",
                                                            "BALL_PLACEMENT_BLUE"};
    const auto i = static_cast<std::size_t>(c);
    return i < names.size() ? names[i] : "UNKNOWN";
}

std::string_view name(MatchType m) {
    static constexpr std::array<std::string_view, 4> names{"UNKNOWN_MATCH", "GROUP_PHASE", "ELIMINATION_PHASE",
                                                           "FRIENDLY"};
    const auto i = static_cast<std::size_t>(m);
    return i < names.size() ? names[i] : "UNKNOWN_MATCH";
}

std::string_view name(HullColor h) {
    static constexpr std::array<std::string_view, 3> names{"UNKNOWN", "DARK", "LIGHT"};
    const auto i = static_cast<std::size_t>(h);
    return i < names.size() ? names[i] : "UNKNOWN";
}

std::string_view name(RefereeError e) {
    switch (e) {
        case RefereeError::TooLarge: return "too-large";
        case RefereeError::NotProtobuf: return "not-protobuf";
        case RefereeError::BadValue: return "bad-value";
    }
    return "unknown";
}

Result<RefereeMessage, RefereeError> decode_referee(std::span<const std::uint8_t> bytes) {
    if (bytes.size() > kMaxPacketBytes) return fail(RefereeError::TooLarge, "packet larger than a UDP datagram");
    proto::Referee r;
    if (!r.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size())) || !r.IsInitialized()) {
        return fail(RefereeError::NotProtobuf, "not a complete Referee message");
    }
    RefereeMessage m;
    m.packet_timestamp_us = r.packet_timestamp();
    m.stage = known_or(r.stage(), Stage::PostGame, m.unknown.stage);
    if (r.has_stage_time_left()) m.stage_time_left_us = r.stage_time_left();
    m.command = known_or(r.command(), Command::BallPlacementBlue, m.unknown.command);
    m.command_counter = r.command_counter();
    m.command_timestamp_us = r.command_timestamp();
    auto yellow = convert(r.yellow());
    if (!yellow) return fail(yellow.error(), "yellow: " + yellow.message());
    auto blue = convert(r.blue());
    if (!blue) return fail(blue.error(), "blue: " + blue.message());
    m.yellow = std::move(yellow.value());
    m.blue = std::move(blue.value());
    if (r.has_designated_position()) {
        const auto& p = r.designated_position();
        const Eigen::Vector2d pos_m = Eigen::Vector2d(p.x(), p.y()) * 1e-3;
        if (!pos_m.allFinite() || pos_m.cwiseAbs().maxCoeff() > vision::kMaxAbsCoordinate_m) {
            return fail(RefereeError::BadValue, "designated_position not finite or off the field");
        }
        m.designated_position_m = pos_m;
    }
    if (r.has_blue_team_on_positive_half()) m.blue_team_on_positive_half = r.blue_team_on_positive_half();
    if (r.has_next_command()) {
        const Command next = known_or(r.next_command(), Command::BallPlacementBlue, m.unknown.next_command);
        if (next != Command::Unknown) m.next_command = next;
    }
    if (r.has_current_action_time_remaining()) m.current_action_time_remaining_us = r.current_action_time_remaining();
    if (r.source_identifier().size() > kMaxTeamNameBytes) return fail(RefereeError::BadValue, "source id too long");
    m.source_identifier = r.source_identifier();
    if (r.has_match_type()) {
        const MatchType t = known_or(r.match_type(), MatchType::Friendly, m.unknown.match_type);
        m.match_type = t;
    }
    m.status_message = r.status_message().substr(0, kMaxStatusBytes);
    for (const auto& e : r.game_events()) {
        if (m.game_events.size() == kMaxGameEvents) break;
        if (auto event = detail::decode_game_event(e)) {
            m.game_events.push_back(std::move(*event));
        } else {
            ++m.unknown.game_events;
        }
    }
    return m;
}

std::vector<std::uint8_t> encode_referee(const RefereeMessage& m) {
    proto::Referee r;
    r.set_packet_timestamp(m.packet_timestamp_us);
    r.set_stage(m.unknown.stage.value_or(static_cast<std::int32_t>(m.stage)));
    if (m.stage_time_left_us) r.set_stage_time_left(*m.stage_time_left_us);
    r.set_command(m.unknown.command.value_or(static_cast<std::int32_t>(m.command)));
    r.set_command_counter(m.command_counter);
    r.set_command_timestamp(m.command_timestamp_us);
    fill(*r.mutable_yellow(), m.yellow);
    fill(*r.mutable_blue(), m.blue);
    if (m.designated_position_m) {
        r.mutable_designated_position()->set_x(static_cast<float>(m.designated_position_m->x() * 1e3));
        r.mutable_designated_position()->set_y(static_cast<float>(m.designated_position_m->y() * 1e3));
    }
    if (m.blue_team_on_positive_half) r.set_blue_team_on_positive_half(*m.blue_team_on_positive_half);
    if (m.next_command) r.set_next_command(static_cast<std::int32_t>(*m.next_command));
    if (m.current_action_time_remaining_us) r.set_current_action_time_remaining(*m.current_action_time_remaining_us);
    if (!m.source_identifier.empty()) r.set_source_identifier(m.source_identifier);
    if (m.match_type != MatchType::Unknown) r.set_match_type(static_cast<std::int32_t>(m.match_type));
    if (!m.status_message.empty()) r.set_status_message(m.status_message);
    for (const GameEvent& e : m.game_events) detail::encode_game_event(e, *r.add_game_events());
    return proto::bytes_of(r);
}

}  // namespace rd::referee
