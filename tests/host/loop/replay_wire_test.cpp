// Logs of the league's formats, built byte by byte, through the replay (the host loop
// on a log source).
#include "rd/log/log_reader.hpp"
#include "rd/loop/log_source.hpp"
#include "rd/loop/run.hpp"
#include "ssl_samples.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;
using namespace rd::testkit;

namespace {

loop::LogSourceStats replay_bytes(const std::vector<std::uint8_t>& bytes, perception::Pipeline& pipeline,
                                  std::optional<world::Snapshot>* last = nullptr) {
    auto reader = log::LogReader::open(std::make_unique<log::MemorySource>(bytes));
    CHECK(reader.ok());
    loop::ManualClock clock;
    loop::LogSource source(reader.value(), &clock);
    loop::LoopHooks hooks;
    if (last != nullptr) hooks.on_snapshot = [last](const world::Snapshot& s) { *last = s; };
    loop::HostLoop host_loop({pipeline, clock}, {}, hooks);
    const auto r = loop::run(source, host_loop);
    CHECK(r.ok() == !source.stats().stop.has_value());
    return source.stats();
}

}  // namespace

TEST_GROUP(ReplayWire){};

// A type-2 record: SSL-Vision 2010's wrapper with the legacy geometry.
TEST(ReplayWire, Type2RecordsUseTheLegacyGeometry) {
    LogBytes log;
    log.record(1'000'000'000, 2, Wire().message(2, Wire().message(1, ssl::legacy_field())).bytes());
    for (int k = 0; k < 5; ++k) {
        log.record(1'000'000'000 + k * 16'000'000ll, 2,
                   Wire().message(1, ssl::detection_frame(0, 10.0 + k / 60.0, 100.f, 0.f)).bytes());
    }
    perception::Pipeline pipeline;
    std::optional<world::Snapshot> last;
    const auto summary = replay_bytes(log.bytes(), pipeline, &last);
    CHECK_FALSE(summary.stop.has_value());
    CHECK(last.has_value());
    DOUBLES_EQUAL(6.05, last->field.length_m, 1e-9);  // not line_width's 10 mm
    DOUBLES_EQUAL(4.05, last->field.width_m, 1e-9);
    DOUBLES_EQUAL(0.7, last->field.goal_width_m, 1e-9);
}

TEST(ReplayWire, TruncatedLogReplaysWhatItHolds) {
    LogBytes log;
    for (int k = 0; k < 10; ++k) {
        log.record(1'000'000'000 + k * 16'000'000ll, 4,
                   Wire().message(1, ssl::detection_frame(0, 10.0 + k / 60.0, 100.f, 0.f)).bytes());
    }
    auto bytes = log.bytes();
    bytes.resize(bytes.size() - 7);  // cut inside the last record's payload
    perception::Pipeline pipeline;
    const auto summary = replay_bytes(bytes, pipeline);
    LONGS_EQUAL(9, summary.records);
    CHECK(summary.stop->error == log::LogError::Truncated);
    STRCMP_CONTAINS("the record at byte", summary.stop->message.c_str());
}

// Type 1: "unknown, guess by parsing".
TEST(ReplayWire, Type1RecordsAreGuessedByParsing) {
    LogBytes log;
    log.record(1'000'000'000, 1, Wire().message(2, Wire().message(1, ssl::legacy_field())).bytes());
    log.record(1'000'000'000, 1, ssl::referee(1, 1, 1).bytes());
    log.record(1'010'000'000, 1, Wire().message(1, ssl::detection_frame(0, 10.0, 100.f, 0.f)).bytes());
    log.record(1'020'000'000, 1, {0x01, 0x02, 0x03});
    perception::Pipeline pipeline;
    std::optional<world::Snapshot> last;
    const auto summary = replay_bytes(log.bytes(), pipeline, &last);
    LONGS_EQUAL(3, summary.guessed);
    LONGS_EQUAL(2, summary.vision);
    LONGS_EQUAL(1, summary.vision_legacy);
    LONGS_EQUAL(1, summary.referee);
    LONGS_EQUAL(1, summary.skipped);
    DOUBLES_EQUAL(6.05, last->field.length_m, 1e-9);
}

// The soccer module's view: events in the team frame (our goal at -x), in metres.
TEST(ReplayWire, GameEventsReachTheSnapshotInTheTeamFrame) {
    Wire event;
    event.varint(40, 8).message(
        8, Wire().varint(1, 2).varint(2, 7).message(3, Wire().f32(1, -6.0f).f32(2, 0.25f)));  // blue scored at -x
    Wire ref = ssl::referee(1, 1, 3);
    ref.boolean(10, false);  // blue on the negative half: yellow (us) defends +x, the frame flips
    ref.message(16, event);
    LogBytes log;
    log.record(1'000'000'000, 3, ref.bytes());
    log.record(1'010'000'000, 4, Wire().message(1, ssl::detection_frame(0, 10.0, 100.f, 0.f)).bytes());
    perception::Pipeline pipeline;  // we are yellow
    std::optional<world::Snapshot> last;
    (void)replay_bytes(log.bytes(), pipeline, &last);
    CHECK(last->flipped);
    LONGS_EQUAL(1, last->referee.game_events.size());
    const world::GameEvent& e = last->referee.game_events[0];
    CHECK(e.type == referee::GameEventType::Goal);
    CHECK(*e.team == vision::TeamColor::Blue);
    CHECK_FALSE(e.ours);
    LONGS_EQUAL(7, *e.robot);
    DOUBLES_EQUAL(6.0, e.location_m->x(), 1e-6);  // -6 m in the vision frame is +6 m in ours
    DOUBLES_EQUAL(-0.25, e.location_m->y(), 1e-6);
}

TEST(ReplayWire, GeometryExtrasReachTheSnapshot) {
    Wire data;
    data.message(1, ssl::grsim_division_b_field());
    data.message(3, Wire().message(1, Wire().f64(1, -3.0).f64(2, -0.5).f64(3, 0.7)));
    LogBytes log;
    log.record(1'000'000'000, 4, Wire().message(2, data).varint(3, 5).bytes());  // ER-Force's simulator
    log.record(1'010'000'000, 4, Wire().message(1, ssl::detection_frame(0, 10.0, 100.f, 0.f)).bytes());
    perception::Pipeline pipeline;
    std::optional<world::Snapshot> last;
    (void)replay_bytes(log.bytes(), pipeline, &last);
    CHECK(last->vision_source == vision::VisionSource::ErForceSim);
    DOUBLES_EQUAL(0.5, last->ball_models->straight_two_phase->roll_decel_mps2, 1e-12);
    DOUBLES_EQUAL(1.0, last->field.penalty_area_depth_m, 1e-6);
    CHECK(last->cameras != nullptr);
}
