#include <nlohmann/json.hpp>

#include "rd/view/view_message.hpp"
#include "rd/world/snapshot_json.hpp"

// CppUTest last: its macros redefine new.
#include <CppUTest/TestHarness.h>

using namespace rd;
using Json = nlohmann::json;

namespace {

view::ViewFrame sample_frame() {
    auto s = std::make_shared<world::Snapshot>();
    s->sequence = 41;
    s->ball = world::Ball{};
    s->ball->pos_m = {1.0, -0.5};
    s->ball->vel_mps = {2.0, 0.0};
    world::Robot r;
    r.id = 3;
    r.pos_m = {2.0, 1.0};
    r.theta_rad = 0.5;
    s->ours = {r};
    s->detections.ours = {{3, {2.01, 0.99}, 0.49, 0.9}};
    auto d = std::make_shared<soccer::Decision>();
    codec::RobotCommand c;
    c.robot_id = 3;
    c.vx_mps = 1.25f;
    c.kick.kind = codec::KickKind::Straight;
    c.kick.trigger = codec::KickTrigger::WhenBallSensed;
    d->commands = {c};
    d->debug.play = "attack";
    d->debug.play_reason = "forced";
    d->debug.robots = {{3, "attacker", "Attack", Eigen::Vector2d(4.0, 0.0), std::nullopt, {{2.0, 1.0}, {3.0, 0.5}}}};
    d->debug.marks = {{soccer::MarkDebug::Kind::PassCut, 2, {1.0, -0.5}, {3.0, 2.0}, {2.0, 0.75}}};
    d->debug.intercepts = {{3, {1.5, -0.5}, 0.4}};
    auto st = std::make_shared<view::ViewStatus>();
    st->source = "replay";
    st->our_color = vision::TeamColor::Blue;
    st->max_robots = 5;
    st->play_lock = "attack";
    st->plays = {"attack", "defend"};
    return {s, d, st, view::Timeline{1.5, 10.0, true, false}};
}

}  // namespace

TEST_GROUP(ViewMessage){};

TEST(ViewMessage, TheSnapshotByItsOwnWalkAndTheDecisionAndSettingsByName) {
    const auto frame = sample_frame();
    const std::string text = view::to_message(frame);
    // The snapshot part is the snapshot's JSON (one walk, one writer), byte for byte.
    CHECK(text.starts_with("{\"snapshot\":" + world::to_json(*frame.snapshot) + ",\"decision\":"));
    const Json m = Json::parse(text);
    LONGS_EQUAL(41, m["snapshot"]["sequence"].get<int>());
    CHECK(m["snapshot"]["detections"]["ours"][0]["theta_rad"] == 0.49);
    const Json& cmd = m["decision"]["commands"][0];
    CHECK(cmd["robot_id"] == 3);
    CHECK(cmd["vx_mps"] == 1.25);
    CHECK(cmd["kick"]["kind"] == "straight");
    CHECK(cmd["kick"]["trigger"] == "when-ball-sensed");
    const Json& debug = m["decision"]["debug"];
    CHECK(debug["play"] == "attack");
    CHECK(debug["robots"][0]["role"] == "attacker");
    CHECK(debug["robots"][0]["target_m"] == Json::array({4, 0}));
    CHECK(debug["robots"][0]["target_heading_rad"].is_null());
    CHECK(debug["robots"][0]["route_m"] == Json::parse("[[2,1],[3,0.5]]"));
    CHECK(debug["marks"][0]["kind"] == "PassCut");
    CHECK(debug["marks"][0]["threat_m"] == Json::array({3, 2}));
    CHECK(debug["intercepts"][0]["meet_m"] == Json::array({1.5, -0.5}));
    const Json& st = m["status"];
    CHECK(st["source"] == "replay");
    CHECK(st["our_color"] == "blue");
    CHECK(st["max_robots"] == 5);
    CHECK(st["play_lock"] == "attack");
    CHECK(st["plays"] == Json::array({"attack", "defend"}));
    CHECK(st["last_refused"] == "");
    CHECK(m["timeline"]["t_s"] == 1.5);
    CHECK(m["timeline"]["paused"] == true);
}

TEST(ViewMessage, WhatIsNotThereIsNull) {
    auto frame = sample_frame();
    frame.decision.reset();
    frame.snapshot.reset();
    frame.timeline.reset();
    const Json m = Json::parse(view::to_message(frame));
    CHECK(m["snapshot"].is_null());
    CHECK(m["decision"].is_null());
    CHECK(m["timeline"].is_null());
    CHECK(m["status"]["source"] == "replay");
}
