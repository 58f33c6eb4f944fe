// The Referee message: round trip, conversion, refusals; and the game-state machine
// the soccer module plays by.
#include <algorithm>
#include <vector>

#include "rd/referee/game_state.hpp"
#include "rd/referee/referee_message.hpp"
#include "ssl_gc_referee.pb.h"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;
using namespace rd::referee;
using vision::TeamColor;

namespace {

RefereeMessage message(Command c, std::uint32_t counter) {
    RefereeMessage m;
    m.packet_timestamp_us = 1'700'000'000'000'000ull;
    m.stage = Stage::NormalFirstHalf;
    m.command = c;
    m.command_counter = counter;
    m.command_timestamp_us = 1'699'999'999'000'000ull;
    m.yellow.name = "RoboDragons";
    m.yellow.goalkeeper_id = 1;
    m.blue.name = "Opponent";
    m.blue.goalkeeper_id = 12;
    return m;
}

const Eigen::Vector2d kBall{0.0, 0.0};

}  // namespace

TEST_GROUP(RefereeMessage){};

TEST(RefereeMessage, RoundTrip) {
    RefereeMessage m = message(Command::BallPlacementBlue, 42);
    m.stage_time_left_us = -5'000'000;
    m.designated_position_m = Eigen::Vector2d(1.25, -0.5);
    m.blue_team_on_positive_half = true;
    m.next_command = Command::DirectFreeBlue;
    m.current_action_time_remaining_us = 30'000'000;
    m.yellow.score = 3;
    m.blue.yellow_cards = 1;
    m.blue.max_allowed_bots = 10;
    m.blue.can_place_ball = false;
    const auto bytes = encode_referee(m);
    proto::Referee wire;
    CHECK(wire.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())));
    DOUBLES_EQUAL(1250.0, wire.designated_position().x(), 1e-3);  // mm on the wire
    LONGS_EQUAL(17, wire.command());
    const auto r = decode_referee(bytes);
    CHECK(r.ok());
    const RefereeMessage& d = r.value();
    CHECK(d.command == Command::BallPlacementBlue);
    LONGS_EQUAL(42, d.command_counter);
    CHECK(d.stage == Stage::NormalFirstHalf);
    CHECK(d.packet_timestamp_us == m.packet_timestamp_us);
    CHECK(*d.stage_time_left_us == -5'000'000);
    DOUBLES_EQUAL(1.25, d.designated_position_m->x(), 1e-6);
    DOUBLES_EQUAL(-0.5, d.designated_position_m->y(), 1e-6);
    CHECK(*d.blue_team_on_positive_half);
    CHECK(*d.next_command == Command::DirectFreeBlue);
    CHECK(*d.current_action_time_remaining_us == 30'000'000);
    STRCMP_EQUAL("RoboDragons", d.yellow.name.c_str());
    LONGS_EQUAL(3, d.yellow.score);
    LONGS_EQUAL(12, d.blue.goalkeeper_id);
    LONGS_EQUAL(1, d.blue.yellow_cards);
    LONGS_EQUAL(10, *d.blue.max_allowed_bots);
    CHECK_FALSE(d.blue.can_place_ball);
    CHECK(d.yellow.can_place_ball);
}

// Bytes as the game controller puts them on the wire (its .proto: int32 field 15, a
// negative value as a 10-byte varint; string field 18; TeamInfo bools 14 and 15).
TEST(RefereeMessage, ReadsTheGameControllersNewerAndSignedFields) {
    auto bytes = encode_referee(message(Command::DirectFreeYellow, 7));
    const std::vector<std::uint8_t> overrun{0x78, 0x80, 0x80, 0xFC, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x01};  // -2^16
    bytes.insert(bytes.end(), overrun.begin(), overrun.end());
    const std::vector<std::uint8_t> source{0x92, 0x01, 0x03, 'g', 'c', '1'};  // field 18, length 3
    bytes.insert(bytes.end(), source.begin(), source.end());
    // blue (field 8) again: merged into the first, adding ball_placement_failures_reached = true
    const std::vector<std::uint8_t> blue_more{0x42, 0x02, 0x78, 0x01};
    bytes.insert(bytes.end(), blue_more.begin(), blue_more.end());
    const auto r = decode_referee(bytes);
    CHECK(r.ok());
    CHECK(*r.value().current_action_time_remaining_us == -65536);
    STRCMP_EQUAL("gc1", r.value().source_identifier.c_str());
    CHECK_FALSE(r.value().blue.can_place_ball);  // failures reached: it may not place the ball
    CHECK(r.value().yellow.can_place_ball);
    // And our encoder writes the same varint for the same value.
    RefereeMessage m = message(Command::DirectFreeYellow, 7);
    m.current_action_time_remaining_us = -65536;
    const auto ours = encode_referee(m);
    CHECK(std::search(ours.begin(), ours.end(), overrun.begin(), overrun.end()) != ours.end());
}

TEST(RefereeMessage, RefusesGarbageMissingFieldsAndBadValues) {
    const std::vector<std::uint8_t> garbage{0x08, 0xff};
    CHECK(decode_referee(garbage).error() == RefereeError::NotProtobuf);
    proto::Referee partial;
    partial.set_packet_timestamp(1);
    const auto s = partial.SerializePartialAsString();
    CHECK(decode_referee(std::span(reinterpret_cast<const std::uint8_t*>(s.data()), s.size())).error() ==
          RefereeError::NotProtobuf);
    RefereeMessage m = message(Command::Stop, 1);
    m.blue.goalkeeper_id = 15;
    auto bytes = encode_referee(m);
    proto::Referee wire;
    CHECK(wire.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())));
    wire.mutable_blue()->set_goalkeeper(16);
    const auto bad = wire.SerializeAsString();
    const auto r = decode_referee(std::span(reinterpret_cast<const std::uint8_t*>(bad.data()), bad.size()));
    CHECK(r.error() == RefereeError::BadValue);
    STRCMP_CONTAINS("goalkeeper", r.message().c_str());
}

// A command number newer than this build: the message is used (the last value on the
// wire wins, as for any proto2 field), its command is Unknown with the number kept,
// and the game state keeps the distance rules of STOP until a known command comes.
TEST(RefereeMessage, UnknownCommandIsReportedAndTheRestOfTheMessageUsed) {
    auto bytes = encode_referee(message(Command::ForceStart, 2));
    const std::vector<std::uint8_t> command_99{0x20, 0x63};  // field 4, varint 99
    bytes.insert(bytes.end(), command_99.begin(), command_99.end());
    const auto r = decode_referee(bytes);
    CHECK(r.ok());
    CHECK(r.value().command == Command::Unknown);
    LONGS_EQUAL(99, *r.value().unknown.command);
    CHECK(r.value().unknown.any());
    LONGS_EQUAL(2, r.value().command_counter);
    STRCMP_EQUAL("RoboDragons", r.value().yellow.name.c_str());
    const GameState running = on_referee({}, message(Command::ForceStart, 1), kBall);
    const GameState s = on_referee(running, r.value(), kBall);
    CHECK(s.phase == Phase::Stop);
    // Our encoder writes the number it was given back.
    const auto again = decode_referee(encode_referee(r.value()));
    LONGS_EQUAL(99, *again.value().unknown.command);
    // A message without any command is still incomplete.
    proto::Referee wire;
    CHECK(wire.ParseFromArray(bytes.data(), static_cast<int>(bytes.size())));
    wire.clear_command();
    const std::string missing = wire.SerializePartialAsString();
    CHECK(decode_referee(std::span(reinterpret_cast<const std::uint8_t*>(missing.data()), missing.size())).error() ==
          RefereeError::NotProtobuf);
}

TEST(RefereeMessage, Names) {
    STRCMP_EQUAL("BALL_PLACEMENT_BLUE", std::string(name(Command::BallPlacementBlue)).c_str());
    STRCMP_EQUAL("POST_GAME", std::string(name(Stage::PostGame)).c_str());
}

TEST_GROUP(GameState){};

TEST(GameState, KickoffWaitsForNormalStartThenForTheBall) {
    GameState s;
    s = on_referee(s, message(Command::Stop, 1), kBall);
    CHECK(s.phase == Phase::Stop);
    s = on_referee(s, message(Command::PrepareKickoffBlue, 2), kBall);
    CHECK(s.phase == Phase::PrepareKickoff);
    CHECK(s.is_for(TeamColor::Blue));
    // The same command repeated in every packet changes nothing.
    const GameState repeated = on_referee(s, message(Command::PrepareKickoffBlue, 2), kBall);
    CHECK(repeated == s);
    s = on_referee(s, message(Command::NormalStart, 3), kBall);
    CHECK(s.phase == Phase::Kickoff);
    CHECK(s.is_for(TeamColor::Blue));
    s = on_ball(s, Eigen::Vector2d(0.03, 0.0));  // nudged, not in play
    CHECK(s.phase == Phase::Kickoff);
    s = on_ball(s, Eigen::Vector2d(0.06, 0.0));
    CHECK(s.phase == Phase::Running);
    CHECK_FALSE(s.team.has_value());
}

TEST(GameState, PenaltyAfterNormalStart) {
    GameState s = on_referee({}, message(Command::PreparePenaltyYellow, 1), kBall);
    CHECK(s.phase == Phase::PreparePenalty);
    s = on_referee(s, message(Command::NormalStart, 2), kBall);
    CHECK(s.phase == Phase::Penalty);
    CHECK(s.is_for(TeamColor::Yellow));
}

TEST(GameState, FreeKicksDirectAndIndirect) {
    GameState s = on_referee({}, message(Command::IndirectFreeYellow, 1), kBall);
    CHECK(s.phase == Phase::FreeKick);
    CHECK(s.indirect);
    CHECK(s.is_for(TeamColor::Yellow));
    s = on_referee(s, message(Command::DirectFreeBlue, 2), kBall);
    CHECK_FALSE(s.indirect);
    CHECK(s.is_for(TeamColor::Blue));
    s = on_ball(s, Eigen::Vector2d(0.0, -0.1));
    CHECK(s.phase == Phase::Running);
}

TEST(GameState, UnseenBallIsMeasuredFromWhereItAppears) {
    GameState s = on_referee({}, message(Command::DirectFreeBlue, 1), std::nullopt);
    s = on_ball(s, std::nullopt);
    CHECK(s.phase == Phase::FreeKick);
    s = on_ball(s, Eigen::Vector2d(2.0, 2.0));
    CHECK(s.phase == Phase::FreeKick);
    s = on_ball(s, Eigen::Vector2d(2.0, 2.1));
    CHECK(s.phase == Phase::Running);
}

TEST(GameState, NormalStartWithoutPrepareIsRunningAndForceStartToo) {
    CHECK(on_referee({}, message(Command::NormalStart, 1), kBall).phase == Phase::Running);
    CHECK(on_referee({}, message(Command::ForceStart, 1), kBall).phase == Phase::Running);
}

TEST(GameState, HaltTimeoutPlacementAndGoal) {
    CHECK(on_referee({}, message(Command::Halt, 1), kBall).phase == Phase::Halt);
    const GameState t = on_referee({}, message(Command::TimeoutYellow, 1), kBall);
    CHECK(t.phase == Phase::Timeout);
    CHECK(t.is_for(TeamColor::Yellow));
    const GameState p = on_referee({}, message(Command::BallPlacementBlue, 1), kBall);
    CHECK(p.phase == Phase::BallPlacement);
    CHECK(p.is_for(TeamColor::Blue));
    // The ball moving during placement does not start the game.
    CHECK(on_ball(p, Eigen::Vector2d(1.0, 1.0)).phase == Phase::BallPlacement);
    CHECK(on_referee({}, message(Command::GoalBlue, 1), kBall).phase == Phase::Stop);
}

TEST(GameState, NewCounterWithTheSameCommandIsApplied) {
    GameState s = on_referee({}, message(Command::DirectFreeBlue, 1), kBall);
    s = on_ball(s, Eigen::Vector2d(1.0, 0.0));
    CHECK(s.phase == Phase::Running);
    s = on_referee(s, message(Command::DirectFreeBlue, 2), Eigen::Vector2d(1.0, 0.0));
    CHECK(s.phase == Phase::FreeKick);
}
