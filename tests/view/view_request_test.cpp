#include "rd/view/view_request.hpp"
#include "rd/view/playback.hpp"

// CppUTest last: its macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace rd;
using view::RequestKind;

TEST_GROUP(ViewRequest){};

TEST(ViewRequest, EverySettingAPageMaySend) {
    const auto r = view::parse_requests(
        R"({"team_color": "blue", "max_robots": 3, "play_lock": "defend", "playback": "step", "seek_s": 2.5})");
    CHECK(r.ok());
    const auto& v = r.value();
    LONGS_EQUAL(5, v.size());
    // In key order (a JSON object has none of its own).
    CHECK(v[0].kind == RequestKind::MaxRobots);
    LONGS_EQUAL(3, v[0].max_robots);
    CHECK(v[1].kind == RequestKind::PlayLock);
    STRCMP_EQUAL("defend", v[1].play->c_str());
    CHECK(v[2].kind == RequestKind::Step);
    CHECK(v[3].kind == RequestKind::Seek);
    DOUBLES_EQUAL(2.5, v[3].seek_s, 0.0);
    CHECK(v[4].kind == RequestKind::TeamColor);
    CHECK(v[4].color == vision::TeamColor::Blue);
    const auto unlock = view::parse_requests(R"({"play_lock": null})");
    CHECK(unlock.value()[0].kind == RequestKind::PlayLock);
    CHECK_FALSE(unlock.value()[0].play.has_value());
    CHECK(view::parse_requests(R"({"playback": "pause"})").value()[0].kind == RequestKind::Pause);
    CHECK(view::parse_requests(R"({"playback": "resume"})").value()[0].kind == RequestKind::Resume);
    CHECK(view::parse_requests(R"({"team_color": "yellow"})").value()[0].color == vision::TeamColor::Yellow);
    LONGS_EQUAL(0, view::parse_requests("{}").value().size());
}

TEST(ViewRequest, ASimulationsSpeedAndPlacements) {
    const auto r = view::parse_requests(
        R"({"speed": 0.25, "place_ball": [1.5, -2.25],
            "place_robot": {"team": "blue", "id": 15, "pos_m": [-3, 0.5], "theta_rad": 1.25}})");
    CHECK(r.ok());
    const auto& v = r.value();
    LONGS_EQUAL(3, v.size());
    CHECK(v[0].kind == RequestKind::PlaceBall);
    DOUBLES_EQUAL(1.5, v[0].pos_m.x(), 0.0);
    DOUBLES_EQUAL(-2.25, v[0].pos_m.y(), 0.0);
    CHECK(v[1].kind == RequestKind::PlaceRobot);
    CHECK(v[1].color == vision::TeamColor::Blue);
    LONGS_EQUAL(15, v[1].robot_id);
    DOUBLES_EQUAL(-3.0, v[1].pos_m.x(), 0.0);
    DOUBLES_EQUAL(0.5, v[1].pos_m.y(), 0.0);
    DOUBLES_EQUAL(1.25, *v[1].theta_rad, 0.0);
    CHECK(v[2].kind == RequestKind::Speed);
    DOUBLES_EQUAL(0.25, v[2].speed, 0.0);
    // As fast as possible, the range's ends; a robot's heading may be left out (kept).
    DOUBLES_EQUAL(0.0, view::parse_requests(R"({"speed": 0})").value()[0].speed, 0.0);
    DOUBLES_EQUAL(0.1, view::parse_requests(R"({"speed": 0.1})").value()[0].speed, 0.0);
    DOUBLES_EQUAL(100.0, view::parse_requests(R"({"speed": 100})").value()[0].speed, 0.0);
    const auto kept = view::parse_requests(R"({"place_robot": {"id": 0, "pos_m": [0, 0], "team": "yellow"}})");
    CHECK(kept.ok());
    CHECK(kept.value()[0].color == vision::TeamColor::Yellow);
    LONGS_EQUAL(0, kept.value()[0].robot_id);
    CHECK_FALSE(kept.value()[0].theta_rad.has_value());
}

TEST(ViewRequest, AnythingWrongRefusesTheWholeRequestWithTheReason) {
    const struct {
        const char* json;
        const char* why;
    } cases[] = {
        {"", "not JSON"},
        {"{\"team_color\": ", "not JSON"},
        {"[1, 2]", "expected a JSON object of settings"},
        {R"({"team_color": "red"})", "team_color: expected \"yellow\" or \"blue\""},
        {R"({"max_robots": 0})", "max_robots: expected an integer from 1 to 8"},
        {R"({"max_robots": 9})", "max_robots: expected an integer from 1 to 8"},
        {R"({"max_robots": 2.5})", "max_robots: expected an integer from 1 to 8"},
        {R"({"max_robots": "3"})", "max_robots: expected an integer from 1 to 8"},
        {R"({"play_lock": ""})", "play_lock: expected a play's name, or null to unlock"},
        {R"({"play_lock": 3})", "play_lock: expected a play's name, or null to unlock"},
        {R"({"playback": "rewind"})", "playback: expected \"pause\", \"resume\" or \"step\""},
        {R"({"seek_s": -1})", "seek_s: expected a number of seconds, 0 or more"},
        {R"({"seek_s": "1"})", "seek_s: expected a number of seconds, 0 or more"},
        {R"({"max_robots": 3, "colour": "blue"})", "unknown setting 'colour'"},
        {R"({"speed": 0.05})", "speed: expected x real time from 0.1 to 100, or 0 (as fast as possible)"},
        {R"({"speed": 101})", "speed: expected x real time from 0.1 to 100"},
        {R"({"speed": -1})", "speed: expected x real time"},
        {R"({"speed": "fast"})", "speed: expected x real time"},
        {R"({"place_ball": [1]})", "place_ball: expected [x, y] in metres"},
        {R"({"place_ball": [1, 2, 3]})", "place_ball: expected [x, y] in metres"},
        {R"({"place_ball": [1, "2"]})", "place_ball: expected [x, y] in metres"},
        {R"({"place_ball": {"x": 1, "y": 2}})", "place_ball: expected [x, y] in metres"},
        {R"({"place_robot": [1, 2]})", "place_robot: expected {\"team\""},
        {R"({"place_robot": {"team": "blue", "id": 1}})", "place_robot: expected"},
        {R"({"place_robot": {"team": "blue", "pos_m": [0, 0]}})", "place_robot: expected"},
        {R"({"place_robot": {"id": 1, "pos_m": [0, 0]}})", "place_robot: expected"},
        {R"({"place_robot": {"team": "red", "id": 1, "pos_m": [0, 0]}})", "('team' is not that)"},
        {R"({"place_robot": {"team": "blue", "id": 16, "pos_m": [0, 0]}})", "('id' is not that)"},
        {R"({"place_robot": {"team": "blue", "id": -1, "pos_m": [0, 0]}})", "('id' is not that)"},
        {R"({"place_robot": {"team": "blue", "id": 1.5, "pos_m": [0, 0]}})", "('id' is not that)"},
        {R"({"place_robot": {"team": "blue", "id": 1, "pos_m": [0]}})", "('pos_m' is not that)"},
        {R"({"place_robot": {"team": "blue", "id": 1, "pos_m": [0, 0], "theta_rad": "up"}})",
         "('theta_rad' is not that)"},
        {R"({"place_robot": {"team": "blue", "id": 1, "pos_m": [0, 0], "heading": 1}})", "('heading' is not that)"},
    };
    for (const auto& c : cases) {
        const auto r = view::parse_requests(c.json);
        if (r.ok()) FAIL(c.json);
        STRCMP_CONTAINS(c.why, r.message().c_str());
    }
}

TEST_GROUP(Playback){};

TEST(Playback, AStepLetsOneFrameThroughAndHoldsAgain) {
    view::Playback p;
    CHECK_FALSE(p.holding());
    p.pause();
    CHECK(p.holding());
    p.step();
    CHECK_FALSE(p.holding());
    p.on_frame();
    CHECK(p.holding());
    p.on_frame();  // frames while held (none should come) do not go below zero
    p.step();
    p.step();
    p.on_frame();
    CHECK_FALSE(p.holding());
    p.on_frame();
    CHECK(p.holding());
    p.resume();
    CHECK_FALSE(p.holding());
    CHECK_FALSE(p.paused());
}

TEST(Playback, AStepWhileRunningPausesAfterTheNextFrame) {
    view::Playback p;
    p.step();
    CHECK(p.paused());
    CHECK_FALSE(p.holding());
    p.on_frame();
    CHECK(p.holding());
}

TEST(Playback, ASeekIsTakenOnceAndLetsAHeldLoopGo) {
    view::Playback p(true);
    CHECK(p.holding());
    p.seek(3.5);
    CHECK_FALSE(p.holding());  // the loop must get out to seek
    DOUBLES_EQUAL(3.5, *p.take_seek(), 0.0);
    CHECK_FALSE(p.take_seek().has_value());
    CHECK(p.holding());
}
