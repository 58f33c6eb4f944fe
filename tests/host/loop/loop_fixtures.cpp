#include "loop_fixtures.hpp"

#include <unistd.h>

#include <CppUTest/TestHarness.h>

#include "rd/codec/telemetry_frame.hpp"
#include "rd/log/log_writer.hpp"
#include "rd/log/rd_record_types.hpp"
#include "rd/loop/run.hpp"
#include "rd/referee/referee_message.hpp"
#include "rd/vision/encode.hpp"
#include "rd/world/digest.hpp"
#include "synthetic.hpp"

namespace rd::testkit {

namespace {

referee::RefereeMessage referee_at(referee::Command c, std::uint32_t counter) {
    referee::RefereeMessage m;
    m.command = c;
    m.command_counter = counter;
    m.stage = referee::Stage::NormalFirstHalf;
    m.blue_team_on_positive_half = false;  // yellow (us) defends +x: the team frame flips
    m.yellow.goalkeeper_id = 0;
    m.blue.goalkeeper_id = 1;
    return m;
}

std::vector<std::uint8_t> telemetry_bytes(std::uint8_t team, std::uint8_t robot, std::uint16_t sequence) {
    codec::Telemetry t;
    t.team_id = team;
    t.sequence = sequence;
    t.robot_id = robot;
    t.battery_V = 16.0f - 0.01f * static_cast<float>(sequence);
    t.capacitor_V = static_cast<float>(std::min(200, 20 + 10 * sequence));
    t.kicker_state = t.capacitor_V >= 200.0f ? codec::KickerState::Ready : codec::KickerState::Charging;
    t.ball_detected = (sequence + robot) % 7 == 0;
    t.link_quality = 0.98f;
    std::vector<std::uint8_t> out(codec::kTelemetryFrameBytes);
    (void)codec::encode_telemetry(t, out);
    return out;
}

log::MessageType type_of(loop::PacketKind k) {
    switch (k) {
        case loop::PacketKind::Vision: return log::MessageType::Vision2014;
        case loop::PacketKind::VisionLegacy: return log::MessageType::Vision2010;
        case loop::PacketKind::Referee: return log::MessageType::Referee2013;
        case loop::PacketKind::Telemetry: return log::kRdTelemetry;
        case loop::PacketKind::RecordedBatch: return log::kRdCommandBatch;
        case loop::PacketKind::GrsimStatus: return log::kRdGrsimStatus;
        case loop::PacketKind::RobotFeedback: return log::kRdRobotFeedback;
    }
    return log::MessageType::Unknown;
}

}  // namespace

std::int64_t receive_ns(double t_sent_s) { return static_cast<std::int64_t>((t_sent_s + 1000.002) * 1e9); }

std::vector<loop::Packet> match_packets(double seconds, bool telemetry) {
    SensorConfig sensor;
    sensor.drop_probability = 0.05;
    const auto ms = observe(match_scene, quadrant_cameras(), sensor, 0.0, seconds);
    std::vector<loop::Packet> out;
    vision::VisionPacket geometry;
    vision::FieldGeometry field;  // Division B
    field.length_m = 9.0;
    field.width_m = 6.0;
    field.goal_width_m = 1.0;
    field.penalty_area_depth_m = 1.0;
    field.penalty_area_width_m = 2.0;
    field.from_vision = true;
    geometry.geometry = field;
    out.push_back({receive_ns(0.0), loop::PacketKind::Vision, vision::encode_vision(geometry)});
    std::uint16_t telemetry_sequence = 0;
    for (std::size_t k = 0; k < ms.size(); ++k) {
        vision::VisionPacket p;
        p.detection = ms[k].frame;
        const std::int64_t at = receive_ns(ms[k].frame.t_sent_s);
        out.push_back({at, loop::PacketKind::Vision, vision::encode_vision(p)});
        if (k % 40 == 0) {
            const bool first_half = k < ms.size() / 2;
            const auto c = first_half ? referee::Command::Stop : referee::Command::ForceStart;
            out.push_back({at, loop::PacketKind::Referee, referee::encode_referee(referee_at(c, first_half ? 1 : 2))});
        }
        if (k % 97 == 0) out.push_back({at, loop::PacketKind::Vision, {0xff, 0x00, 0x13}});  // hostile
        if (telemetry && k % 12 == 5) {
            ++telemetry_sequence;
            for (std::uint8_t id = 0; id < 6; ++id) {
                out.push_back({at, loop::PacketKind::Telemetry, telemetry_bytes(kTeamId, id, telemetry_sequence)});
            }
            if (telemetry_sequence % 5 == 0) {
                out.push_back({at, loop::PacketKind::Telemetry, telemetry_bytes(kTeamId + 1, 2, telemetry_sequence)});
            }
        }
    }
    return out;
}

std::string temp_path(const std::string& tag) { return "/tmp/rd_loop_test_" + std::to_string(::getpid()) + tag; }

void write_log(const std::vector<loop::Packet>& packets, const std::string& path) {
    auto w = log::LogWriter::create(path);
    CHECK(w.ok());
    for (const auto& p : packets) CHECK(w.value().write(p.receive_ns, type_of(p.kind), p.bytes).ok());
    CHECK(w.value().close().ok());
}

perception::PipelineConfig pipeline_config() {
    perception::PipelineConfig c;
    c.our_color = vision::TeamColor::Yellow;
    return c;
}

ReplayResult replay_log(const std::string& path, soccer::Controller* controller) {
    auto src = log::open_file_source(path);
    CHECK(src.ok());
    auto reader = log::LogReader::open(std::move(src.value()));
    CHECK(reader.ok());
    loop::ManualClock clock;
    loop::LogSource source(reader.value(), &clock);
    perception::Pipeline pipeline(pipeline_config());
    loop::InProcessSink sink(100000);
    ReplayResult result;
    loop::LoopHooks hooks;
    hooks.on_snapshot = [&](const world::Snapshot& s) { result.snapshot_digests.push_back(world::digest(s)); };
    loop::LoopConfig config;
    config.radio_team_id = kTeamId;
    loop::HostLoop host_loop({pipeline, clock, controller, &sink}, config, hooks);
    CHECK(loop::run(source, host_loop).ok());
    while (auto b = sink.take()) result.batches.push_back(*b);
    result.stats = host_loop.stats();
    result.source = source.stats();
    LONGS_EQUAL(result.stats.snapshots, pipeline.stats().snapshots);
    return result;
}

}  // namespace rd::testkit
