// Ours first: httplib.h brings <resolv.h>, whose _res macro breaks Eigen's headers after it.
#include "rd/view/view_link.hpp"

#include <httplib.h>

#include <nlohmann/json.hpp>
#include <numbers>

// CppUTest last: its macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace rd;

namespace {

struct Page {
    std::unique_ptr<view::ViewServer> server;
    std::unique_ptr<httplib::Client> client;

    Page() {
        view::ViewOptions o;
        o.address = {"127.0.0.1", 0};
        auto s = view::ViewServer::start(o);
        if (!s) FAIL(s.message().c_str());
        server = std::move(s.value());
        const std::string& url = server->url();
        client = std::make_unique<httplib::Client>("127.0.0.1", std::stoi(url.substr(url.rfind(':') + 1)));
    }
    void send(const char* json) const {
        const auto r = client->Post("/api/settings", json, "application/json");
        CHECK(r);
        if (r->status != 200) FAIL(r->body.c_str());
    }
    // The newest frame, as a page gets it.
    [[nodiscard]] nlohmann::json frame() const {
        const auto r = client->Get("/api/frame");
        CHECK(r && r->status == 200);
        return nlohmann::json::parse(r->body);
    }
};

// Our team's snapshot; flipped: its team frame is the vision frame turned by pi.
std::shared_ptr<const world::Snapshot> snapshot(bool flipped) {
    auto s = std::make_shared<world::Snapshot>();
    s->flipped = flipped;
    return s;
}

}  // namespace

TEST_GROUP(ViewLink){};

TEST(ViewLink, ASimulationsControlsFromThePageInTheVisionFrame) {
    Page page;
    world::WorldStore store;
    store.publish(snapshot(true));  // we play from +x: the page's (1, -2) is the field's (-1, 2)
    sim::MatchControl control(sim::division_b(), 1.0, [] {});
    view::ViewLink link(*page.server, "sim", {nullptr, nullptr, nullptr, {}, &control}, store);
    page.send(R"({"speed": 4, "playback": "pause"})");
    page.send(R"({"place_ball": [1, -2]})");
    page.send(R"({"place_robot": {"team": "blue", "id": 3, "pos_m": [0.5, 0.25], "theta_rad": 0.5}})");
    page.send(R"({"place_robot": {"team": "yellow", "id": 1, "pos_m": [0, 0]}})");
    link.apply_requests();
    DOUBLES_EQUAL(4.0, control.speed(), 0.0);
    CHECK(control.paused());
    const auto p = control.take_placements();
    LONGS_EQUAL(3, p.size());
    CHECK_FALSE(p[0].robot_team.has_value());
    DOUBLES_EQUAL(-1.0, p[0].pos_m.x(), 0.0);
    DOUBLES_EQUAL(2.0, p[0].pos_m.y(), 0.0);
    CHECK(p[1].robot_team == vision::TeamColor::Blue);
    LONGS_EQUAL(3, p[1].robot_id);
    DOUBLES_EQUAL(-0.5, p[1].pos_m.x(), 0.0);
    DOUBLES_EQUAL(-0.25, p[1].pos_m.y(), 0.0);
    DOUBLES_EQUAL(0.5 + std::numbers::pi, *p[1].theta_rad, 1e-12);
    CHECK_FALSE(p[2].theta_rad.has_value());
    // The page sees the pace and the pause.
    const auto f = page.frame();
    DOUBLES_EQUAL(4.0, f["status"]["speed"].get<double>(), 0.0);
    STRCMP_EQUAL("", f["status"]["last_refused"].get<std::string>().c_str());

    // Not flipped: as sent. As fast as possible, resumed; a seek and a robot not on the field refused.
    store.publish(snapshot(false));
    page.send(R"({"place_ball": [1, -2], "speed": 0, "playback": "resume"})");
    link.apply_requests();
    DOUBLES_EQUAL(1.0, control.take_placements().at(0).pos_m.x(), 0.0);
    DOUBLES_EQUAL(0.0, control.speed(), 0.0);
    CHECK_FALSE(control.paused());
    page.send(R"({"seek_s": 3})");
    link.apply_requests();
    STRCMP_EQUAL("seek_s: a simulation cannot seek", page.frame()["status"]["last_refused"].get<std::string>().c_str());
    page.send(R"({"place_robot": {"team": "blue", "id": 9, "pos_m": [0, 0]}})");
    link.apply_requests();
    STRCMP_EQUAL("place_robot: no robot 9 on this field (6 a side)",
                 page.frame()["status"]["last_refused"].get<std::string>().c_str());
    LONGS_EQUAL(0, control.take_placements().size());
}

TEST(ViewLink, OnlyASimulationHasAPaceOrPlacesThings) {
    Page page;
    world::WorldStore store;
    view::Playback playback;
    view::ViewLink replay(*page.server, "replay", {nullptr, nullptr, &playback, {}}, store);
    CHECK(page.frame()["status"]["speed"].is_null());
    const struct {
        const char* json;
        const char* why;
    } cases[] = {
        {R"({"speed": 2})", "speed: only a simulation (rd sim) has a pace to set"},
        {R"({"place_ball": [0, 0]})", "place_ball: only in a simulation (rd sim)"},
        {R"({"place_robot": {"team": "blue", "id": 1, "pos_m": [0, 0]}})",
         "place_robot: only in a simulation (rd sim)"},
    };
    for (const auto& c : cases) {
        page.send(c.json);
        replay.apply_requests();
        STRCMP_EQUAL(c.why, page.frame()["status"]["last_refused"].get<std::string>().c_str());
    }
    // The replay's own playback still works.
    page.send(R"({"playback": "pause"})");
    replay.apply_requests();
    CHECK(playback.paused());
}
