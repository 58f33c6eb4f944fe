// The match statistics from the true state: shots, passes, interceptions, possession.
#include <cmath>

#include "rd/sim/match_stats.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd::sim;

namespace {

KickRecord kick(TeamColor team, std::uint8_t id, double vx, double vy) {
    KickRecord k;
    k.team = team;
    k.robot_id = id;
    k.velocity_mps = {vx, vy, 0.0};
    k.speed_mps = std::hypot(vx, vy);
    return k;
}

Touch touch(TeamColor team, std::uint8_t id, double x, double y) {
    Touch t;
    t.team = team;
    t.id = id;
    t.where_m = {x, y};
    return t;
}

}  // namespace

TEST_GROUP(MatchStats){};

TEST(MatchStats, AKickAtTheGoalMouthIsAShotAndWideIsNot) {
    MatchStats s(division_b());
    GameController gc(division_b(), GameConfig{}, 0.0);
    // Yellow attacks +x in the first half. From (3, 0): at the post + 0.1 m is a shot.
    s.on_kick(kick(TeamColor::Yellow, 1, 3.0, 0.3), {3.0, 0.0}, +1.0);   // y at the line: 0.15
    s.on_kick(kick(TeamColor::Yellow, 1, 3.0, 1.2), {3.0, 0.0}, +1.0);   // 0.6: wide
    s.on_kick(kick(TeamColor::Yellow, 1, -3.0, 0.0), {3.0, 0.0}, +1.0);  // backwards
    s.on_kick(kick(TeamColor::Yellow, 1, 0.5, 0.0), {3.0, 0.0}, +1.0);   // too slow
    CHECK_EQUAL(1u, s.result(TeamColor::Yellow, gc).shots);
    CHECK_EQUAL(4u, s.result(TeamColor::Yellow, gc).kicks);
}

TEST(MatchStats, APassNeedsATeammateHalfAMetreOn) {
    MatchStats s(division_b());
    GameController gc(division_b(), GameConfig{}, 0.0);
    s.on_kick(kick(TeamColor::Blue, 2, 2.0, 0.0), {0.0, 0.0}, -1.0);
    s.on_touch(touch(TeamColor::Blue, 2, 0.1, 0.0));  // still the kicker's
    s.on_touch(touch(TeamColor::Blue, 4, 1.5, 0.0));
    CHECK_EQUAL(1u, s.result(TeamColor::Blue, gc).passes);
    s.on_kick(kick(TeamColor::Blue, 4, 2.0, 0.0), {1.5, 0.0}, -1.0);
    s.on_touch(touch(TeamColor::Blue, 5, 1.7, 0.0));  // too short
    CHECK_EQUAL(1u, s.result(TeamColor::Blue, gc).passes);
}

TEST(MatchStats, AnOpponentsKickTouchedFirstIsAnInterceptTriedAndSucceeded) {
    MatchStats s(division_b());
    GameController gc(division_b(), GameConfig{}, 0.0);
    s.on_kick(kick(TeamColor::Blue, 2, 2.0, 0.0), {0.0, 0.0}, -1.0);
    s.on_touch(touch(TeamColor::Yellow, 3, 1.0, 0.0));
    const TeamStats y = s.result(TeamColor::Yellow, gc);
    CHECK_EQUAL(1u, y.intercepts_tried);
    CHECK_EQUAL(1u, y.intercepts_succeeded);
    CHECK_EQUAL(0u, s.result(TeamColor::Blue, gc).passes);
}
