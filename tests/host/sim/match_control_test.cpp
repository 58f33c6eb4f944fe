// Steering a match (rd sim's view): the control's own rules, and a real match (both sides
// the scripted opponent) held, stepped a vision frame at a time, its ball and a robot put
// somewhere, stopped; and a match nobody steers is the same match as one without a control.
#include <cmath>
#include <vector>

#include "rd/sim/match.hpp"
#include "rd/sim/match_control.hpp"
#include "rd/sim/scripted_opponent.hpp"
#include "rd/world/world_store.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

using namespace rd::sim;

namespace {

constexpr std::int64_t kMsNs = 1'000'000;

Placement ball_at(double x, double y) { return {std::nullopt, 0, {x, y}, std::nullopt}; }

Placement robot_at(TeamColor team, std::uint8_t id, double x, double y, std::optional<double> theta) {
    return {team, id, {x, y}, theta};
}

// Both sides scripted, one camera; yellow's snapshots in `yellow`.
std::unique_ptr<Match> scripted_match(double duration_s, std::uint64_t seed, rd::world::WorldStore* yellow = nullptr,
                                      double vision_latency_s = VisionConfig{}.latency_s) {
    MatchConfig mc;
    mc.world.seed = seed;
    mc.duration_s = duration_s;
    mc.game = game_for_duration(duration_s);
    mc.vision.latency_s = vision_latency_s;
    mc.vision.camera_columns = 1;  // one camera over the whole field: one packet a frame
    mc.vision.camera_rows = 1;
    std::array<TeamSetup, 2> setups;
    for (TeamSetup& s : setups) s.controller = std::make_unique<ScriptedOpponent>();
    setups[0].store = yellow;
    auto m = Match::create(mc, std::move(setups), TeamColor::Yellow);
    if (!m) FAIL(m.message().c_str());
    return std::move(m.value());
}

}  // namespace

TEST_GROUP(MatchControl){};

TEST(MatchControl, AStepLetsOneFrameThroughAndHoldsAgain) {
    MatchControl c(division_b(), 1.0, [] {});
    CHECK_FALSE(c.holding());
    c.on_frame();  // frames while running change nothing
    CHECK_FALSE(c.holding());
    c.pause();
    CHECK(c.holding());
    c.step();
    CHECK_FALSE(c.holding());
    c.on_frame();
    CHECK(c.holding());
    c.step();
    c.step();
    c.on_frame();
    CHECK_FALSE(c.holding());
    c.on_frame();
    CHECK(c.holding());
    c.resume();
    CHECK_FALSE(c.holding());
    CHECK_FALSE(c.paused());
    c.step();  // while running: pauses after the next frame
    CHECK(c.paused());
    c.on_frame();
    CHECK(c.holding());
    c.stop();  // a held match must get out to end
    CHECK_FALSE(c.holding());
    CHECK(c.stopped());
}

TEST(MatchControl, PlacementsWaitForTheMatchInTheOrderAsked) {
    MatchControl c(division_b(), 1.0, [] {});
    STRCMP_EQUAL("", c.place(ball_at(1.0, 2.0)).c_str());
    c.pause();
    STRCMP_EQUAL("", c.place(robot_at(TeamColor::Blue, 5, -1.0, 0.5, 0.3)).c_str());
    STRCMP_EQUAL("", c.place(ball_at(0.0, 0.0)).c_str());
    CHECK(c.holding());  // the match lets frames through for them, not the control
    const auto taken = c.take_placements();
    LONGS_EQUAL(3, taken.size());
    CHECK_FALSE(taken[0].robot_team.has_value());
    DOUBLES_EQUAL(2.0, taken[0].pos_m.y(), 0.0);
    CHECK(taken[1].robot_team == TeamColor::Blue);
    LONGS_EQUAL(5, taken[1].robot_id);
    DOUBLES_EQUAL(0.3, *taken[1].theta_rad, 0.0);
    CHECK_FALSE(taken[2].robot_team.has_value());
    LONGS_EQUAL(0, c.take_placements().size());
}

TEST(MatchControl, APlacementTheFieldCannotTakeIsRefusedWithTheReason) {
    MatchControl c(division_b(), 1.0, [] {});  // 9 x 6 m, 0.3 m to the walls, 6 a side
    STRCMP_EQUAL("place_robot: no robot 6 on this field (6 a side)",
                 c.place(robot_at(TeamColor::Yellow, 6, 0.0, 0.0, std::nullopt)).c_str());
    STRCMP_EQUAL("place_ball: (4.81, 0.00) m is beyond the field's walls", c.place(ball_at(4.81, 0.0)).c_str());
    STRCMP_CONTAINS("beyond the field's walls", c.place(ball_at(0.0, -3.31)).c_str());
    STRCMP_CONTAINS("beyond the field's walls", c.place(ball_at(NAN, 0.0)).c_str());
    // A robot keeps its radius off the walls; the ball may lie against them.
    STRCMP_EQUAL("place_robot: (4.75, 0.00) m is beyond the field's walls",
                 c.place(robot_at(TeamColor::Yellow, 1, 4.75, 0.0, std::nullopt)).c_str());
    STRCMP_EQUAL("place_robot: theta_rad must be finite",
                 c.place(robot_at(TeamColor::Yellow, 1, 0.0, 0.0, INFINITY)).c_str());
    STRCMP_EQUAL("", c.place(ball_at(4.79, -3.29)).c_str());
    STRCMP_EQUAL("", c.place(robot_at(TeamColor::Blue, 5, -4.69, 3.19, std::nullopt)).c_str());
    LONGS_EQUAL(2, c.take_placements().size());
}

// The two teams' loops run on two threads, and CppUTest's leak detector is not thread-safe.
TEST_GROUP(MatchSteering){void setup() override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
}
void teardown() override { MemoryLeakWarningPlugin::restoreNewDeleteOverloads(); }
}
;

// The ball the vision saw in the newest snapshot (one camera: it sees the whole field), in
// the field frame (yellow defends +x first: its team frame is turned round).
std::optional<Eigen::Vector2d> ball_seen(const rd::world::WorldStore& store) {
    const auto s = store.latest();
    if (!s || s->detections.balls.empty()) return std::nullopt;
    const Eigen::Vector2d p = s->detections.balls.front().pos_m;
    return s->flipped ? Eigen::Vector2d(-p) : p;
}

void check_dt(std::int64_t dt_ns, std::int64_t frames) {
    // The emitter captures a frame 1/60 s after the last, on the next millisecond: 17 ms.
    if (dt_ns != frames * 17 * kMsNs) FAIL(("held after " + std::to_string(dt_ns) + " ns").c_str());
}

// Held from the start; each time the match waits, the test looks at it and asks the next thing.
TEST(MatchSteering, HeldSteppedAFrameAtATimeWithTheBallAndARobotPutByHandThenStopped) {
    rd::world::WorldStore yellow;
    const auto match = scripted_match(20.0, 7, &yellow);
    std::vector<std::int64_t> held_at;
    MatchControl* steer = nullptr;
    MatchControl control(division_b(), 0.0, [&] {
        SimWorld& w = match->world();
        held_at.push_back(w.now_ns());
        switch (held_at.size()) {
            case 1:  // nothing has happened yet
            case 2:
            case 3: steer->step(); break;
            case 4: CHECK(steer->place(ball_at(1.0, -0.5)).empty()); break;
            case 5: {
                const auto b = w.physics().ball().pos_m;
                DOUBLES_EQUAL(1.0, b.x(), 1e-3);
                DOUBLES_EQUAL(-0.5, b.y(), 1e-3);
                const auto seen = ball_seen(yellow);
                CHECK(seen.has_value());
                DOUBLES_EQUAL(1.0, seen->x(), 0.01);  // 2 mm of noise
                DOUBLES_EQUAL(-0.5, seen->y(), 0.01);
                CHECK(steer->place(robot_at(TeamColor::Blue, 2, -1.0, 1.5, 0.5)).empty());
                break;
            }
            case 6: {
                const PlanarState r = w.robot_state(TeamColor::Blue, 2);
                DOUBLES_EQUAL(-1.0, r.pos_m.x(), 0.01);
                DOUBLES_EQUAL(1.5, r.pos_m.y(), 0.01);
                DOUBLES_EQUAL(0.5, r.theta_rad, 0.02);
                steer->stop();
                break;
            }
            default: FAIL("held after the stop");
        }
    });
    steer = &control;
    control.pause();
    const auto result = match->run({}, &control);
    CHECK(result.ok());
    LONGS_EQUAL(6, held_at.size());
    // Held before the first millisecond; the first frame (captured at 1 ms) arrives 10 ms later.
    LONGS_EQUAL(0, held_at[0]);
    LONGS_EQUAL(11 * kMsNs, held_at[1]);
    // Then one vision frame per step and per placement (none was on its way).
    for (std::size_t i = 2; i < held_at.size(); ++i) check_dt(held_at[i] - held_at[i - 1], 1);
    // Stopped where it was held last.
    DOUBLES_EQUAL(static_cast<double>(held_at.back()) * 1e-9, result.value().simulated_s, 1e-9);
}

// With 25 ms from capture to arrival a frame is always on its way when the match is held
// after one: a placement then lets two frames through, the second showing it.
TEST(MatchSteering, APlacementWhileAFrameIsOnItsWayIsShownInTheFrameAfter) {
    rd::world::WorldStore yellow;
    const auto match = scripted_match(20.0, 7, &yellow, 0.025);
    std::vector<std::int64_t> held_at;
    MatchControl* steer = nullptr;
    MatchControl control(division_b(), 0.0, [&] {
        held_at.push_back(match->world().now_ns());
        if (held_at.size() < 3) {
            steer->step();
        } else if (held_at.size() == 3) {
            CHECK(steer->place(ball_at(-2.0, 1.0)).empty());
        } else {
            const auto seen = ball_seen(yellow);
            CHECK(seen.has_value());
            DOUBLES_EQUAL(-2.0, seen->x(), 0.01);
            DOUBLES_EQUAL(1.0, seen->y(), 0.01);
            steer->stop();
        }
    });
    steer = &control;
    control.pause();
    CHECK(match->run({}, &control).ok());
    LONGS_EQUAL(4, held_at.size());
    check_dt(held_at[2] - held_at[1], 1);
    check_dt(held_at[3] - held_at[2], 2);
}

TEST(MatchSteering, AMatchNobodySteersIsTheMatchWithoutAControlAtAnyPace) {
    const auto alone = scripted_match(4.0, 3)->run();
    CHECK(alone.ok());
    const auto match = scripted_match(4.0, 3);
    MatchControl control(division_b(), 0.0, [] { FAIL("held, though nobody paused it"); });
    const auto steered = match->run({}, &control);
    CHECK(steered.ok());
    DOUBLES_EQUAL(alone.value().simulated_s, steered.value().simulated_s, 0.0);
    for (std::size_t t = 0; t < 2; ++t) {
        CHECK(alone.value().command_digest[t] == steered.value().command_digest[t]);
        LONGS_EQUAL(alone.value().snapshots[t], steered.value().snapshots[t]);
    }
    CHECK(alone.value().snapshots[0] > 100);
}
