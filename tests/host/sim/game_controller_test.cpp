// The simulator's game controller: the match's schedule, goals and the kickoff after,
// the ball out and the free kick, defense-area and STOP fouls, the referee message.
#include "rd/sim/game_controller.hpp"

#include <algorithm>

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd::sim;
using rd::referee::Command;
using rd::referee::Stage;

namespace {

constexpr std::int64_t kMs = 1'000'000;

struct Field {
    GameController gc;
    BallState ball;
    std::vector<TruthRobot> robots;
    std::int64_t now = 0;

    explicit Field(const GameConfig& c = {}) : gc(division_b(), c, 100.0) {
        for (const auto team : {TeamColor::Yellow, TeamColor::Blue})
            for (std::uint8_t id = 0; id < 6; ++id) {
                TruthRobot r;
                r.team = team;
                r.id = id;
                // Far from the ball and the defense areas.
                r.state.pos_m = {(team == TeamColor::Blue ? -1.0 : 1.0) * (1.0 + 0.3 * id), 2.5};
                robots.push_back(r);
            }
        ball.pos_m = {0.0, 0.0, 0.0215};
    }
    void advance(double s, const std::vector<KickRecord>& kicks = {}) {
        const auto end = now + static_cast<std::int64_t>(s * 1e9);
        bool first = true;
        while (now < end) {
            now += kMs;
            gc.update(now, ball, robots, first ? kicks : std::vector<KickRecord>{});
            first = false;
            if (const auto p = gc.take_ball_placement()) ball.pos_m = {p->x(), p->y(), 0.0215};
        }
    }
    // Past the kickoff: NORMAL_START and the ball moved.
    void into_play() {
        advance(5.0);
        CHECK(gc.state().command == Command::NormalStart);
        ball.pos_m.x() += 0.1;
        advance(0.01);
        CHECK_TRUE(gc.running());
    }
};

}  // namespace

TEST_GROUP(GameController){};

TEST(GameController, TheMatchStartsWithStopThenTheKickoffForBlue) {
    Field f;
    CHECK(f.gc.state().command == Command::Halt);
    f.advance(0.6);
    CHECK(f.gc.state().command == Command::Stop);
    f.advance(1.0);
    CHECK(f.gc.state().command == Command::PrepareKickoffBlue);
    CHECK(f.gc.state().stage == Stage::NormalFirstHalfPre);
    f.advance(3.0);
    CHECK(f.gc.state().command == Command::NormalStart);
    CHECK(f.gc.state().stage == Stage::NormalFirstHalf);
    CHECK_FALSE(f.gc.running());  // until the ball moves
    // The message decodes with the command and both keepers.
    auto m = rd::referee::decode_referee(f.gc.message(f.now));
    CHECK_TRUE(m.ok());
    CHECK(m.value().command == Command::NormalStart);
    CHECK_EQUAL(0, m.value().blue.goalkeeper_id);
    CHECK_FALSE(*m.value().blue_team_on_positive_half);
}

TEST(GameController, AGoalCountsAndTheTeamThatConcededKicksOff) {
    Field f;
    f.into_play();
    // Blue defends -x in the first half: a ball in the -x goal is yellow's.
    f.ball.pos_m = {-4.6, 0.1, 0.0215};
    f.advance(0.01);
    CHECK_EQUAL(1u, f.gc.score(TeamColor::Yellow));
    CHECK(f.gc.state().command == Command::Stop);
    CHECK(f.gc.state().game_events.back().type == rd::referee::GameEventType::Goal);
    f.advance(3.1);
    CHECK(f.gc.state().command == Command::PrepareKickoffBlue);
    DOUBLES_EQUAL(0.0, f.ball.pos_m.x(), 1e-9);
}

TEST(GameController, AScoredBallStaysInTheNet) {
    Field f;
    f.into_play();
    f.ball.pos_m = {-4.6, 0.1, 0.0215};
    f.ball.vel_mps = {1.0, 0.0, 0.0};  // bouncing back out of the goal
    f.now += kMs;
    f.gc.update(f.now, f.ball, f.robots, {});
    CHECK_EQUAL(1u, f.gc.score(TeamColor::Yellow));
    // Placed (at rest) where it crossed the line, before it can roll back out.
    const auto placed = f.gc.take_ball_placement();
    CHECK_TRUE(placed.has_value());
    DOUBLES_EQUAL(-4.6, placed->x(), 1e-9);
    DOUBLES_EQUAL(0.1, placed->y(), 1e-9);
}

TEST(GameController, ABallPushedOffTheKickoffSpotIsPutBackBeforeNormalStart) {
    Field f;
    f.advance(2.0);
    CHECK(f.gc.state().command == Command::PrepareKickoffBlue);
    f.ball.pos_m = {0.36, 0.06, 0.0215};  // a robot taking its place pushed it
    f.advance(3.0);
    // Put back when NORMAL_START was due; the start waits until it has lain there 1 s.
    CHECK(f.gc.state().command == Command::PrepareKickoffBlue);
    DOUBLES_EQUAL(0.0, f.ball.pos_m.x(), 1e-9);
    DOUBLES_EQUAL(0.0, f.ball.pos_m.y(), 1e-9);
    f.advance(1.0);
    CHECK(f.gc.state().command == Command::NormalStart);
    CHECK_FALSE(f.gc.running());  // not in play until kicked
    // Not taken in 10 s: FORCE_START, as for a free kick.
    f.advance(10.1);
    CHECK(f.gc.state().command == Command::ForceStart);
}

// A robot shot the ball away during STOP (seed 35: it was rolling at 3.6 m/s when the free
// kick came, and the controller put it back on its spot that instant; a host that saw it
// move then played on). The free kick waits until the ball has lain on its spot 1 s,
// and a ball that keeps being moved holds the match up three times at most.
TEST(GameController, ABallShotAwayInStopIsPutBackAndLiesThereBeforeTheFreeKick) {
    Field f;
    f.into_play();
    // Out over the touch line after blue kicked off: yellow's free kick at (1, 2.8).
    f.ball.pos_m = {1.0, 3.05, 0.0215};
    f.advance(0.01);
    CHECK(f.gc.state().command == Command::Stop);
    f.advance(2.0);
    DOUBLES_EQUAL(2.8, f.ball.pos_m.y(), 1e-9);  // the controller placed it, halfway through the STOP
    f.ball.pos_m = {-1.0, 1.0, 0.0215};          // shot away
    f.advance(1.1);
    CHECK(f.gc.state().command == Command::Stop);  // the free kick was due; the ball is back first
    DOUBLES_EQUAL(1.0, f.ball.pos_m.x(), 1e-9);
    DOUBLES_EQUAL(2.8, f.ball.pos_m.y(), 1e-9);
    f.advance(1.0);
    CHECK(f.gc.state().command == Command::DirectFreeYellow);
    CHECK_FALSE(f.gc.running());
    // Out again, and moved off again and again before the next free kick: put back three
    // times, then taken as it lies.
    f.ball.pos_m = {1.0, 3.05, 0.0215};
    f.advance(0.01);
    CHECK(f.gc.state().command == Command::Stop);
    int put_backs = 0;
    for (int i = 0; i < 16 && f.gc.state().command == Command::Stop; ++i) {
        f.advance(0.5);
        if (f.ball.pos_m.x() == 1.0 && f.ball.pos_m.y() == 2.8) ++put_backs;
        f.ball.pos_m = {-1.0, 1.0, 0.0215};
    }
    const Command kick = f.gc.state().command;
    CHECK(kick == Command::DirectFreeYellow || kick == Command::DirectFreeBlue);
    LONGS_EQUAL(4, put_backs);  // the controller's own placement in STOP, and three put-backs
}

// The view's drag, a grSim replacement: the operator is the referee, and the free kick is
// taken where the operator put the ball, not put back on the controller's spot.
TEST(GameController, ABallPutByTheOperatorInStopIsWhereTheFreeKickIsTaken) {
    Field f;
    f.into_play();
    f.ball.pos_m = {1.0, 3.05, 0.0215};  // out: yellow's free kick at (1, 2.8)
    f.advance(0.01);
    f.advance(2.0);
    DOUBLES_EQUAL(2.8, f.ball.pos_m.y(), 1e-9);
    f.ball.pos_m = {-1.0, 1.0, 0.0215};
    f.gc.ball_placed_by_operator({-1.0, 1.0});
    f.advance(1.1);
    CHECK(f.gc.state().command == Command::DirectFreeYellow);
    DOUBLES_EQUAL(-1.0, f.ball.pos_m.x(), 1e-9);
    DOUBLES_EQUAL(1.0, f.ball.pos_m.y(), 1e-9);
    CHECK_FALSE(f.gc.running());  // not in play: it lies where the kick is to be taken
    // The next stoppage has its own spot again: a ball moved off it is put back.
    f.ball.pos_m = {1.0, 3.05, 0.0215};
    f.advance(0.01);
    f.advance(2.0);
    f.ball.pos_m = {-1.0, 1.0, 0.0215};
    f.advance(1.1);
    CHECK(f.gc.state().command == Command::Stop);
    DOUBLES_EQUAL(2.8, f.ball.pos_m.y(), 1e-9);
}

TEST(GameController, ABallPutByTheOperatorBeforeTheControllerPlacesItStaysPut) {
    Field f;
    f.into_play();
    f.ball.pos_m = {1.0, 3.05, 0.0215};  // out: the controller will put it at (1, 2.8)
    f.advance(0.01);
    CHECK(f.gc.state().command == Command::Stop);
    f.ball.pos_m = {-1.0, 1.0, 0.0215};  // put by hand before it does
    f.gc.ball_placed_by_operator({-1.0, 1.0});
    f.advance(3.2);
    CHECK(f.gc.state().command == Command::DirectFreeYellow);
    DOUBLES_EQUAL(-1.0, f.ball.pos_m.x(), 1e-9);
    DOUBLES_EQUAL(1.0, f.ball.pos_m.y(), 1e-9);
}

TEST(GameController, ABallOverTheCrossbarHeightIsNoGoalButAGoalLineOut) {
    Field f;
    f.into_play();
    f.ball.pos_m = {4.6, 0.1, 0.3};
    f.advance(0.01);
    CHECK_EQUAL(0u, f.gc.score(TeamColor::Blue));
    CHECK(f.gc.state().game_events.back().type == rd::referee::GameEventType::BallLeftFieldGoalLine);
}

TEST(GameController, BallOutOverATouchLineGivesTheOtherTeamAFreeKickInside) {
    Field f;
    f.into_play();
    // Yellow robot 2 touches it, then it leaves over the +y touch line at x = 1.
    f.robots[2].state.pos_m = {1.0, 2.8};
    f.ball.pos_m = {1.0, 2.9, 0.0215};
    f.advance(0.01);
    CHECK(f.gc.last_touch()->team == TeamColor::Yellow);
    f.robots[2].state.pos_m = {1.0, 2.5};
    f.ball.pos_m = {1.0, 3.05, 0.0215};
    f.advance(0.01);
    CHECK(f.gc.state().command == Command::Stop);
    f.advance(3.1);
    CHECK(f.gc.state().command == Command::DirectFreeBlue);
    DOUBLES_EQUAL(1.0, f.gc.state().designated_position_m->x(), 1e-9);
    DOUBLES_EQUAL(2.8, f.gc.state().designated_position_m->y(), 1e-9);
    DOUBLES_EQUAL(2.8, f.ball.pos_m.y(), 1e-9);  // placed
    // Not taken in 10 s: FORCE_START.
    f.advance(10.1);
    CHECK(f.gc.state().command == Command::ForceStart);
}

TEST(GameController, ADefenderTouchingTheBallInItsDefenseAreaFouls) {
    Field f;
    f.into_play();
    // Blue robot 2 (not the keeper) in blue's area at -x.
    f.robots[6 + 2].state.pos_m = {-4.0, 0.0};
    f.ball.pos_m = {-3.9, 0.0, 0.0215};
    f.advance(0.01);
    CHECK_EQUAL(1u, f.gc.counters(TeamColor::Blue).fouls);
    CHECK(f.gc.state().command == Command::Stop);
    CHECK_EQUAL(1u, f.gc.state().game_events.size());  // the foul, once
    CHECK(f.gc.state().game_events[0].type == rd::referee::GameEventType::DefenderInDefenseArea);
    f.advance(3.1);
    CHECK(f.gc.state().command == Command::DirectFreeYellow);
    // 1 m outside the area's front (division B: 1 m deep, the goal line at -4.5).
    DOUBLES_EQUAL(-2.5, f.gc.state().designated_position_m->x(), 1e-9);
    DOUBLES_EQUAL(-2.5, f.ball.pos_m.x(), 1e-9);
    // The keeper may.
    Field k;
    k.into_play();
    k.robots[6].state.pos_m = {-4.0, 0.0};
    k.ball.pos_m = {-3.9, 0.0, 0.0215};
    k.advance(0.01);
    CHECK_EQUAL(0u, k.gc.counters(TeamColor::Blue).fouls);
}

TEST(GameController, TooFastInStopIsAFoulOncePerRobotAfterTheGrace) {
    Field f;
    f.advance(0.6);  // STOP
    f.robots[1].state.vel_mps = {2.0, 0.0};
    f.advance(0.5);  // within the grace
    CHECK_EQUAL(0u, f.gc.counters(TeamColor::Yellow).fouls);
    f.robots[1].state.vel_mps = {0.0, 0.0};
    // Next STOP: a half's kickoff is prepared, play, the ball out, then STOP.
    f.into_play();
    f.ball.pos_m = {1.0, 3.1, 0.0215};
    f.advance(0.01);
    f.robots[1].state.vel_mps = {2.0, 0.0};
    f.advance(2.5);
    CHECK_EQUAL(1u, f.gc.counters(TeamColor::Yellow).fouls);
    CHECK(f.gc.counters(TeamColor::Yellow).legality.stop_speed > 0);
}

TEST(GameController, HalfTimeSwapsTheSidesAndTheMatchEnds) {
    GameConfig c;
    c.half_s = 3.0;
    c.half_time_s = 1.0;
    Field f(c);
    f.advance(5.0 + 3.0);
    CHECK(f.gc.state().stage == Stage::NormalHalfTime);
    f.advance(1.1);
    CHECK(f.gc.state().stage == Stage::NormalSecondHalfPre);
    CHECK_TRUE(f.gc.blue_on_positive_half());
    f.advance(1.0);
    CHECK(f.gc.state().command == Command::PrepareKickoffYellow);
    f.advance(3.0 + 3.0);
    CHECK_TRUE(f.gc.finished());
    CHECK(f.gc.state().command == Command::Halt);
}

namespace {

GameConfig blue_places() {
    GameConfig c;
    c.can_place_ball[static_cast<std::size_t>(TeamColor::Blue)] = true;
    return c;
}

// Yellow robot 2 plays the ball out over the +y touch line at x = 1: blue's free kick at
// (1, 2.8), placed by blue; the ball lies out at (1, 3.05) when the placement begins.
void yellow_plays_it_out(Field& f) {
    f.into_play();
    f.robots[2].state.pos_m = {1.0, 2.8};
    f.ball.pos_m = {1.0, 2.9, 0.0215};
    f.advance(0.01);
    f.ball.pos_m = {1.0, 3.05, 0.0215};
    for (std::size_t id = 0; id < 6; ++id) f.robots[id].state.pos_m = {1.0 + 0.3 * static_cast<double>(id), -2.5};
    f.advance(0.01);
    CHECK(f.gc.state().command == Command::Stop);
}

bool has_event(const GameController& gc, rd::referee::GameEventType type) {
    const auto& events = gc.state().game_events;
    return std::any_of(events.begin(), events.end(), [&](const auto& e) { return e.type == type; });
}

}  // namespace

TEST(GameController, ATeamThatCanPlaceTheBallPlacesItThenTakesTheFreeKick) {
    Field f(blue_places());
    yellow_plays_it_out(f);
    f.advance(1.1);
    CHECK(f.gc.state().command == Command::BallPlacementBlue);
    DOUBLES_EQUAL(2.8, f.gc.state().designated_position_m->y(), 1e-9);
    CHECK_TRUE(f.gc.state().blue.can_place_ball);
    CHECK_FALSE(f.gc.state().yellow.can_place_ball);
    DOUBLES_EQUAL(3.05, f.ball.pos_m.y(), 1e-9);  // the controller does not move it
    // Blue robot 3 carries it to 0.1 m from the spot: not placed while it still holds it.
    f.robots[6 + 3].state.pos_m = {1.0, 2.7 - 0.089 - 0.0215 - 0.02};
    f.ball.pos_m = {1.0, 2.7, 0.0215};
    f.advance(0.5);
    CHECK(f.gc.state().command == Command::BallPlacementBlue);
    // It steps back 0.1 m: placed.
    f.robots[6 + 3].state.pos_m.y() -= 0.1;
    f.advance(0.05);
    CHECK(f.gc.state().command == Command::Stop);
    CHECK_TRUE(has_event(f.gc, rd::referee::GameEventType::PlacementSucceeded));
    const auto& e = f.gc.state().game_events.back();
    CHECK(e.type == rd::referee::GameEventType::PlacementSucceeded);
    CHECK(*e.team == TeamColor::Blue);
    DOUBLES_EQUAL(0.1, *e.distance_m, 1e-9);
    DOUBLES_EQUAL(0.6, *e.duration_s, 0.02);
    const auto& p = f.gc.counters(TeamColor::Blue).placements;
    CHECK_EQUAL(1u, p.tried);
    CHECK_EQUAL(1u, p.succeeded);
    f.advance(1.05);
    CHECK(f.gc.state().command == Command::DirectFreeBlue);
    DOUBLES_EQUAL(2.7, f.ball.pos_m.y(), 1e-9);  // where blue left it
    f.advance(0.5);
    CHECK_FALSE(f.gc.running());  // the kick counts from where the ball lies
    // The message carries the command and the team's flag.
    auto m = rd::referee::decode_referee(f.gc.message(f.now));
    CHECK_TRUE(m.ok());
    CHECK_TRUE(m.value().blue.can_place_ball);
}

TEST(GameController, AFailedPlacementGivesTheFreeKickToTheOtherTeam) {
    Field f(blue_places());
    yellow_plays_it_out(f);
    f.advance(1.1);
    CHECK(f.gc.state().command == Command::BallPlacementBlue);
    f.advance(29.8);
    CHECK(f.gc.state().command == Command::BallPlacementBlue);
    f.advance(0.2);
    CHECK(f.gc.state().command == Command::Stop);
    CHECK_TRUE(has_event(f.gc, rd::referee::GameEventType::PlacementFailed));
    DOUBLES_EQUAL(0.25, *f.gc.state().game_events.back().distance_m, 1e-9);
    CHECK_EQUAL(1u, f.gc.counters(TeamColor::Blue).placements.failed);
    // Yellow cannot place: the controller puts the ball there, yellow kicks.
    f.advance(3.1);
    CHECK(f.gc.state().command == Command::DirectFreeYellow);
    DOUBLES_EQUAL(2.8, f.ball.pos_m.y(), 1e-9);
}

TEST(GameController, WhenBothTeamsFailTheControllerPlacesTheBall) {
    GameConfig both;
    both.can_place_ball = {true, true};
    Field f(both);
    yellow_plays_it_out(f);
    f.advance(1.1 + 30.0);
    CHECK(f.gc.state().command == Command::Stop);
    f.advance(1.1);
    CHECK(f.gc.state().command == Command::BallPlacementYellow);  // the other team's try
    f.advance(30.0);
    CHECK_EQUAL(1u, f.gc.counters(TeamColor::Yellow).placements.failed);
    f.advance(3.1);
    CHECK(f.gc.state().command == Command::DirectFreeBlue);  // back to blue, placed for it
    DOUBLES_EQUAL(2.8, f.ball.pos_m.y(), 1e-9);
}

TEST(GameController, AnOpponentInTheBallsPathInterferesAfterTwoSeconds) {
    Field f(blue_places());
    yellow_plays_it_out(f);
    f.advance(1.1);
    CHECK(f.gc.state().command == Command::BallPlacementBlue);
    // Yellow robot 4 stands 0.3 m beside the path from the ball to the spot.
    f.robots[4].state.pos_m = {1.3, 2.9};
    f.advance(1.9);
    CHECK_EQUAL(0u, f.gc.counters(TeamColor::Yellow).fouls);
    f.advance(0.2);
    CHECK_EQUAL(1u, f.gc.counters(TeamColor::Yellow).fouls);
    CHECK_EQUAL(1u, f.gc.counters(TeamColor::Yellow).foul_types.at("BOT_INTERFERED_PLACEMENT"));
    f.advance(3.0);
    CHECK_EQUAL(1u, f.gc.counters(TeamColor::Yellow).fouls);  // once per robot
    // 0.6 m away it does not.
    Field g(blue_places());
    yellow_plays_it_out(g);
    g.robots[4].state.pos_m = {1.0 + 0.6 + 0.089, 2.9};
    g.advance(5.0);
    CHECK_EQUAL(0u, g.gc.counters(TeamColor::Yellow).fouls);
}
