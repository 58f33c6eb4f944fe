// The Referee message as the game controller puts it on the wire, built byte by byte
// from the published field numbers.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "rd/referee/referee_message.hpp"
#include "ssl_samples.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;
using namespace rd::testkit;

TEST_GROUP(RefereeWire){};

// sint64 since 2023: -3e9 us (-50 min, past int32's +-35.8 min) as zigzag 5999999999.
TEST(RefereeWire, StageTimeLeftIsSint64) {
    Wire w = ssl::referee(1, 1, 3);
    w.sint64(3, -3'000'000'000ll);
    const auto r = referee::decode_referee(w.bytes());
    CHECK(r.ok());
    CHECK(r.value().stage_time_left_us.has_value());
    CHECK(*r.value().stage_time_left_us == -3'000'000'000ll);
}

TEST(RefereeWire, CurrentActionTimeRemainingIsInt64) {
    Wire w = ssl::referee(1, 1, 3);
    w.int64(15, -3'000'000'000ll);
    const auto r = referee::decode_referee(w.bytes());
    CHECK(r.ok());
    CHECK(*r.value().current_action_time_remaining_us == -3'000'000'000ll);
    Wire big = ssl::referee(1, 1, 3);
    big.int64(15, 5'000'000'000ll);
    CHECK(*referee::decode_referee(big.bytes()).value().current_action_time_remaining_us == 5'000'000'000ll);
}

TEST(RefereeWire, UnknownCommandStillGivesTheRestOfTheMessage) {
    Wire w = ssl::referee(1, 42, 9);  // a command this build does not know
    w.boolean(10, true);
    const auto r = referee::decode_referee(w.bytes());
    CHECK(r.ok());
    LONGS_EQUAL(9, r.value().command_counter);
    CHECK(*r.value().blue_team_on_positive_half);
}

namespace {

using referee::GameEventType;
using vision::TeamColor;

Wire vec2(float x, float y) { return Wire().f32(1, x).f32(2, y); }

// The message of each event the soccer module acts on, with its own field numbers
// (ssl_gc_game_event.proto): team, robot and a location in metres.
struct EventCase {
    GameEventType type;
    std::uint32_t oneof_field;
    std::uint32_t type_number;
    Wire body;
    std::optional<std::uint8_t> robot;
    std::optional<Eigen::Vector2d> location;
};

std::vector<EventCase> event_cases() {
    const auto by = [](std::uint32_t team, std::uint32_t bot) { return Wire().varint(1, team).varint(2, bot); };
    std::vector<EventCase> c;
    c.push_back({GameEventType::BallLeftFieldTouchLine, 6, 6, by(1, 3).message(3, vec2(1.5f, 4.5f)), 3,
                 Eigen::Vector2d(1.5, 4.5)});
    c.push_back({GameEventType::BallLeftFieldGoalLine, 7, 7, by(2, 4).message(3, vec2(6.0f, -0.5f)), 4,
                 Eigen::Vector2d(6.0, -0.5)});
    c.push_back({GameEventType::Goal, 8, 8,
                 Wire().varint(1, 2).varint(2, 7).message(3, vec2(-6.0f, 0.2f)).message(4, vec2(-2.0f, 1.0f)), 7,
                 Eigen::Vector2d(-6.0, 0.2)});
    c.push_back({GameEventType::AimlessKick, 11, 11,
                 by(1, 5).message(3, vec2(-6.0f, 2.0f)).message(4, vec2(3.0f, 1.0f)), 5, Eigen::Vector2d(-6.0, 2.0)});
    c.push_back({GameEventType::KeeperHeldBall, 13, 13, Wire().varint(1, 2).message(2, vec2(5.5f, 0.1f)).f32(3, 11.f),
                 std::nullopt, Eigen::Vector2d(5.5, 0.1)});
    c.push_back({GameEventType::BotDribbledBallTooFar, 17, 17,
                 by(1, 8).message(3, vec2(0.5f, 0.5f)).message(4, vec2(1.6f, 0.5f)), 8, Eigen::Vector2d(0.5, 0.5)});
    c.push_back({GameEventType::BotKickedBallTooFast, 18, 18, by(2, 9).message(3, vec2(2.0f, -1.0f)).f32(4, 6.8f), 9,
                 Eigen::Vector2d(2.0, -1.0)});
    c.push_back({GameEventType::AttackerTooCloseToDefenseArea, 19, 19,
                 by(1, 10).message(3, vec2(4.0f, 0.3f)).f32(4, 0.1f).message(5, vec2(3.0f, 0.0f)), 10,
                 Eigen::Vector2d(4.0, 0.3)});
    c.push_back({GameEventType::BotCrashDrawn, 21, 21, Wire().varint(1, 2).varint(2, 6).message(3, vec2(-1.0f, -1.0f)),
                 2, Eigen::Vector2d(-1.0, -1.0)});
    c.push_back({GameEventType::BotCrashUnique, 22, 22,
                 Wire().varint(1, 2).varint(2, 11).varint(3, 1).message(4, vec2(0.0f, 2.0f)), 11,
                 Eigen::Vector2d(0.0, 2.0)});
    c.push_back({GameEventType::BotTooFastInStop, 28, 28, by(1, 12).message(3, vec2(-3.0f, 1.0f)).f32(4, 1.9f), 12,
                 Eigen::Vector2d(-3.0, 1.0)});
    c.push_back({GameEventType::DefenderTooCloseToKickPoint, 29, 29,
                 by(2, 13).message(3, vec2(1.0f, 1.0f)).f32(4, 0.3f), 13, Eigen::Vector2d(1.0, 1.0)});
    c.push_back({GameEventType::DefenderInDefenseArea, 31, 31, by(1, 14).message(3, vec2(-5.5f, 0.0f)).f32(4, 0.2f), 14,
                 Eigen::Vector2d(-5.5, 0.0)});
    c.push_back({GameEventType::PlacementFailed, 3, 3, Wire().varint(1, 2).f32(2, 0.4f), std::nullopt, std::nullopt});
    c.push_back({GameEventType::PlacementSucceeded, 5, 5, Wire().varint(1, 1).f32(2, 4.2f).f32(3, 0.05f), std::nullopt,
                 std::nullopt});
    // Oneof field and Type number differ:
    c.push_back({GameEventType::BoundaryCrossing, 43, 41, Wire().varint(1, 1).message(2, vec2(0.0f, 5.0f)),
                 std::nullopt, Eigen::Vector2d(0.0, 5.0)});
    c.push_back(
        {GameEventType::BotDroppedParts, 51, 47, by(2, 2).message(3, vec2(1.0f, 0.0f)), 2, Eigen::Vector2d(1.0, 0.0)});
    c.push_back({GameEventType::InvalidGoal, 44, 42, Wire().varint(1, 1).message(3, vec2(6.0f, 0.1f)), std::nullopt,
                 Eigen::Vector2d(6.0, 0.1)});
    c.push_back({GameEventType::PenaltyKickFailed, 45, 43, Wire().varint(1, 2).message(2, vec2(-4.0f, 0.0f)),
                 std::nullopt, Eigen::Vector2d(-4.0, 0.0)});
    c.push_back({GameEventType::ExcessiveBotSubstitution, 52, 48, Wire().varint(1, 1), std::nullopt, std::nullopt});
    return c;
}

Wire with_event(std::uint32_t oneof_field, std::uint32_t type_number, const Wire& body) {
    Wire e;
    e.string(50, "ev-1").varint(40, type_number).string(41, "TIGERs AutoRef").varint(49, 1'700'000'000'123'456ull);
    e.message(oneof_field, body);
    Wire w = ssl::referee(1, 1, 5);
    w.message(16, e);
    return w;
}

}  // namespace

TEST(RefereeWire, EachGameEventKindByItsOneofCase) {
    for (const EventCase& c : event_cases()) {
        const auto r = referee::decode_referee(with_event(c.oneof_field, c.type_number, c.body).bytes());
        CHECK(r.ok());
        LONGS_EQUAL(1, r.value().game_events.size());
        const referee::GameEvent& e = r.value().game_events[0];
        STRCMP_EQUAL(std::string(referee::name(c.type)).c_str(), std::string(referee::name(e.type)).c_str());
        LONGS_EQUAL(c.oneof_field, referee::oneof_field(e.type));
        LONGS_EQUAL(c.type_number, referee::type_number(e.type));
        LONGS_EQUAL(static_cast<std::int32_t>(c.type_number), *e.wire_type);
        CHECK(c.robot == e.robot);
        CHECK(c.location.has_value() == e.location_m.has_value());
        if (c.location) DOUBLES_EQUAL(0.0, (*c.location - *e.location_m).norm(), 1e-6);  // metres, as sent
        STRCMP_EQUAL("ev-1", e.id.c_str());
        LONGS_EQUAL(1, e.origins.size());
        CHECK(*e.created_timestamp_us == 1'700'000'000'123'456ull);
        if (c.type == GameEventType::BotCrashDrawn) {
            CHECK_FALSE(e.team.has_value());
            LONGS_EQUAL(6, *e.other_robot);  // bot_blue
        } else {
            CHECK(e.team.has_value());
        }
    }
}

TEST(RefereeWire, GameEventDetails) {
    const auto events = [](std::uint32_t field, std::uint32_t type, const Wire& body) {
        return referee::decode_referee(with_event(field, type, body).bytes()).value().game_events.at(0);
    };
    const auto crash = events(22, 22, Wire().varint(1, 2).varint(2, 11).varint(3, 1).f32(5, 2.5f));
    CHECK(*crash.team == TeamColor::Blue);
    LONGS_EQUAL(1, *crash.other_robot);  // the victim
    DOUBLES_EQUAL(2.5, *crash.speed_mps, 1e-6);
    const auto dribble =
        events(17, 17, Wire().varint(1, 1).varint(2, 8).message(3, vec2(0.5f, 0.5f)).message(4, vec2(1.6f, 0.5f)));
    CHECK(*dribble.team == TeamColor::Yellow);
    DOUBLES_EQUAL(1.6, dribble.end_location_m->x(), 1e-6);
    const auto goal = events(8, 8, Wire().varint(1, 2).varint(6, 1).varint(2, 7).message(4, vec2(-2.0f, 1.0f)));
    CHECK(*goal.team == TeamColor::Blue);
    CHECK(*goal.kicking_team == TeamColor::Yellow);  // an own goal
    DOUBLES_EQUAL(-2.0, goal.kick_location_m->x(), 1e-6);
    const auto failed = events(3, 3, Wire().varint(1, 2).f32(2, 0.4f));
    DOUBLES_EQUAL(0.4, *failed.distance_m, 1e-6);
    const auto held = events(13, 13, Wire().varint(1, 2).f32(3, 11.f));
    DOUBLES_EQUAL(11.0, *held.duration_s, 1e-6);
    const auto minor = events(35, 35, Wire().varint(1, 1).string(2, "kept pushing"));
    STRCMP_EQUAL("kept pushing", minor.text.c_str());
}

// Decoded by the oneof case, not the type: boundary_crossing is oneof 43 and type 41;
// type 43 would be PENALTY_KICK_FAILED.
TEST(RefereeWire, OneofCaseWinsOverTheTypeAndTypeIsTheFallback) {
    const auto wrong_type = referee::decode_referee(with_event(43, 43, Wire().varint(1, 1)).bytes());
    CHECK(wrong_type.value().game_events[0].type == GameEventType::BoundaryCrossing);
    Wire type_only = ssl::referee(1, 1, 5);
    type_only.message(16, Wire().varint(40, 41));
    CHECK(referee::decode_referee(type_only.bytes()).value().game_events[0].type == GameEventType::BoundaryCrossing);
    // Neither a known case nor a known type: counted, the rest kept.
    Wire future = ssl::referee(1, 1, 5);
    future.message(16, Wire().varint(40, 99).message(60, Wire().varint(1, 1)));
    future.message(16, Wire().message(6, Wire().varint(1, 1)));
    const auto r = referee::decode_referee(future.bytes());
    CHECK(r.ok());
    LONGS_EQUAL(1, r.value().game_events.size());
    LONGS_EQUAL(1, r.value().unknown.game_events);
    // A robot id or location that cannot be costs only that field.
    const auto bad = referee::decode_referee(
        with_event(6, 6, Wire().varint(1, 1).varint(2, 99).message(3, vec2(std::nanf(""), 1.f))).bytes());
    CHECK(bad.ok());
    CHECK_FALSE(bad.value().game_events[0].robot.has_value());
    CHECK_FALSE(bad.value().game_events[0].location_m.has_value());
    CHECK(*bad.value().game_events[0].team == TeamColor::Yellow);
}

TEST(RefereeWire, StatusMatchTypeSubstitutionAndHullColour) {
    Wire blue = ssl::team_info("Blue Team", 2);
    blue.packed(4, {30'000'000, 45'000'000});
    blue.varint(9, 3).varint(10, 1).boolean(15, false).boolean(16, true).varint(17, 4).varint(18, 8'000'000);
    blue.varint(19, 2);  // LIGHT
    Wire w;
    w.varint(1, 1'700'000'000'000'000ull).varint(2, 1).varint(4, 1).varint(5, 3).varint(6, 1);
    w.message(7, ssl::team_info("Yellow Team", 1)).message(8, blue);
    w.varint(19, 2).string(20, "Ball left the field");
    const auto r = referee::decode_referee(w.bytes());
    CHECK(r.ok());
    CHECK(r.value().match_type == referee::MatchType::EliminationPhase);
    STRCMP_EQUAL("Ball left the field", r.value().status_message.c_str());
    const referee::TeamInfo& b = r.value().blue;
    LONGS_EQUAL(2, b.yellow_card_times_us.size());
    LONGS_EQUAL(45'000'000, b.yellow_card_times_us[1]);
    LONGS_EQUAL(3, *b.foul_counter);
    LONGS_EQUAL(1, *b.ball_placement_failures);
    CHECK(b.bot_substitution_allowed);
    LONGS_EQUAL(4, *b.bot_substitutions_left);
    LONGS_EQUAL(8'000'000, *b.bot_substitution_time_left_us);
    CHECK(b.hull_color == referee::HullColor::Light);
    CHECK(r.value().yellow.hull_color == referee::HullColor::Unknown);
    // And back through our encoder.
    const auto again = referee::decode_referee(referee::encode_referee(r.value()));
    CHECK(again.value().blue.hull_color == referee::HullColor::Light);
    LONGS_EQUAL(4, *again.value().blue.bot_substitutions_left);
    CHECK(again.value().match_type == referee::MatchType::EliminationPhase);
}

TEST(RefereeWire, UnknownStageIsReportedAndTheRestUsed) {
    Wire w = ssl::referee(20, 2, 4);  // stage 20: not (yet) a stage
    w.varint(12, 50).varint(19, 7);   // next_command and match_type from the future, too
    const auto r = referee::decode_referee(w.bytes());
    CHECK(r.ok());
    CHECK(r.value().stage == referee::Stage::Unknown);
    LONGS_EQUAL(20, *r.value().unknown.stage);
    CHECK(r.value().command == referee::Command::NormalStart);
    CHECK_FALSE(r.value().next_command.has_value());
    LONGS_EQUAL(50, *r.value().unknown.next_command);
    LONGS_EQUAL(7, *r.value().unknown.match_type);
}

// Our encoder writes the 64-bit times as the game controller does: -3e9 us as sint64.
TEST(RefereeWire, EncoderWrites64BitTimes) {
    referee::RefereeMessage m;
    m.stage_time_left_us = -3'000'000'000ll;
    m.current_action_time_remaining_us = -3'000'000'000ll;
    const auto bytes = referee::encode_referee(m);
    const auto stage = Wire().sint64(3, -3'000'000'000ll).bytes();
    const auto action = Wire().int64(15, -3'000'000'000ll).bytes();
    CHECK(std::search(bytes.begin(), bytes.end(), stage.begin(), stage.end()) != bytes.end());
    CHECK(std::search(bytes.begin(), bytes.end(), action.begin(), action.end()) != bytes.end());
}
