// grsim: and simctl: as bytes: our command frames turned into grSim's and the SSL
// simulation protocol's messages, read back by field number (not by our .proto files),
// and the radio's behaviour around them (newest frame wins, other frames refused,
// answers' errors as notices).
#include <cmath>
#include <deque>
#include <numbers>

#include "rd/codec/bench_frames.hpp"
#include "rd/radio/simulator_commands.hpp"
#include "rd/radio/simulator_radio.hpp"
#include "wire.hpp"
#include "wire_reader.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

namespace {

using namespace rd;
using rd::testkit::Wire;
using rd::testkit::WireMessage;

codec::CommandFrame two_robots() {
    codec::CommandFrame f;
    f.team_id = 3;
    f.sequence = 7;
    f.robot_count = 2;
    auto& a = f.robots[0];
    a.robot_id = 1;
    a.vx_mps = 1.5f;
    a.vy_mps = -0.25f;
    a.omega_radps = 2.0f;
    a.dribbler_radps = 300.0f;
    a.kick = {codec::KickKind::Straight, 4.0f, codec::KickTrigger::WhenBallSensed, 0.25f};
    auto& b = f.robots[1];
    b.robot_id = 5;
    b.kick = {codec::KickKind::Chip, 2.0f, codec::KickTrigger::Now, 0.25f};
    return f;
}

std::vector<std::uint8_t> encoded(const codec::CommandFrame& f) {
    std::vector<std::uint8_t> out(codec::kMaxCommandFrameBytes);
    out.resize(codec::encode_command(f, out).size);
    return out;
}

class FakeSocket final : public radio::SerialPort {
   public:
    Result<std::size_t, radio::PortError> read(std::span<std::uint8_t> out, int /*wait_ms*/) override {
        if (answers.empty()) return std::size_t{0};
        const auto a = answers.front();
        answers.pop_front();
        std::copy(a.begin(), a.end(), out.begin());
        return a.size();
    }
    Result<Ok, radio::PortError> write(std::span<const std::uint8_t> bytes) override {
        if (refuse) return fail(radio::PortError::NotFound, "fake: refused");
        sent.emplace_back(bytes.begin(), bytes.end());
        return Ok{};
    }
    std::string describe() const override { return "udp:fake"; }

    std::vector<std::vector<std::uint8_t>> sent;
    std::deque<std::vector<std::uint8_t>> answers;
    bool refuse = false;
};

}  // namespace

TEST_GROUP(SimulatorRadio){};

TEST(SimulatorRadio, GrsimPacketByFieldNumber) {
    const auto bytes = radio::grsim_packet(two_robots(), true, 45.0, 12.25);
    const WireMessage packet(bytes);
    CHECK_TRUE(packet.ok());
    const WireMessage commands = packet.message(1);
    CHECK_TRUE(commands.ok());
    DOUBLES_EQUAL(12.25, commands.field(1)->f64(), 0.0);  // timestamp, double
    LONGS_EQUAL(1, commands.field(2)->value);             // isteamyellow
    const auto robots = commands.all(3);
    LONGS_EQUAL(2, robots.size());
    const WireMessage a(robots[0].bytes);
    LONGS_EQUAL(1, a.field(1)->value);
    DOUBLES_EQUAL(4.0, a.field(2)->f32(), 1e-6);  // kickspeedx: straight
    DOUBLES_EQUAL(0.0, a.field(3)->f32(), 0.0);   // kickspeedz
    DOUBLES_EQUAL(1.5, a.field(4)->f32(), 1e-3);  // veltangent (wire precision: 2 mm/s)
    DOUBLES_EQUAL(-0.25, a.field(5)->f32(), 1e-3);
    DOUBLES_EQUAL(2.0, a.field(6)->f32(), 1e-2);
    LONGS_EQUAL(1, a.field(7)->value);  // spinner
    LONGS_EQUAL(0, a.field(8)->value);  // wheelsspeed
    CHECK_FALSE(a.field(9).has_value());
    const WireMessage b(robots[1].bytes);
    LONGS_EQUAL(5, b.field(1)->value);
    DOUBLES_EQUAL(2.0 * std::cos(std::numbers::pi / 4), b.field(2)->f32(), 1e-5);  // a 45 deg chip
    DOUBLES_EQUAL(2.0 * std::sin(std::numbers::pi / 4), b.field(3)->f32(), 1e-5);
    LONGS_EQUAL(0, b.field(7)->value);
    const WireMessage blue(radio::grsim_packet(two_robots(), false, 45.0, 0.0));
    LONGS_EQUAL(0, blue.message(1).field(2)->value);
}

TEST(SimulatorRadio, RobotControlByFieldNumber) {
    const WireMessage control(radio::robot_control(two_robots(), 60.0));
    CHECK_TRUE(control.ok());
    const auto robots = control.all(1);
    LONGS_EQUAL(2, robots.size());
    const WireMessage a(robots[0].bytes);
    LONGS_EQUAL(1, a.field(1)->value);
    const WireMessage local = a.message(2).message(2);  // move_command.local_velocity
    CHECK_TRUE(local.ok());
    DOUBLES_EQUAL(1.5, local.field(1)->f32(), 1e-3);
    DOUBLES_EQUAL(-0.25, local.field(2)->f32(), 1e-3);
    DOUBLES_EQUAL(2.0, local.field(3)->f32(), 1e-2);
    DOUBLES_EQUAL(4.0, a.field(3)->f32(), 1e-6);                                      // kick_speed
    DOUBLES_EQUAL(0.0, a.field(4)->f32(), 0.0);                                       // kick_angle: straight
    DOUBLES_EQUAL(300.0 * 60.0 / (2.0 * std::numbers::pi), a.field(5)->f32(), 0.01);  // dribbler_speed, rpm
    const WireMessage b(robots[1].bytes);
    DOUBLES_EQUAL(2.0, b.field(3)->f32(), 1e-6);
    DOUBLES_EQUAL(60.0, b.field(4)->f32(), 1e-6);  // the chip's angle
    DOUBLES_EQUAL(0.0, b.field(5)->f32(), 0.0);    // dribbler off, still sent
}

TEST(SimulatorRadio, OneDatagramPerFrameTheNewestWins) {
    auto socket = std::make_unique<FakeSocket>();
    FakeSocket& s = *socket;
    radio::SimulatorRadio r(std::move(socket), nullptr, {radio::SimulatorProtocol::Grsim, false, 63.4});
    const radio::SendId first = r.send_command(encoded(two_robots()));
    codec::CommandFrame one = two_robots();
    one.robot_count = 1;
    const radio::SendId second = r.send_command(encoded(one));
    CHECK_FALSE(r.idle());
    radio::RadioEvents events;
    CHECK_TRUE(r.poll(1'000'000'000, 0, events).ok());
    CHECK_TRUE(r.idle());
    LONGS_EQUAL(1, s.sent.size());
    LONGS_EQUAL(1, WireMessage(s.sent[0]).message(1).all(3).size());  // the newer frame's one robot
    LONGS_EQUAL(2, events.sends.size());
    CHECK(events.sends[0].id == first && events.sends[0].outcome == radio::SendOutcome::Replaced);
    CHECK(events.sends[1].id == second && events.sends[1].outcome == radio::SendOutcome::Delivered);
    LONGS_EQUAL(1, r.stats().replaced);
    // A frame that is no command frame: refused as a command error, nothing sent.
    (void)r.send_command(std::vector<std::uint8_t>{1, 2, 3});
    events.clear();
    CHECK_TRUE(r.poll(0, 0, events).ok());
    CHECK(events.sends[0].outcome == radio::SendOutcome::CommandError);
    LONGS_EQUAL(1, s.sent.size());
    // Bench frames mean nothing to a simulator.
    std::array<std::uint8_t, 64> bench{};
    auto sent = r.send(1, bench);
    CHECK_FALSE(sent.ok());
    CHECK(sent.message().find("command frames only") != std::string::npos);
    // Nobody listening: the transport is down, with what to check.
    s.refuse = true;
    (void)r.send_command(encoded(one));
    events.clear();
    auto down = r.poll(0, 0, events);
    CHECK_FALSE(down.ok());
    CHECK(down.message().find("is the simulator running?") != std::string::npos);
}

TEST(SimulatorRadio, SimulationProtocolErrorsBecomeNotices) {
    auto socket = std::make_unique<FakeSocket>();
    FakeSocket& s = *socket;
    radio::SimulatorRadio r(std::move(socket), nullptr, {radio::SimulatorProtocol::SimulationProtocol, true, 63.4});
    Wire error;
    error.string(1, "UNKNOWN_ROBOT").string(2, "yellow robot 9");
    s.answers.push_back(Wire().message(1, error).bytes());
    s.answers.push_back(Wire().message(1, error).bytes());  // the same again: one notice
    radio::RadioEvents events;
    for (int i = 0; i < 3; ++i) CHECK_TRUE(r.poll(0, 0, events).ok());
    LONGS_EQUAL(1, events.notices.size());
    CHECK(events.notices[0].find("UNKNOWN_ROBOT: yellow robot 9") != std::string::npos);
    LONGS_EQUAL(2, r.stats().replies_accepted);
}

// grSim's robot status on the status port: each datagram that is a Robots_Status comes
// out as it came, marked as grSim's, stamped with the poll's time; others are counted and
// dropped, and the radio goes on.
TEST(SimulatorRadio, GrsimRobotStatusComesBackAsItCame) {
    auto socket = std::make_unique<FakeSocket>();
    auto status_socket = std::make_unique<FakeSocket>();
    FakeSocket& status = *status_socket;
    radio::SimulatorRadio r(std::move(socket), std::move(status_socket), {radio::SimulatorProtocol::Grsim, true, 63.4});
    const auto good =
        Wire().message(1, Wire().varint(1, 3).boolean(2, true).boolean(3, false).boolean(4, false)).bytes();
    status.answers.push_back({0xff, 0x01});  // not a Robots_Status
    status.answers.push_back(good);
    status.answers.push_back(Wire().message(1, Wire().varint(1, 3)).bytes());  // its required fields missing
    radio::RadioEvents events;
    CHECK_TRUE(r.poll(5'000, 0, events).ok());
    LONGS_EQUAL(1, events.frames.size());
    CHECK(events.frames[0].origin == radio::FrameOrigin::GrsimStatus);
    CHECK(events.frames[0].bytes == good);
    LONGS_EQUAL(5'000, events.frames[0].at_ns);
    LONGS_EQUAL(2, r.stats().receive_errors);
    LONGS_EQUAL(1, r.stats().frames_received);
    CHECK(r.describe().find("robot status on udp:fake") != std::string::npos);
}

// A RobotControlResponse with feedback comes out too (its errors still notices); one with
// none is no report on any robot.
TEST(SimulatorRadio, SimulationProtocolFeedbackComesBackAsItCame) {
    auto socket = std::make_unique<FakeSocket>();
    FakeSocket& s = *socket;
    radio::SimulatorRadio r(std::move(socket), nullptr, {radio::SimulatorProtocol::SimulationProtocol, false, 63.4});
    const auto feedback = Wire().message(2, Wire().varint(1, 1).boolean(2, true)).bytes();
    s.answers.push_back(feedback);
    s.answers.push_back(Wire().message(1, Wire().string(1, "E").string(2, "m")).bytes());
    s.answers.push_back({0x12, 0x09});  // cut short
    radio::RadioEvents events;
    for (int i = 0; i < 3; ++i) CHECK_TRUE(r.poll(7, 0, events).ok());
    LONGS_EQUAL(1, events.frames.size());
    CHECK(events.frames[0].origin == radio::FrameOrigin::RobotFeedback);
    CHECK(events.frames[0].bytes == feedback);
    LONGS_EQUAL(1, events.notices.size());
    LONGS_EQUAL(1, r.stats().receive_errors);
}
