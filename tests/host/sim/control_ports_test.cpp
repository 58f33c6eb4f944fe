// Other teams' software on the simulator, end to end over UDP on loopback: datagrams
// built by field number go to the control ports, the robots' firmware runs the commands
// (through the shared codec and the modem) and the physics moves them; the simulation
// protocol's answers come back to the sender. And rd's own grsim:/simctl: transports
// driving this simulator as they would drive grSim or ER-Force's.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <thread>

#include "rd/codec/command_frame.hpp"
#include "rd/perception/pipeline.hpp"
#include "rd/perception/simulator_feedback.hpp"
#include "rd/radio/open.hpp"
#include "rd/sim/control_ports.hpp"
#include "rd/sim/match.hpp"
#include "rd/sim/scripted_opponent.hpp"
#include "ssl_samples.hpp"
#include "wire.hpp"
#include "wire_reader.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

namespace {

using namespace rd;
using rd::testkit::text;
using rd::testkit::Wire;
using rd::testkit::WireMessage;
using sim::TeamColor;

// Another team's program: a UDP socket on loopback.
class Client {
   public:
    Client() {
        fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        (void)::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    }
    ~Client() { ::close(fd_); }
    [[nodiscard]] std::uint16_t port() const {
        sockaddr_in a{};
        socklen_t n = sizeof a;
        (void)::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &n);
        return ntohs(a.sin_port);
    }
    Client(const Client&) = delete;
    Client& operator=(const Client&) = delete;
    void send(std::uint16_t port, const std::vector<std::uint8_t>& bytes) const {
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(port);
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        (void)::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof a);
    }
    std::vector<std::uint8_t> receive(int wait_ms) const {
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, wait_ms) <= 0) return {};
        std::vector<std::uint8_t> out(65536);
        const ssize_t n = ::recv(fd_, out.data(), out.size(), 0);
        out.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
        return out;
    }

   private:
    int fd_ = -1;
};

// The simulated field with its robots spread out, the control ports on free ports.
struct Field {
    explicit Field(std::array<bool, 2> external, sim::ControlPortsConfig config = {"127.0.0.1", 0, 0, 0, 0})
        : world(sim::WorldConfig{}), driver(world, external) {
        for (const TeamColor team : {TeamColor::Yellow, TeamColor::Blue})
            for (std::size_t id = 0; id < world.robots_per_team(); ++id)
                world.place_robot(team, id,
                                  {team == TeamColor::Yellow ? 1.0 : -1.0, -2.0 + 0.8 * static_cast<double>(id)}, 0.0);
        world.physics().place_ball({-3.0, 2.5, 0.0}, {0.0, 0.0, 0.0});
        world.power_on();
        auto p = sim::ControlPorts::open(config, driver);
        CHECK_TRUE(p.ok());
        ports = std::move(p.value());
        run_ms(100);
    }
    // Steps the field, the ports read once a millisecond; a datagram on loopback can take
    // a moment to be readable, so the first step waits for it.
    void run_ms(int ms) {
        std::vector<sim::KickRecord> kicks;
        for (int i = 0; i < ms; ++i) {
            ports->poll();
            world.step_ms();
            world.take_kicks(kicks);
            ports->send_status(kicks);
        }
    }
    // Reads until `datagrams` more have come in (waiting up to 50 ms for them).
    void settle(std::uint64_t datagrams = 1) {
        const auto count = [&] {
            const auto& s = ports->stats();
            return s.grsim_packets + s.robot_controls + s.simulator_commands;
        };
        for (int i = 0; i < 50 && count() < seen + datagrams; ++i) {
            ::usleep(1000);
            ports->poll();
        }
        seen = count();
    }

    sim::SimWorld world;
    sim::RemoteDriver driver;
    std::unique_ptr<sim::ControlPorts> ports;
    std::uint64_t seen = 0;
};

std::uint16_t port(const Field& f, sim::ControlPort which) { return f.ports->port(which); }

std::vector<std::uint8_t> grsim_forward(std::uint32_t id, bool yellow, float forward, float kick_mps = 0.0f) {
    Wire r;
    r.varint(1, id).f32(2, kick_mps).f32(3, 0).f32(4, forward).f32(5, 0).f32(6, 0).boolean(7, false).boolean(8, false);
    Wire commands;
    commands.f64(1, 0.0).boolean(2, yellow).message(3, r);
    return Wire().message(1, commands).bytes();
}

std::vector<std::uint8_t> robot_control_local(std::uint32_t id, float forward, float left) {
    Wire local;
    local.f32(1, forward).f32(2, left).f32(3, 0.0f);
    Wire c;
    c.varint(1, id).message(2, Wire().message(2, local)).f32(5, 0.0f);
    return Wire().message(1, c).bytes();
}

}  // namespace

TEST_GROUP(ControlPorts){};

TEST(ControlPorts, GrsimReplacementMovesTheBall) {
    Field f({false, false});
    Client client;
    Wire ball;
    ball.f64(1, 1.2).f64(2, -0.8).f64(3, 0.0).f64(4, 0.0);
    client.send(port(f, sim::ControlPort::Grsim), Wire().message(2, Wire().message(1, ball)).bytes());
    f.settle();
    f.run_ms(5);
    const auto b = f.world.physics().ball();
    DOUBLES_EQUAL(1.2, b.pos_m.x(), 0.01);
    DOUBLES_EQUAL(-0.8, b.pos_m.y(), 0.01);
    LONGS_EQUAL(1, f.driver.stats().teleports);
}

TEST(ControlPorts, GrsimCommandDrivesAnExternalRobotThroughItsFirmware) {
    Field f({true, false});  // yellow external
    Client client;
    const auto start = f.world.robot_state(TeamColor::Yellow, 2).pos_m;
    for (int frame = 0; frame < 90; ++frame) {  // 1.5 s of commands at 60 Hz
        client.send(port(f, sim::ControlPort::Grsim), grsim_forward(2, true, 1.0f));
        f.settle();
        f.run_ms(16);
    }
    const auto s = f.world.robot_state(TeamColor::Yellow, 2);
    // Facing +x: forward is +x. The firmware's control takes about 0.5 s to reach 1 m/s.
    CHECK(s.pos_m.x() - start.x() > 0.8);
    DOUBLES_EQUAL(start.y(), s.pos_m.y(), 0.1);
    DOUBLES_EQUAL(1.0, s.vel_mps.x(), 0.15);
    const auto& link = f.world.robot(TeamColor::Yellow, 2).firmware().link().status();
    CHECK(link.counters.accepted >= 85);  // the firmware took the commands as its own
    LONGS_EQUAL(0, link.counters.stale);
    // Nobody else moved.
    CHECK(f.world.robot_state(TeamColor::Yellow, 3).vel_mps.norm() < 0.05);
    // Commands stop: the firmware's failsafe brakes the robot.
    f.run_ms(1000);
    CHECK(f.world.robot_state(TeamColor::Yellow, 2).vel_mps.norm() < 0.05);
}

// grSim's robot status: yellow robot 2 drives onto the ball with its kicker armed. The
// sender hears, on its yellow status port, the infrared coming on, the straight kick, and
// the infrared going off; only robots that changed, nothing on the blue port.
TEST(ControlPorts, GrsimRobotStatusTellsTheSenderOfInfraredAndKicks) {
    Client client;  // sends the commands and listens on the yellow status port
    const Client blue;
    Field f({true, false}, {"127.0.0.1", 0, 0, 0, 0, blue.port(), client.port()});
    const auto robot = f.world.robot_state(TeamColor::Yellow, 2).pos_m;
    f.world.physics().place_ball({robot.x() + 0.35, robot.y(), 0.0}, {0.0, 0.0, 0.0});
    struct Seen {
        std::uint64_t id;
        bool infrared, flat, chip;
    };
    std::vector<Seen> seen;
    std::size_t messages = 0;
    const auto hear = [&](int wait_ms) {
        for (auto bytes = client.receive(wait_ms); !bytes.empty(); bytes = client.receive(5)) {
            const WireMessage m(bytes);
            CHECK_TRUE(m.ok());
            ++messages;
            for (const auto& r : m.all(1)) {
                const WireMessage s(r.bytes);
                CHECK_TRUE(s.ok() && s.field(1) && s.field(2) && s.field(3) && s.field(4));
                seen.push_back(
                    {s.field(1)->value, s.field(2)->value != 0, s.field(3)->value != 0, s.field(4)->value != 0});
            }
        }
    };
    for (int frame = 0; frame < 120 && f.world.physics().ball().vel_mps.norm() < 1.0; ++frame) {
        client.send(port(f, sim::ControlPort::Grsim), grsim_forward(2, true, 0.5f, 3.0f));
        f.settle();
        f.run_ms(16);
        hear(5);
    }
    f.run_ms(100);
    hear(20);
    CHECK(f.world.physics().ball().vel_mps.norm() > 1.0);  // it was kicked
    CHECK(messages >= 3);
    for (const Seen& s : seen) LONGS_EQUAL(2, s.id);  // nobody else changed
    const auto at = [&](auto pred) { return std::find_if(seen.begin(), seen.end(), pred) - seen.begin(); };
    const auto ir_on = at([](const Seen& s) { return s.infrared; });
    const auto kick = at([](const Seen& s) { return s.flat; });
    const auto ir_off = at([&](const Seen& s) { return !s.infrared && !s.flat && &s - seen.data() > kick; });
    CHECK(ir_on < static_cast<std::ptrdiff_t>(seen.size()));
    CHECK(kick < static_cast<std::ptrdiff_t>(seen.size()));
    CHECK(ir_off < static_cast<std::ptrdiff_t>(seen.size()));
    CHECK(ir_on <= kick);
    CHECK(kick < ir_off);
    for (const Seen& s : seen) CHECK_FALSE(s.chip);
    CHECK(blue.receive(0).empty());  // blue's robots did nothing: no status on its port
    CHECK(f.ports->stats().grsim_status >= 3);
}

TEST(ControlPorts, GrsimCommandsForOurOwnTeamAreRefused) {
    Field f({true, false});
    Client client;
    client.send(port(f, sim::ControlPort::Grsim), grsim_forward(1, false, 1.0f));  // blue: rd's host plays it
    f.settle();
    f.run_ms(200);
    CHECK(f.world.robot_state(TeamColor::Blue, 1).vel_mps.norm() < 0.01);
    LONGS_EQUAL(1, f.driver.stats().refused);
    const auto notice = f.ports->take_notice();
    CHECK(notice && notice->find("NOT_EXTERNAL") != std::string::npos);
}

TEST(ControlPorts, RobotControlMovesABlueRobotAndIsAnswered) {
    Field f({false, true});  // blue external
    Client client;
    const auto start = f.world.robot_state(TeamColor::Blue, 0).pos_m;
    std::vector<std::uint8_t> answer;
    for (int frame = 0; frame < 60; ++frame) {
        client.send(port(f, sim::ControlPort::Blue), robot_control_local(0, 0.0f, -1.0f));  // to its right
        f.settle();
        f.run_ms(16);
        if (frame == 0) answer = client.receive(500);
    }
    const auto s = f.world.robot_state(TeamColor::Blue, 0);
    CHECK(start.y() - s.pos_m.y() > 0.5);  // facing +x, right is -y
    DOUBLES_EQUAL(start.x(), s.pos_m.x(), 0.1);
    const WireMessage m(answer);
    CHECK_TRUE(m.ok());
    LONGS_EQUAL(0, m.all(1).size());  // no errors
    const WireMessage feedback = m.message(2);
    CHECK_TRUE(feedback.ok());
    LONGS_EQUAL(0, feedback.field(1)->value);  // robot 0
    LONGS_EQUAL(0, feedback.field(2)->value);  // the ball is far away
    // The yellow port refuses: yellow is not external here.
    const Client other;
    other.send(port(f, sim::ControlPort::Yellow), robot_control_local(1, 1.0f, 0.0f));
    f.settle();
    const WireMessage refused(other.receive(500));
    const WireMessage error = refused.message(1);
    CHECK_TRUE(error.ok());
    STRCMP_EQUAL("NOT_EXTERNAL", text(error, 1).c_str());
}

TEST(ControlPorts, WheelSpeedsTurnTheRobot) {
    Field f({false, true});
    Client client;
    Wire wheels;  // every wheel 0.3 m/s along the floor: a turn on the spot
    wheels.f32(1, 0.3f).f32(2, 0.3f).f32(3, 0.3f).f32(4, 0.3f);
    Wire c;
    c.varint(1, 0).message(2, Wire().message(1, wheels));
    for (int frame = 0; frame < 30; ++frame) {
        client.send(port(f, sim::ControlPort::Blue), Wire().message(1, c).bytes());
        f.settle();
        f.run_ms(16);
    }
    const auto s = f.world.robot_state(TeamColor::Blue, 0);
    DOUBLES_EQUAL(0.3 / 0.078, s.omega_radps, 0.6);  // v / R of our wheels, counter-clockwise
    CHECK(s.vel_mps.norm() < 0.1);
}

TEST(ControlPorts, SimulatorCommandTeleportsAndSetsTheSpeed) {
    Field f({false, false});
    Client client;
    Wire id;
    id.varint(1, 4).varint(2, 1);  // yellow 4
    Wire robot;
    robot.message(1, id).f32(2, -1.0f).f32(3, -1.5f).f32(4, 1.0f);
    Wire ball;
    ball.f32(1, 2.0f).f32(2, 1.0f).f32(3, 0.0f).f32(4, 0.0f).f32(5, 0.0f);
    Wire control;
    control.message(1, ball).message(2, robot).f32(3, 4.0f);
    client.send(port(f, sim::ControlPort::Simulator), Wire().message(1, control).bytes());
    f.settle();
    const WireMessage answer(client.receive(500));
    CHECK_TRUE(answer.ok());
    LONGS_EQUAL(0, answer.fields().size());  // no errors
    f.run_ms(2);
    const auto s = f.world.robot_state(TeamColor::Yellow, 4);
    DOUBLES_EQUAL(-1.0, s.pos_m.x(), 0.01);
    DOUBLES_EQUAL(-1.5, s.pos_m.y(), 0.01);
    DOUBLES_EQUAL(1.0, s.theta_rad, 0.01);
    DOUBLES_EQUAL(2.0, f.world.physics().ball().pos_m.x(), 0.01);
    DOUBLES_EQUAL(4.0, *f.ports->take_speed(), 0.0);
    CHECK_FALSE(f.ports->take_speed().has_value());
    // A robot the field does not have: an error in the answer.
    Wire ghost_id;
    ghost_id.varint(1, 11).varint(2, 2);
    client.send(port(f, sim::ControlPort::Simulator),
                Wire().message(1, Wire().message(2, Wire().message(1, ghost_id).f32(2, 0.0f))).bytes());
    f.settle();
    const WireMessage refused(client.receive(500));
    const WireMessage error = refused.message(1);
    STRCMP_EQUAL("UNKNOWN_ROBOT", text(error, 1).c_str());
    // Bytes that are no SimulatorCommand: a DECODE error, counted.
    client.send(port(f, sim::ControlPort::Simulator), {0xff, 0xff, 0xff});
    f.settle();
    const WireMessage junk(client.receive(500));
    STRCMP_EQUAL("DECODE", text(junk.message(1), 1).c_str());
    LONGS_EQUAL(1, f.ports->stats().malformed);
}

// rd's transports as another team's program would use them against grSim: the command
// frames our loop sends, through grsim: and simctl:, into this simulator.
TEST(ControlPorts, OurGrsimAndSimctlTransportsDriveTheSimulator) {
    Field f({true, true});
    auto grsim =
        radio::open_radio("grsim:127.0.0.1:" + std::to_string(port(f, sim::ControlPort::Grsim)) + "?team=yellow");
    auto simctl =
        radio::open_radio("simctl:127.0.0.1:" + std::to_string(port(f, sim::ControlPort::Blue)) + "?team=blue");
    CHECK_TRUE(grsim.ok());
    CHECK_TRUE(simctl.ok());
    codec::CommandFrame frame;
    frame.robot_count = 1;
    frame.robots[0].robot_id = 3;
    frame.robots[0].vx_mps = 1.0f;
    std::array<std::uint8_t, codec::kMaxCommandFrameBytes> bytes{};
    radio::RadioEvents events;
    const auto y0 = f.world.robot_state(TeamColor::Yellow, 3).pos_m;
    const auto b0 = f.world.robot_state(TeamColor::Blue, 3).pos_m;
    for (int i = 0; i < 30; ++i) {
        frame.sequence = static_cast<std::uint16_t>(i);
        const auto e = codec::encode_command(frame, bytes);
        for (auto* r : {grsim.value().get(), simctl.value().get()}) {
            (void)r->send_command(std::span(bytes).first(e.size));
            CHECK_TRUE(r->poll(f.world.now_ns(), 0, events).ok());
        }
        f.settle(2);
        f.run_ms(16);
    }
    CHECK(f.world.robot_state(TeamColor::Yellow, 3).pos_m.x() - y0.x() > 0.25);
    CHECK(f.world.robot_state(TeamColor::Blue, 3).pos_m.x() - b0.x() > 0.25);
    LONGS_EQUAL(30, grsim.value()->stats().delivered);
    // simctl: read the answers (RobotControlResponse, no errors), each with the feedback
    // on the robot commanded: blue 3, the ball far from it.
    for (int i = 0; i < 5; ++i) (void)simctl.value()->poll(f.world.now_ns(), 5, events);
    CHECK(simctl.value()->stats().replies_accepted > 0);
    CHECK(events.notices.empty());
    std::size_t feedback = 0;
    for (const radio::ReceivedFrame& fr : events.frames) {
        CHECK(fr.origin == radio::FrameOrigin::RobotFeedback);
        const auto reports = perception::decode_robot_feedback(fr.bytes);
        CHECK_TRUE(reports.ok());
        LONGS_EQUAL(1, reports.value().size());
        LONGS_EQUAL(3, reports.value()[0].robot_id);
        CHECK_FALSE(*reports.value()[0].ball_contact);
        ++feedback;
    }
    LONGS_EQUAL(simctl.value()->stats().replies_accepted, feedback);
}

// rd on this simulator as on grSim, end to end over UDP: our grsim: transport drives
// yellow robot 2 onto the ball with a straight kick armed, and listens where grSim sends
// the robot status. What it hears (the ball on the robot, the kick, the ball gone) goes
// through the decoder and the pipeline into a snapshot's telemetry of robot 2, as the
// simulator's; robots that did nothing are not reported, so not in it.
TEST(ControlPorts, OurGrsimTransportHearsTheRobotStatusIntoTheSnapshot) {
    const std::uint16_t status_port = [] {  // a free one, for the transport to listen on
        const Client probe;
        return probe.port();
    }();
    Field f({true, false}, {"127.0.0.1", 0, 0, 0, 0, 0, status_port});
    auto grsim = radio::open_radio("grsim:127.0.0.1:" + std::to_string(port(f, sim::ControlPort::Grsim)) +
                                   "?team=yellow&status-port=" + std::to_string(status_port));
    CHECK_TRUE(grsim.ok());
    const auto robot = f.world.robot_state(TeamColor::Yellow, 2).pos_m;
    f.world.physics().place_ball({robot.x() + 0.35, robot.y(), 0.0}, {0.0, 0.0, 0.0});
    codec::CommandFrame frame;
    frame.robot_count = 1;
    frame.robots[0].robot_id = 2;
    frame.robots[0].vx_mps = 0.5f;
    frame.robots[0].kick = {codec::KickKind::Straight, 3.0f, codec::KickTrigger::WhenBallSensed, 0.25f};
    std::array<std::uint8_t, codec::kMaxCommandFrameBytes> bytes{};
    perception::PipelineConfig pc;
    pc.our_color = vision::TeamColor::Yellow;
    perception::Pipeline pipeline(pc);
    radio::RadioEvents events;
    bool heard_contact = false;
    bool heard_kick = false;
    const auto hear = [&] {
        for (const radio::ReceivedFrame& fr : events.frames) {
            CHECK(fr.origin == radio::FrameOrigin::GrsimStatus);
            const auto reports = perception::decode_grsim_status(fr.bytes);
            CHECK_TRUE(reports.ok());
            for (const auto& r : reports.value()) {
                LONGS_EQUAL(2, r.robot_id);
                heard_contact = heard_contact || *r.ball_contact;
                heard_kick = heard_kick || r.kick == codec::KickKind::Straight;
            }
            pipeline.on_simulator_reports(fr.at_ns, reports.value());
        }
        events.frames.clear();
    };
    for (int i = 0; i < 120 && f.world.physics().ball().vel_mps.norm() < 1.0; ++i) {
        frame.sequence = static_cast<std::uint16_t>(i);
        const auto e = codec::encode_command(frame, bytes);
        (void)grsim.value()->send_command(std::span(bytes).first(e.size));
        CHECK_TRUE(grsim.value()->poll(f.world.now_ns(), 0, events).ok());
        f.settle();
        f.run_ms(16);
        CHECK_TRUE(grsim.value()->poll(f.world.now_ns(), 2, events).ok());
        hear();
    }
    CHECK(f.world.physics().ball().vel_mps.norm() > 1.0);  // it was kicked
    f.run_ms(200);
    for (int i = 0; i < 5; ++i) CHECK_TRUE(grsim.value()->poll(f.world.now_ns(), 5, events).ok());
    hear();
    CHECK_TRUE(heard_contact);
    CHECK_TRUE(heard_kick);
    LONGS_EQUAL(0, grsim.value()->stats().receive_errors);
    const auto snapshot = pipeline.on_vision(
        f.world.now_ns(), Wire().message(1, testkit::ssl::detection_frame(0, 1.0, 0.f, 0.f)).bytes());
    CHECK_TRUE(snapshot != nullptr);
    LONGS_EQUAL(1, snapshot->telemetry.size());
    const world::RobotTelemetry& t = snapshot->telemetry[0];
    LONGS_EQUAL(2, t.id);
    CHECK(t.source == world::TelemetrySource::Simulator);
    CHECK_FALSE(*t.ball_sensed);  // kicked away
    CHECK_TRUE(t.last_kick.has_value());
    CHECK(t.last_kick->kind == codec::KickKind::Straight);
    CHECK_FALSE(t.capacitor_V.has_value());
}

// A whole match with blue left to another program: no host of ours for blue, its robots
// driven through the grSim port while the match runs (as fast as it goes), ours played.
TEST(ControlPorts, ExternalOpponentInAMatch) {
    sim::MatchConfig mc;
    mc.duration_s = 12.0;
    mc.game = sim::game_for_duration(mc.duration_s);
    mc.external = {false, true};
    mc.control_ports = sim::ControlPortsConfig{"127.0.0.1", 0, 0, 0, 0};
    std::array<sim::TeamSetup, 2> setups;
    for (const TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
        setups[static_cast<std::size_t>(team)].host.team.color = team;
        setups[static_cast<std::size_t>(team)].controller = std::make_unique<sim::ScriptedOpponent>();
    }
    auto match = sim::Match::create(mc, std::move(setups), TeamColor::Yellow);
    CHECK_TRUE(match.ok());
    const std::uint16_t grsim = match.value()->control_ports()->port(sim::ControlPort::Grsim);
    // Blue robot 2 turns on the spot, as long as the match lasts. The packet and the socket
    // are made here: the other thread must not allocate (CppUTest's leak detector is not
    // thread-safe).
    Wire turn;
    turn.varint(1, 2).f32(2, 0).f32(3, 0).f32(4, 0).f32(5, 0).f32(6, 3.0f).boolean(7, false).boolean(8, false);
    const std::vector<std::uint8_t> packet =
        Wire().message(1, Wire().f64(1, 0.0).boolean(2, false).message(3, turn)).bytes();
    const Client client;
    std::atomic<bool> done{false};
    std::thread other_team([&] {
        while (!done.load()) {
            client.send(grsim, packet);
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
    });
    auto result = match.value()->run();
    done.store(true);
    other_team.join();
    CHECK_TRUE(result.ok());
    const sim::MatchResult& r = result.value();
    CHECK(r.simulated_s >= 12.0);
    CHECK(r.control.grsim_packets > 0);
    CHECK(r.remote.commands > 0);
    LONGS_EQUAL(0, r.remote.refused);
    LONGS_EQUAL(0, r.snapshots[static_cast<std::size_t>(TeamColor::Blue)]);  // no host of ours for blue
    CHECK(r.snapshots[static_cast<std::size_t>(TeamColor::Yellow)] > 600);   // ours played (60 Hz)
    const auto& link = match.value()->world().robot(TeamColor::Blue, 2).firmware().link().status();
    CHECK(link.counters.accepted > 0);
    LONGS_EQUAL(0, link.counters.stale);
}
