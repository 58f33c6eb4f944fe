// World snapshots: the team-relative frame, which half is ours, referee fields, our
// robots' telemetry, the lock-free store, and the digest replays are compared by.
#include <cmath>
#include <memory>
#include <numbers>

#include "rd/codec/robot_faults.hpp"
#include "rd/world/build_snapshot.hpp"
#include "rd/world/digest.hpp"
#include "rd/world/team_frame.hpp"
#include "rd/world/world_store.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;
using vision::TeamColor;

namespace {

tracker::Estimates estimates() {
    tracker::Estimates e;
    e.t_s = 5.0;
    e.ball = tracker::BallEstimate{{1.0, 2.0}, {0.5, -0.5}, 4.9};
    e.team(TeamColor::Yellow)[2] = tracker::RobotEstimate{{-3.0, 1.0}, 0.5, {1.0, 0.0}, 0.1, 5.0};
    e.team(TeamColor::Yellow)[0] = tracker::RobotEstimate{{-4.0, 0.0}, 0.0, {0.0, 0.0}, 0.0, 5.0};
    e.team(TeamColor::Blue)[7] = tracker::RobotEstimate{{3.0, -1.0}, -2.5, {0.0, 1.0}, 0.0, 5.0};
    return e;
}

referee::RefereeMessage referee_message(bool blue_positive) {
    referee::RefereeMessage m;
    m.command = referee::Command::DirectFreeYellow;
    m.command_counter = 4;
    m.blue_team_on_positive_half = blue_positive;
    m.designated_position_m = Eigen::Vector2d(2.0, -1.0);
    m.yellow.goalkeeper_id = 0;
    m.blue.goalkeeper_id = 9;
    return m;
}

}  // namespace

TEST_GROUP(TeamFrame){};

TEST(TeamFrame, FlipRotatesByPi) {
    const world::TeamFrame f{true};
    DOUBLES_EQUAL(-1.0, f.point({1.0, 2.0}).x(), 0.0);
    DOUBLES_EQUAL(-2.0, f.point({1.0, 2.0}).y(), 0.0);
    DOUBLES_EQUAL(-0.5, f.vector({0.5, 0.0}).x(), 0.0);
    DOUBLES_EQUAL(0.5 - std::numbers::pi, f.angle(0.5), 1e-12);
    DOUBLES_EQUAL(0.5, f.angle(f.angle(0.5)), 1e-12);  // its own inverse
    const world::TeamFrame same{false};
    DOUBLES_EQUAL(1.0, same.point({1.0, 2.0}).x(), 0.0);
}

TEST_GROUP(BuildSnapshot){};

TEST(BuildSnapshot, YellowDefendingPlusXIsFlipped) {
    const auto e = estimates();
    const auto msg = referee_message(false);  // blue on -x, so yellow (us) on +x
    world::SnapshotInputs in;
    in.sequence = 17;
    in.receive_ns = 123;
    in.t_capture_s = 4.98;
    in.estimates = &e;
    in.referee = &msg;
    in.game = referee::on_referee({}, msg, Eigen::Vector2d(1.0, 2.0));
    in.our_color = TeamColor::Yellow;
    const world::Snapshot s = world::build_snapshot(in);
    CHECK(s.flipped);
    LONGS_EQUAL(17, s.sequence);
    DOUBLES_EQUAL(5.0, s.t_s, 0.0);
    DOUBLES_EQUAL(-1.0, s.ball->pos_m.x(), 0.0);
    DOUBLES_EQUAL(0.5, s.ball->vel_mps.y(), 0.0);
    LONGS_EQUAL(2, s.ours.size());
    LONGS_EQUAL(0, s.ours[0].id);  // sorted by id
    LONGS_EQUAL(2, s.ours[1].id);
    DOUBLES_EQUAL(3.0, s.ours[1].pos_m.x(), 0.0);
    DOUBLES_EQUAL(0.5 - std::numbers::pi, s.ours[1].theta_rad, 1e-12);
    LONGS_EQUAL(1, s.theirs.size());
    LONGS_EQUAL(7, s.theirs[0].id);
    DOUBLES_EQUAL(-3.0, s.theirs[0].pos_m.x(), 0.0);
    DOUBLES_EQUAL(-2.0, s.referee.designated_position_m->x(), 0.0);
    CHECK(s.referee.game.phase == referee::Phase::FreeKick);
    CHECK(s.referee.ours);
    LONGS_EQUAL(0, s.referee.our_goalkeeper_id);
    LONGS_EQUAL(9, s.referee.their_goalkeeper_id);
    // No vision-frame positions left inside the snapshot: the referee's are flipped too.
    DOUBLES_EQUAL(-2.0, s.referee.last_message->designated_position_m->x(), 0.0);
    DOUBLES_EQUAL(1.0, s.referee.last_message->designated_position_m->y(), 0.0);
    DOUBLES_EQUAL(-1.0, s.referee.game.ball_at_kick_m->x(), 0.0);
    DOUBLES_EQUAL(-2.0, s.referee.game.ball_at_kick_m->y(), 0.0);
    CHECK(in.game.ball_at_kick_m->x() == 1.0);  // the input is left alone
}

// A chip in flight: its height as it is, its landing point turned with the frame, the
// landing time kept; rolling again, neither.
TEST(BuildSnapshot, ChipHeightAndLandingPointInTheTeamFrame) {
    auto e = estimates();
    e.ball->in_flight = true;
    e.ball->height_m = 0.35;
    e.ball->landing_m = Eigen::Vector2d(2.5, 1.5);
    e.ball->landing_s = 5.4;
    const auto msg = referee_message(false);  // yellow (us) on +x: flipped
    world::SnapshotInputs in;
    in.estimates = &e;
    in.referee = &msg;
    in.our_color = TeamColor::Yellow;
    const world::Snapshot s = world::build_snapshot(in);
    CHECK(s.flipped);
    DOUBLES_EQUAL(0.35, s.ball->height_m, 0.0);
    DOUBLES_EQUAL(-2.5, s.ball->landing_m->x(), 0.0);
    DOUBLES_EQUAL(-1.5, s.ball->landing_m->y(), 0.0);
    DOUBLES_EQUAL(5.4, *s.ball->landing_s, 0.0);
    DOUBLES_EQUAL(-1.0, s.ball->pos_m.x(), 0.0);  // its floor point, turned alike
    in.our_color = TeamColor::Blue;               // blue on -x: not flipped
    const world::Snapshot same = world::build_snapshot(in);
    DOUBLES_EQUAL(2.5, same.ball->landing_m->x(), 0.0);
    DOUBLES_EQUAL(1.5, same.ball->landing_m->y(), 0.0);
    e.ball->in_flight = false;  // down again (the tracker may leave the old values)
    const world::Snapshot down = world::build_snapshot(in);
    DOUBLES_EQUAL(0.0, down.ball->height_m, 0.0);
    CHECK_FALSE(down.ball->landing_m.has_value());
    CHECK_FALSE(down.ball->landing_s.has_value());
}

TEST(BuildSnapshot, RefereeEventsAndFieldMarkingsComeInTheTeamFrame) {
    auto msg = referee_message(false);  // yellow (us) defends +x: flipped
    referee::GameEvent e;
    e.type = referee::GameEventType::BotTooFastInStop;
    e.location_m = Eigen::Vector2d(1.0, -2.0);
    e.ball_location_m = Eigen::Vector2d(3.0, 0.5);
    msg.game_events = {e};
    vision::FieldMarkings m;
    m.lines.push_back({"LeftGoalLine", vision::FieldShape::LeftGoalLine, {-4.5, -3.0}, {-4.5, 3.0}, 0.01});
    m.lines.push_back({"TopTouchLine", vision::FieldShape::TopTouchLine, {-4.5, 3.0}, {4.5, 3.0}, 0.01});
    m.arcs.push_back(
        {"CenterCircle", vision::FieldShape::CenterCircle, {0.25, 0.0}, 0.5, 0.0, 2 * std::numbers::pi, 0.01});
    world::SnapshotInputs in;
    in.referee = &msg;
    in.field.markings = std::make_shared<const vision::FieldMarkings>(m);
    const world::Snapshot s = world::build_snapshot(in);
    CHECK(s.flipped);
    const auto& ev = s.referee.last_message->game_events.at(0);
    DOUBLES_EQUAL(-1.0, ev.location_m->x(), 0.0);
    DOUBLES_EQUAL(2.0, ev.location_m->y(), 0.0);
    DOUBLES_EQUAL(-3.0, ev.ball_location_m->x(), 0.0);
    CHECK_FALSE(ev.kick_location_m.has_value());
    DOUBLES_EQUAL(-1.0, s.referee.game_events.at(0).location_m->x(), 0.0);  // the typed copy agrees
    const auto& lines = s.field.markings->lines;
    CHECK(lines[0].shape == vision::FieldShape::RightGoalLine);  // the vision's left is our +x
    DOUBLES_EQUAL(4.5, lines[0].p1_m.x(), 0.0);
    STRCMP_EQUAL("LeftGoalLine", lines[0].name.c_str());  // named as the vision sent it
    CHECK(lines[1].shape == vision::FieldShape::BottomTouchLine);
    DOUBLES_EQUAL(-3.0, lines[1].p1_m.y(), 0.0);
    const auto& arc = s.field.markings->arcs[0];
    DOUBLES_EQUAL(-0.25, arc.center_m.x(), 0.0);
    DOUBLES_EQUAL(2 * std::numbers::pi, arc.a2_rad - arc.a1_rad, 1e-12);  // still a full circle
    DOUBLES_EQUAL(-4.5, m.lines[0].p1_m.x(), 0.0);                        // the input is left alone
    // Not flipped: the vision's markings, shared as they are.
    world::SnapshotInputs same = in;
    same.referee = nullptr;
    CHECK(world::build_snapshot(same).field.markings == in.field.markings);
}

TEST(BuildSnapshot, TelemetryOfOurRobotsWithItsAge) {
    std::array<std::optional<world::TelemetryReport>, 16> reports;
    codec::Telemetry t;
    t.robot_id = 4;
    t.sequence = 77;
    t.battery_V = 15.5f;
    t.capacitor_V = 180.0f;
    t.ir_pairs_blocked = 0b101;
    t.ball_detected = true;
    t.kicker_state = codec::KickerState::Ready;
    t.wheel_speed_radps = {1.0f, -2.0f, 3.0f, -4.0f};
    t.faults = codec::fault_bit(codec::RobotFault::BatteryLow);
    t.last_command_sequence = 300;
    t.link_quality = 0.95f;
    reports[4] = world::TelemetryReport{1'000'000'000, t};
    reports[1] = world::TelemetryReport{1'200'000'000, codec::Telemetry{}};
    world::SnapshotInputs in;
    in.receive_ns = 1'250'000'000;
    in.telemetry = reports;
    const world::Snapshot s = world::build_snapshot(in);
    LONGS_EQUAL(2, s.telemetry.size());
    LONGS_EQUAL(1, s.telemetry[0].id);  // sorted by id
    const world::RobotTelemetry& r = s.telemetry[1];
    LONGS_EQUAL(4, r.id);
    CHECK(r.source == world::TelemetrySource::Robot);
    LONGS_EQUAL(77, *r.sequence);
    DOUBLES_EQUAL(15.5, *r.battery_V, 1e-6);
    DOUBLES_EQUAL(180.0, *r.capacitor_V, 1e-6);
    LONGS_EQUAL(0b101, *r.ir_pairs_blocked);
    CHECK(*r.ball_sensed);
    CHECK(*r.kicker_state == codec::KickerState::Ready);
    DOUBLES_EQUAL(-4.0, (*r.wheel_speed_radps)[3], 1e-6);
    LONGS_EQUAL(codec::fault_bit(codec::RobotFault::BatteryLow), *r.faults);
    LONGS_EQUAL(300, *r.last_command_sequence);
    DOUBLES_EQUAL(0.95, *r.link_quality, 1e-6);
    CHECK_FALSE(r.last_kick.has_value());
    DOUBLES_EQUAL(0.25, r.age_s, 1e-12);
    DOUBLES_EQUAL(0.05, s.telemetry[0].age_s, 1e-12);
}

TEST(BuildSnapshot, BlueDefendingMinusXIsNotFlipped) {
    const auto e = estimates();
    const auto msg = referee_message(false);
    world::SnapshotInputs in;
    in.estimates = &e;
    in.referee = &msg;
    in.our_color = TeamColor::Blue;
    in.our_goal_on_positive_x = true;  // overridden by the referee
    const world::Snapshot s = world::build_snapshot(in);
    CHECK_FALSE(s.flipped);
    LONGS_EQUAL(1, s.ours.size());
    DOUBLES_EQUAL(3.0, s.ours[0].pos_m.x(), 0.0);
    CHECK_FALSE(s.referee.ours);
    LONGS_EQUAL(9, s.referee.our_goalkeeper_id);
}

TEST(BuildSnapshot, WithoutRefereeTheConfiguredSideHolds) {
    const auto e = estimates();
    world::SnapshotInputs in;
    in.estimates = &e;
    in.our_goal_on_positive_x = true;
    const world::Snapshot s = world::build_snapshot(in);
    CHECK(s.flipped);
    CHECK_FALSE(s.referee.last_message.has_value());
    CHECK(s.referee.game.phase == referee::Phase::Halt);
}

TEST_GROUP(WorldStore){};

TEST(WorldStore, ReadersKeepTheirSnapshotWhileNewOnesArePublished) {
    world::WorldStore store;
    CHECK(store.latest() == nullptr);
    auto first = std::make_shared<world::Snapshot>();
    first->sequence = 1;
    store.publish(first);
    const auto held = store.latest();
    auto second = std::make_shared<world::Snapshot>();
    second->sequence = 2;
    store.publish(second);
    LONGS_EQUAL(1, held->sequence);
    LONGS_EQUAL(2, store.latest()->sequence);
}

TEST_GROUP(Digest){};

TEST(Digest, ChangesWithAnyTrackedValue) {
    const auto e = estimates();
    world::SnapshotInputs in;
    in.estimates = &e;
    const auto a = world::build_snapshot(in);
    auto b = a;
    CHECK(world::digest(a) == world::digest(b));
    b.ours[1].pos_m.x() = std::nextafter(b.ours[1].pos_m.x(), 0.0);
    CHECK(world::digest(a) != world::digest(b));
    auto c = a;
    c.ball.reset();
    CHECK(world::digest(a) != world::digest(c));
    CHECK(world::digest(a, 1) != world::digest(a, 2));
}
