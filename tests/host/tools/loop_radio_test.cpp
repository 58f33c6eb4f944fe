// The radio in the live host loop: the loop's batches reach simulated robots over the
// Futaba modem protocol (in real time, in this process), each sent batch goes back to the
// pipeline, and the robots' telemetry comes into the world snapshots; a transport that is
// down refuses batches; frames that are not telemetry stay out of the loop.
#include <atomic>
#include <chrono>
#include <optional>
#include <thread>

#include "rd/codec/crc16.hpp"
#include "rd/codec/telemetry_frame.hpp"
#include "rd/loop/host_loop.hpp"
#include "rd/radio/loop_radio.hpp"
#include "rd/radio/modem_radio.hpp"
#include "rd/robot/sim_port.hpp"
#include "rd/vision/encode.hpp"
#include "synthetic.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;

namespace {

constexpr std::uint8_t kTeam = 1;
constexpr std::uint8_t kRobot = 3;

// Robot 3 charges its capacitor and stands still, every tick.
class Charging final : public soccer::Controller {
   public:
    soccer::Decision tick(const world::Snapshot&) override {
        codec::RobotCommand c;
        c.robot_id = kRobot;
        c.charge_enable = true;
        return {{c}, {}};
    }
};

// Robot 3 seen by one camera at 60 Hz, standing at the origin: the packets' order and
// spacing (their receive times are the wall clock's when the test steps them).
std::vector<loop::Packet> still_robot(double seconds) {
    const testkit::Scene still = [](double) {
        testkit::Truth t;
        t.robots.push_back({vision::TeamColor::Yellow, kRobot, {0.0, 0.0}, 0.0});
        return t;
    };
    std::vector<loop::Packet> out;
    for (const auto& m : testkit::observe(still, testkit::single_camera(), {}, 0.0, seconds)) {
        vision::VisionPacket p;
        p.detection = m.frame;
        out.push_back(
            {static_cast<std::int64_t>(m.frame.t_sent_s * 1e9), loop::PacketKind::Vision, vision::encode_vision(p)});
    }
    return out;
}

std::vector<std::uint8_t> telemetry_frame(std::uint8_t robot, float capacitor_V) {
    codec::Telemetry t{};
    t.team_id = kTeam;
    t.robot_id = robot;
    t.battery_V = 15.5f;
    t.capacitor_V = capacitor_V;
    std::vector<std::uint8_t> bytes(codec::kTelemetryFrameBytes);
    const auto e = codec::encode_telemetry(t, bytes);
    bytes.resize(e.size);
    return bytes;
}

// A transport that is down until told otherwise, then delivers one telemetry frame, a
// damaged copy of it and a frame of another type.
class ScriptedRadio final : public radio::Radio {
   public:
    explicit ScriptedRadio(std::atomic<bool>& up) : up_(up) {}
    radio::SendId send_command(std::span<const std::uint8_t>) override {
        return static_cast<radio::SendId>(++stats_.sent);
    }
    Result<radio::SendId, radio::RadioError> send(std::optional<std::uint8_t>, std::span<const std::uint8_t>) override {
        return static_cast<radio::SendId>(++stats_.sent);
    }
    Result<Ok, radio::RadioError> poll(std::int64_t now_ns, int wait_ms, radio::RadioEvents& out) override {
        std::this_thread::sleep_for(std::chrono::milliseconds(wait_ms));
        if (!up_.load()) return fail(radio::RadioError::Port, "modem unplugged");
        if (delivered_) return Ok{};
        delivered_ = true;
        auto good = telemetry_frame(kRobot, 123.0f);
        auto damaged = good;
        damaged[8] ^= 0x40;
        std::vector<std::uint8_t> other = good;  // a whole frame, of another type
        other[1] = static_cast<std::uint8_t>(codec::FrameType::FlashStatus);
        const auto crc = codec::crc16_ccitt_false(std::span(other).first(other.size() - codec::kCrcSize));
        other[other.size() - 2] = static_cast<std::uint8_t>(crc >> 8);
        other[other.size() - 1] = static_cast<std::uint8_t>(crc);
        out.frames.push_back({now_ns, 4, std::move(damaged)});
        out.frames.push_back({now_ns, 4, std::move(other)});
        out.frames.push_back({now_ns, 4, std::move(good)});
        return Ok{};
    }
    [[nodiscard]] bool idle() const override { return true; }
    [[nodiscard]] std::string describe() const override { return "scripted radio"; }
    [[nodiscard]] const radio::RadioStats& stats() const override { return stats_; }

   private:
    std::atomic<bool>& up_;
    bool delivered_ = false;
    radio::RadioStats stats_{};
};

loop::CommandBatch batch_for(std::uint16_t sequence) {
    loop::CommandBatch b;
    b.frame.team_id = kTeam;
    b.frame.sequence = sequence;
    const auto e = codec::encode_command(b.frame, b.bytes);
    b.size = e.size;
    return b;
}

}  // namespace

TEST_GROUP(LoopRadio){};

TEST(LoopRadio, BatchesOutTelemetryIntoTheSnapshots) {
    robot::DeskOptions desk;
    desk.ids = {kRobot};
    desk.team = kTeam;
    loop::WallClock clock;
    radio::LoopRadio link(std::make_unique<radio::ModemRadio>(robot::open_sim_port(desk), radio::ModemRadioConfig{}),
                          clock);
    perception::Pipeline pipeline{perception::PipelineConfig{}};
    Charging controller;
    std::optional<world::Snapshot> last;
    loop::LoopHooks hooks;
    hooks.on_snapshot = [&](const world::Snapshot& s) { last = s; };
    loop::LoopConfig config;
    config.radio_team_id = kTeam;
    loop::HostLoop host({pipeline, clock, &controller, &link}, config, hooks);

    const auto packets = still_robot(1.5);
    const auto start = std::chrono::steady_clock::now();
    loop::Packet telemetry;
    for (auto packet : packets) {
        std::this_thread::sleep_until(start + std::chrono::nanoseconds(packet.receive_ns - packets[0].receive_ns));
        while (link.telemetry().next(telemetry, 0).value() == loop::SourceStatus::Packet) (void)host.step(telemetry);
        packet.receive_ns = clock.now_ns();
        CHECK(host.step(packet).ok());
    }
    CHECK(host.finish().ok());

    const auto stats = link.stats();
    CHECK(host.stats().ticks >= 80);
    CHECK_EQUAL(0u, host.stats().sink_refused);
    CHECK_EQUAL(host.stats().ticks, stats.batches_sent);
    CHECK(stats.radio.delivered >= 60);  // P1 then P0 for each frame that went out
    CHECK_EQUAL(0u, stats.radio.no_reply);
    CHECK(stats.telemetry >= 12);  // 10 Hz
    CHECK_EQUAL(0u, stats.other_frames);
    CHECK_EQUAL(stats.telemetry, pipeline.stats().telemetry_accepted);

    CHECK(last.has_value());
    CHECK_EQUAL(1u, last->telemetry.size());
    const auto& t = last->telemetry[0];
    CHECK_EQUAL(kRobot, t.id);
    CHECK(*t.capacitor_V > 50.0);  // it charged: our batches reached it
    CHECK(*t.battery_V > 12.0 && *t.battery_V < 17.0);
    CHECK(*t.link_quality > 0.9);
    CHECK(*t.last_command_sequence >= 60);
    CHECK(t.age_s >= 0.0 && t.age_s < 0.3);
}

TEST(LoopRadio, TransportDownRefusesBatchesAndOnlyTelemetryComesIn) {
    std::atomic<bool> up{false};
    loop::ManualClock clock(42'000'000'000);
    radio::LoopRadio link(std::make_unique<ScriptedRadio>(up), clock);
    // Refused once the radio thread's first poll has failed.
    bool refused = false;
    for (int i = 0; i < 1000 && !refused; ++i) {
        const auto r = link.send(batch_for(1));
        refused = !r.ok() && r.error() == loop::SinkError::Unavailable;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    CHECK(refused);
    CHECK(link.stats().batches_refused >= 1);
    const auto notices = link.take_notices();
    CHECK_EQUAL(1u, notices.size());  // said once, not every poll
    STRCMP_CONTAINS("modem unplugged", notices[0].c_str());

    up.store(true);
    loop::Packet packet;
    bool got = false;
    for (int i = 0; i < 1000 && !got; ++i) got = link.telemetry().next(packet, 1).value() == loop::SourceStatus::Packet;
    CHECK(got);
    CHECK(packet.kind == loop::PacketKind::Telemetry);
    CHECK_EQUAL(42'000'000'000, packet.receive_ns);  // the loop's clock, not the radio's
    CHECK(packet.bytes == telemetry_frame(kRobot, 123.0f));
    // The radio thread marks the link up after the poll that brought the telemetry in.
    bool sent = false;
    for (int i = 0; i < 1000 && !sent; ++i) {
        sent = link.send(batch_for(2)).ok();
        if (!sent) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    CHECK(sent);
    CHECK_EQUAL(2u, link.stats().other_frames);  // damaged, and not telemetry
    CHECK_EQUAL(1u, link.stats().telemetry);
    CHECK(link.telemetry().next(packet, 0).value() == loop::SourceStatus::Idle);
}
