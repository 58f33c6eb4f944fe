// What another simulator says of our robots, as bytes built from the published field
// numbers (grSim's Robots_Status, the simulation protocol's RobotControlResponse): decoded,
// refused when damaged, and, recorded in a log beside vision, replayed into the world
// snapshots' telemetry (only what a simulator reports; the rest absent).
#include "rd/perception/simulator_feedback.hpp"
#include "rd/log/rd_record_types.hpp"
#include "rd/loop/log_source.hpp"
#include "rd/loop/run.hpp"
#include "rd/world/snapshot_json.hpp"
#include "ssl_samples.hpp"
#include "wire.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;
using rd::testkit::LogBytes;
using rd::testkit::Wire;

namespace {

Wire robot_status(std::uint64_t id, bool infrared, bool flat, bool chip) {
    return Wire().varint(1, id).boolean(2, infrared).boolean(3, flat).boolean(4, chip);
}

}  // namespace

TEST_GROUP(SimulatorFeedback){};

TEST(SimulatorFeedback, GrsimRobotStatusByFieldNumber) {
    const auto bytes = Wire()
                           .message(1, robot_status(2, true, false, false))
                           .message(1, robot_status(5, false, true, false))
                           .message(1, robot_status(15, true, false, true))
                           .varint(9, 1)  // a field this build does not know: skipped
                           .bytes();
    const auto r = perception::decode_grsim_status(bytes);
    CHECK_TRUE(r.ok());
    const auto& v = r.value();
    LONGS_EQUAL(3, v.size());
    LONGS_EQUAL(2, v[0].robot_id);
    CHECK_TRUE(*v[0].ball_contact);
    CHECK_FALSE(v[0].kick.has_value());
    LONGS_EQUAL(5, v[1].robot_id);
    CHECK_FALSE(*v[1].ball_contact);
    CHECK(*v[1].kick == codec::KickKind::Straight);
    LONGS_EQUAL(15, v[2].robot_id);
    CHECK(*v[2].kick == codec::KickKind::Chip);
    CHECK_TRUE(perception::decode_grsim_status({}).ok());  // an empty message: no robots
}

TEST(SimulatorFeedback, RobotControlResponseFeedbackByFieldNumber) {
    const Wire error = Wire().string(1, "UNKNOWN_ROBOT").string(2, "robot 9");
    const auto bytes = Wire()
                           .message(1, error)
                           .message(2, Wire().varint(1, 1).boolean(2, true))
                           .message(2, Wire().varint(1, 4))  // dribbler_ball_contact left out
                           .message(2, Wire().varint(1, 0).boolean(2, false).message(3, Wire().string(1, "x")))
                           .bytes();
    const auto r = perception::decode_robot_feedback(bytes);
    CHECK_TRUE(r.ok());
    const auto& v = r.value();
    LONGS_EQUAL(3, v.size());
    LONGS_EQUAL(1, v[0].robot_id);
    CHECK_TRUE(*v[0].ball_contact);
    LONGS_EQUAL(4, v[1].robot_id);
    CHECK_FALSE(v[1].ball_contact.has_value());  // not said: not made up
    LONGS_EQUAL(0, v[2].robot_id);
    CHECK_FALSE(*v[2].ball_contact);
    for (const auto& f : v) CHECK_FALSE(f.kick.has_value());
}

TEST(SimulatorFeedback, DamagedMessagesAreRefused) {
    using E = perception::SimulatorFeedbackError;
    const auto grsim = [](const std::vector<std::uint8_t>& b) { return perception::decode_grsim_status(b); };
    CHECK(grsim({0xff, 0xff, 0xff}).error() == E::Malformed);
    CHECK(grsim(Wire().message(1, Wire().varint(1, 2).boolean(2, true).boolean(3, false)).bytes()).error() ==
          E::Malformed);  // chip_kick (required) missing
    CHECK(grsim(Wire().message(1, robot_status(16, true, false, false)).bytes()).error() == E::RobotId);
    const auto minus_one = grsim(Wire().message(1, robot_status(~0ull, true, false, false)).bytes());  // int32 -1
    CHECK(minus_one.error() == E::RobotId);
    STRCMP_CONTAINS("robot id -1", minus_one.message().c_str());
    const auto feedback = [](const std::vector<std::uint8_t>& b) { return perception::decode_robot_feedback(b); };
    CHECK(feedback(Wire().message(2, Wire().boolean(2, true)).bytes()).error() == E::Malformed);  // no id
    CHECK(feedback(Wire().message(2, Wire().varint(1, 99)).bytes()).error() == E::RobotId);
    CHECK(feedback({0x12, 0x05, 0x08}).error() == E::Malformed);  // cut short
}

// A recording of rd on grSim and on a simulation-protocol simulator: the reports replay
// into every snapshot after them, each robot's newest contact and kick kept (grSim only
// says what changed), a damaged one refused and counted without stopping the replay.
TEST(SimulatorFeedback, ARecordingReplaysTheReportsIntoTheSnapshotsTelemetry) {
    LogBytes log;
    std::int64_t t = 1'000'000'000;
    const auto frame = [&](int k) {
        log.record(t, 4, Wire().message(1, testkit::ssl::detection_frame(0, 10.0 + k / 60.0, 100.f, 0.f)).bytes());
        t += 16'000'000;
    };
    const auto status = static_cast<std::int32_t>(log::kRdGrsimStatus);
    const auto feedback = static_cast<std::int32_t>(log::kRdRobotFeedback);
    frame(0);
    log.record(t, status, Wire().message(1, robot_status(2, true, false, false)).bytes());
    frame(1);
    log.record(t, status, Wire().message(1, robot_status(2, true, true, false)).bytes());
    const std::int64_t kick_ns = t;
    frame(2);
    log.record(t, status, {0x0a, 0x02, 0xff});  // damaged
    log.record(t, feedback,
               Wire().message(2, Wire().varint(1, 4)).message(2, Wire().varint(1, 3).boolean(2, true)).bytes());
    frame(3);
    log.record(t, status, Wire().message(1, robot_status(2, true, false, false)).bytes());  // the kick step is over
    const std::int64_t last_ns = t;
    frame(4);
    frame(5);  // nothing new: what was said still holds, 16 ms older
    perception::Pipeline pipeline;
    auto reader = log::LogReader::open(std::make_unique<log::MemorySource>(log.bytes()));
    CHECK_TRUE(reader.ok());
    loop::ManualClock clock;
    loop::LogSource source(reader.value(), &clock);
    std::optional<world::Snapshot> last;
    loop::LoopHooks hooks;
    hooks.on_snapshot = [&last](const world::Snapshot& s) { last = s; };
    loop::HostLoop host_loop({pipeline, clock}, {}, hooks);
    CHECK_TRUE(loop::run(source, host_loop).ok());
    LONGS_EQUAL(5, source.stats().simulator_reports);
    LONGS_EQUAL(1, host_loop.stats().simulator_reports_refused);
    LONGS_EQUAL(5, pipeline.stats().simulator_reports_accepted);  // robot 2 three times, 3 and 4
    CHECK_TRUE(last.has_value());
    LONGS_EQUAL(3, last->telemetry.size());
    const world::RobotTelemetry& two = last->telemetry[0];
    LONGS_EQUAL(2, two.id);
    CHECK(two.source == world::TelemetrySource::Simulator);
    CHECK_TRUE(*two.ball_sensed);
    CHECK_TRUE(two.last_kick.has_value());
    CHECK(two.last_kick->kind == codec::KickKind::Straight);  // kept after the step that reported it
    LONGS_EQUAL(kick_ns, two.last_kick->receive_ns);
    LONGS_EQUAL(last_ns, two.receive_ns);
    DOUBLES_EQUAL(0.016, two.age_s, 1e-9);
    CHECK_FALSE(two.battery_V.has_value());
    CHECK_FALSE(two.capacitor_V.has_value());
    CHECK_FALSE(two.kicker_state.has_value());
    CHECK_FALSE(two.faults.has_value());
    CHECK_FALSE(two.link_quality.has_value());
    CHECK_FALSE(two.wheel_speed_radps.has_value());
    CHECK_TRUE(*last->telemetry[1].ball_sensed);              // robot 3
    CHECK_FALSE(last->telemetry[2].ball_sensed.has_value());  // robot 4: not said
    const std::string json = world::to_json(*last);
    STRCMP_CONTAINS(
        "{\"id\":2,\"source\":\"simulator\",\"sequence\":null,\"battery_V\":null,\"capacitor_V\":null,"
        "\"ir_pairs_blocked\":null,\"ball_sensed\":true,\"kicker_state\":null,\"wheel_speed_radps\":null,"
        "\"faults\":null,\"last_command_sequence\":null,\"link_quality\":null,\"last_kick\":{\"kind\":\"straight\",",
        json.c_str());
}
