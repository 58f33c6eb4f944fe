// The grSim and SSL simulation protocol decoders on bytes built by field number (not by
// our .proto files), and the simulator's answers read back the same way.
#include <cmath>
#include <limits>
#include <numbers>

#include "rd/sim/grsim_decoder.hpp"
#include "rd/sim/sim_protocol.hpp"
#include "wire.hpp"
#include "wire_reader.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

namespace {

using namespace rd;
using rd::testkit::text;
using rd::testkit::Wire;
using rd::testkit::WireMessage;

// grSim_Robot_Command with its eight required fields.
Wire grsim_robot(std::uint32_t id, float kx, float kz, float vt, float vn, float va, bool spinner, bool wheels) {
    Wire w;
    w.varint(1, id).f32(2, kx).f32(3, kz).f32(4, vt).f32(5, vn).f32(6, va).boolean(7, spinner).boolean(8, wheels);
    return w;
}

std::vector<std::uint8_t> grsim_commands(bool yellow, const std::vector<Wire>& robots) {
    Wire commands;
    commands.f64(1, 12.5).boolean(2, yellow);
    for (const Wire& r : robots) commands.message(3, r);
    return Wire().message(1, commands).bytes();
}

}  // namespace

TEST_GROUP(RemoteDecoders){};

TEST(RemoteDecoders, GrsimCommandsAreLocalVelocitiesKicksAndDribbler) {
    const auto bytes = grsim_commands(true, {grsim_robot(3, 2.5f, 0.0f, 1.0f, -0.5f, 2.0f, true, false),
                                             grsim_robot(4, 3.0f, 4.0f, 0.0f, 0.0f, 0.0f, false, false)});
    auto p = sim::decode_grsim_packet(bytes);
    CHECK_TRUE(p.ok());
    LONGS_EQUAL(2, p.value().commands.size());
    const sim::RemoteCommand& a = p.value().commands[0];
    CHECK(a.team == sim::TeamColor::Yellow);
    LONGS_EQUAL(3, a.id);
    const auto& v = std::get<sim::LocalVelocity>(a.move);
    DOUBLES_EQUAL(1.0, v.forward_mps, 1e-6);
    DOUBLES_EQUAL(-0.5, v.left_mps, 1e-6);
    DOUBLES_EQUAL(2.0, v.angular_radps, 1e-6);
    DOUBLES_EQUAL(2.5, a.kick_speed_mps, 1e-6);
    CHECK_FALSE(a.chip);
    DOUBLES_EQUAL(sim::kSpinnerOnRadps, a.dribbler_radps, 0.0);
    const sim::RemoteCommand& b = p.value().commands[1];
    CHECK_TRUE(b.chip);  // kickspeedz > 0
    DOUBLES_EQUAL(5.0, b.kick_speed_mps, 1e-6);
    DOUBLES_EQUAL(0.0, b.dribbler_radps, 0.0);
    CHECK_FALSE(p.value().ball.has_value());
}

TEST(RemoteDecoders, GrsimWheelSpeedsInGrsimsOrder) {
    Wire r = grsim_robot(0, 0, 0, 9.0f, 9.0f, 9.0f, false, true);
    r.f32(9, 1.0f).f32(10, 2.0f).f32(11, 3.0f).f32(12, 4.0f);
    auto p = sim::decode_grsim_packet(grsim_commands(false, {r}));
    CHECK_TRUE(p.ok());
    CHECK(p.value().commands[0].team == sim::TeamColor::Blue);
    const auto& w = std::get<sim::WheelVelocity>(p.value().commands[0].move);
    CHECK(w.unit == sim::WheelUnit::WheelRadps);
    DOUBLES_EQUAL(1.0, w.speeds[0], 0.0);  // wheel1: front-left
    DOUBLES_EQUAL(4.0, w.speeds[3], 0.0);  // wheel4: front-right
}

TEST(RemoteDecoders, GrsimReplacementMovesBallAndRobots) {
    Wire ball;
    ball.f64(1, 1.5).f64(2, -0.75).f64(3, 2.0);  // no vy: unchanged
    Wire robot;
    robot.f64(1, -2.0).f64(2, 1.0).f64(3, 90.0).varint(4, 5).boolean(5, false).boolean(6, true);
    Wire replacement;
    replacement.message(1, ball).message(2, robot);
    auto p = sim::decode_grsim_packet(Wire().message(2, replacement).bytes());
    CHECK_TRUE(p.ok());
    const sim::BallTeleport& b = *p.value().ball;
    DOUBLES_EQUAL(1.5, *b.x_m, 0.0);
    DOUBLES_EQUAL(-0.75, *b.y_m, 0.0);
    DOUBLES_EQUAL(2.0, *b.vx_mps, 0.0);
    CHECK_FALSE(b.vy_mps.has_value());
    LONGS_EQUAL(1, p.value().robots.size());
    const sim::RobotTeleport& t = p.value().robots[0];
    CHECK(t.team == sim::TeamColor::Blue);
    LONGS_EQUAL(5, t.id);
    DOUBLES_EQUAL(std::numbers::pi / 2, *t.orientation_rad, 1e-12);  // dir is in degrees
    CHECK_TRUE(*t.present);
}

TEST(RemoteDecoders, GrsimRefusesBrokenPackets) {
    Wire missing;  // no wheelsspeed (field 8, required)
    missing.varint(1, 1).f32(2, 0).f32(3, 0).f32(4, 0).f32(5, 0).f32(6, 0).boolean(7, false);
    auto m = sim::decode_grsim_packet(grsim_commands(true, {missing}));
    CHECK(!m.ok() && m.error() == sim::RemoteDecodeError::Malformed);
    auto id = sim::decode_grsim_packet(grsim_commands(true, {grsim_robot(16, 0, 0, 0, 0, 0, false, false)}));
    CHECK(!id.ok() && id.error() == sim::RemoteDecodeError::BadValue);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    auto n = sim::decode_grsim_packet(grsim_commands(true, {grsim_robot(1, 0, 0, nan, 0, 0, false, false)}));
    CHECK(!n.ok() && n.error() == sim::RemoteDecodeError::BadValue);
    Wire far;
    far.f64(1, 25.0);
    auto f = sim::decode_grsim_packet(Wire().message(2, Wire().message(1, far)).bytes());
    CHECK(!f.ok() && f.message().find("20 m") != std::string::npos);
    const std::vector<std::uint8_t> junk{0x0a, 0x05, 0x01};  // a length past the end
    CHECK_FALSE(sim::decode_grsim_packet(junk).ok());
}

TEST(RemoteDecoders, RobotControlMovesKicksAndDribbles) {
    Wire local;
    local.f32(1, 0.8f).f32(2, -0.2f).f32(3, 1.5f);
    Wire a;
    a.varint(1, 2).message(2, Wire().message(2, local)).f32(3, 4.0f).f32(4, 45.0f).f32(5, 1000.0f);
    Wire wheels;
    wheels.f32(1, 0.1f).f32(2, 0.2f).f32(3, 0.3f).f32(4, 0.4f);
    Wire b;
    b.varint(1, 7).message(2, Wire().message(1, wheels)).f32(3, 3.0f);
    Wire global;
    global.f32(1, 1.0f).f32(2, 2.0f).f32(3, -1.0f);
    Wire c;
    c.varint(1, 9).message(2, Wire().message(3, global));
    Wire still;
    still.varint(1, 1);
    auto r = sim::decode_robot_control(Wire().message(1, a).message(1, b).message(1, c).message(1, still).bytes(),
                                       sim::TeamColor::Blue);
    CHECK_TRUE(r.ok());
    LONGS_EQUAL(4, r.value().size());
    const sim::RemoteCommand& ca = r.value()[0];
    CHECK(ca.team == sim::TeamColor::Blue);
    LONGS_EQUAL(2, ca.id);
    DOUBLES_EQUAL(0.8, std::get<sim::LocalVelocity>(ca.move).forward_mps, 1e-6);
    CHECK_TRUE(ca.chip);  // kick_angle > 0
    DOUBLES_EQUAL(4.0, ca.kick_speed_mps, 1e-6);
    DOUBLES_EQUAL(1000.0 * 2.0 * std::numbers::pi / 60.0, ca.dribbler_radps, 1e-3);  // rpm
    const auto& w = std::get<sim::WheelVelocity>(r.value()[1].move);
    CHECK(w.unit == sim::WheelUnit::FloorMps);
    DOUBLES_EQUAL(0.4, w.speeds[0], 1e-6);  // front_left is field 4
    DOUBLES_EQUAL(0.3, w.speeds[1], 1e-6);  // back_left 3
    DOUBLES_EQUAL(0.2, w.speeds[2], 1e-6);  // back_right 2
    DOUBLES_EQUAL(0.1, w.speeds[3], 1e-6);  // front_right 1
    CHECK_FALSE(r.value()[1].chip);         // kick_angle unset: straight
    const auto& g = std::get<sim::GlobalVelocity>(r.value()[2].move);
    DOUBLES_EQUAL(2.0, g.y_mps, 1e-6);
    const auto& s = std::get<sim::LocalVelocity>(r.value()[3].move);
    DOUBLES_EQUAL(0.0, s.forward_mps + s.left_mps + s.angular_radps, 0.0);
}

TEST(RemoteDecoders, RobotControlRefusesBrokenCommands) {
    Wire no_id;
    no_id.f32(3, 1.0f);
    CHECK_FALSE(sim::decode_robot_control(Wire().message(1, no_id).bytes(), sim::TeamColor::Blue).ok());
    Wire high;
    high.varint(1, 99);
    auto h = sim::decode_robot_control(Wire().message(1, high).bytes(), sim::TeamColor::Yellow);
    CHECK(!h.ok() && h.error() == sim::RemoteDecodeError::BadValue);
    Wire inf;
    inf.varint(1, 1).f32(5, std::numeric_limits<float>::infinity());
    CHECK_FALSE(sim::decode_robot_control(Wire().message(1, inf).bytes(), sim::TeamColor::Yellow).ok());
}

TEST(RemoteDecoders, SimulatorCommandTeleportsAndSpeed) {
    Wire ball;
    ball.f32(1, 0.5f).f32(2, -1.0f).f32(4, 3.0f).boolean(8, true);
    Wire id;
    id.varint(1, 3).varint(2, 2);  // BLUE
    Wire robot;
    robot.message(1, id).f32(2, 1.0f).f32(3, 2.0f).f32(4, 1.25f).f32(5, 0.5f);
    Wire control;
    control.message(1, ball).message(2, robot).f32(3, 2.0f);
    Wire config;
    config.varint(4, 10020);  // vision_port
    auto r = sim::decode_simulator_command(Wire().message(1, control).message(2, config).bytes());
    CHECK_TRUE(r.ok());
    const sim::SimulatorRequest& q = r.value();
    DOUBLES_EQUAL(0.5, *q.ball->x_m, 1e-6);
    DOUBLES_EQUAL(3.0, *q.ball->vx_mps, 1e-6);
    CHECK_FALSE(q.ball->z_m.has_value());
    CHECK_TRUE(q.ball->roll);
    LONGS_EQUAL(1, q.robots.size());
    CHECK(q.robots[0].team == sim::TeamColor::Blue);
    LONGS_EQUAL(3, q.robots[0].id);
    DOUBLES_EQUAL(1.25, *q.robots[0].orientation_rad, 1e-6);
    DOUBLES_EQUAL(0.5, q.robots[0].vx_mps, 1e-6);
    DOUBLES_EQUAL(2.0, *q.speed, 0.0);
    LONGS_EQUAL(1, q.unsupported.size());
    CHECK(q.unsupported[0].message.find("vision_port") != std::string::npos);

    Wire no_team;
    no_team.message(1, Wire().varint(1, 3));
    auto t = sim::decode_simulator_command(Wire().message(1, Wire().message(2, no_team)).bytes());
    CHECK(!t.ok() && t.message().find("team") != std::string::npos);
    auto s = sim::decode_simulator_command(Wire().message(1, Wire().f32(3, -1.0f)).bytes());
    CHECK(!s.ok() && s.message().find("simulation_speed") != std::string::npos);
}

TEST(RemoteDecoders, AnswersByFieldNumber) {
    const auto bytes = sim::encode_robot_control_response({{"UNKNOWN_ROBOT", "blue robot 9"}}, {{4, true}, {5, false}});
    const WireMessage m(bytes);
    CHECK_TRUE(m.ok());
    const WireMessage error = m.message(1);
    CHECK_TRUE(error.ok());
    STRCMP_EQUAL("UNKNOWN_ROBOT", text(error, 1).c_str());
    STRCMP_EQUAL("blue robot 9", text(error, 2).c_str());
    const auto feedback = m.all(2);
    LONGS_EQUAL(2, feedback.size());
    const WireMessage f0(feedback[0].bytes);
    LONGS_EQUAL(4, f0.field(1)->value);
    LONGS_EQUAL(1, f0.field(2)->value);
    const WireMessage s(sim::encode_simulator_response({{"UNSUPPORTED", "x"}, {"DECODE", "y"}}));
    LONGS_EQUAL(2, s.all(1).size());
}
