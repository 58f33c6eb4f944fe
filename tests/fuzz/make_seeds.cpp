// Seed inputs for the perception fuzzers, so they start from valid packets and logs
// instead of having to discover protobuf's required fields by chance: our encoder's
// packets and the league's bytes built from the field numbers (ssl_samples.hpp).
//   make_seeds VISION_CORPUS_DIR LOG_CORPUS_DIR REFEREE_CORPUS_DIR SEEK_CORPUS_DIR
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "rd/codec/telemetry_frame.hpp"
#include "rd/loop/batch_record.hpp"
#include "rd/referee/referee_message.hpp"
#include "rd/vision/encode.hpp"
#include "ssl_samples.hpp"

namespace {

using namespace rd;

bool write(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return static_cast<bool>(out);
}

void put_be(std::vector<std::uint8_t>& out, std::uint64_t v, int bytes) {
    for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

std::vector<std::uint8_t> detection() {
    vision::DetectionFrame f;
    f.camera_id = 1;
    f.t_capture_s = 10.0;
    f.t_sent_s = 10.004;
    f.balls.push_back({{0.5, 0.25}, 0.9});
    for (std::uint8_t id = 0; id < 3; ++id) {
        vision::RobotObservation r;
        r.team = id % 2 == 0 ? vision::TeamColor::Yellow : vision::TeamColor::Blue;
        r.id = id;
        r.pos_m = {-1.0 + id, 1.0};
        r.theta_rad = 0.5 * id;
        r.has_theta = true;
        f.robots.push_back(r);
    }
    vision::VisionPacket p;
    p.detection = f;
    return vision::encode_vision(p);
}

std::vector<std::uint8_t> geometry() {
    vision::VisionPacket p;
    p.geometry = vision::FieldGeometry{};
    return vision::encode_vision(p);
}

// Our own records: a command batch sent (type 1000) and a robot's telemetry (1001).
std::vector<std::uint8_t> batch_record(std::uint64_t snapshot) {
    codec::CommandFrame f;
    f.team_id = 1;
    f.robot_count = 2;
    f.robots[0].robot_id = 0;
    f.robots[0].vx_mps = 1.0f;
    f.robots[1].robot_id = 2;
    f.robots[1].kick.kind = codec::KickKind::Straight;
    std::vector<std::uint8_t> frame(codec::kMaxCommandFrameBytes);
    frame.resize(codec::encode_command(f, frame).size);
    return loop::encode_batch_record(loop::SendStatus::Sent, snapshot, frame);
}

std::vector<std::uint8_t> telemetry() {
    codec::Telemetry t;
    t.team_id = 1;
    t.robot_id = 2;
    t.capacitor_V = 150.0f;
    std::vector<std::uint8_t> out(codec::kTelemetryFrameBytes);
    (void)codec::encode_telemetry(t, out);
    return out;
}

std::vector<std::uint8_t> log_of(const std::vector<std::pair<int, std::vector<std::uint8_t>>>& records) {
    std::vector<std::uint8_t> out{'S', 'S', 'L', '_', 'L', 'O', 'G', '_', 'F', 'I', 'L', 'E'};
    put_be(out, 1, 4);
    std::uint64_t t = 1'000'000'000;
    for (const auto& [type, payload] : records) {
        put_be(out, t += 16'000'000, 8);
        put_be(out, static_cast<std::uint64_t>(type), 4);
        put_be(out, payload.size(), 4);
        out.insert(out.end(), payload.begin(), payload.end());
    }
    return out;
}

std::vector<std::uint8_t> geometry_with_everything() {
    using testkit::Wire;
    Wire calib;
    calib.varint(1, 0).f32(2, 500.f).f32(3, 390.f).f32(4, 290.f).f32(5, 0.f).f32(6, 0.f).f32(7, 1.f).f32(8, 0.f);
    calib.f32(9, 0.f).f32(10, 0.f).f32(11, 0.f).f32(12, 4000.f).f32(13, -3000.f).f32(14, 2000.f).f32(15, 4000.f);
    Wire field = testkit::ssl::grsim_division_b_field();
    field.varint(10, 500).varint(11, 10).varint(12, 6000).varint(13, 155).f32(14, 21.5f).f32(15, 90.f);
    field.varint(16, 250).varint(17, 1000);
    const Wire models = Wire().message(1, Wire().f64(1, -3.0).f64(2, -0.3).f64(3, 0.7));
    return Wire().message(2, Wire().message(1, field).message(2, calib).message(3, models)).varint(3, 4).bytes();
}

std::vector<std::uint8_t> referee_with_events() {
    using testkit::Wire;
    const Wire at = Wire().f32(1, 1.5f).f32(2, -4.5f);
    Wire w = testkit::ssl::referee(1, 8, 4);
    w.sint64(3, -3'000'000'000ll).int64(15, -2'000'000).varint(19, 1).string(20, "ball out");
    w.message(16, Wire().varint(40, 6).message(6, Wire().varint(1, 1).varint(2, 3).message(3, at)));
    w.message(16, Wire().varint(40, 41).message(43, Wire().varint(1, 2).message(2, at)));
    w.message(16, Wire().varint(40, 22).message(22, Wire().varint(1, 2).varint(2, 4).varint(3, 5).message(4, at)));
    return w.bytes();
}

std::vector<std::uint8_t> indexed_log(const std::vector<std::vector<std::uint8_t>>& payloads) {
    testkit::LogBytes log;
    std::vector<std::uint64_t> offsets;
    std::int64_t t = 1'000'000'000;
    for (const auto& p : payloads) offsets.push_back(log.record(t += 16'000'000, 4, p));
    log.index(offsets);
    return log.bytes();
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: make_seeds VISION_CORPUS_DIR LOG_CORPUS_DIR REFEREE_CORPUS_DIR SEEK_CORPUS_DIR\n");
        return 2;
    }
    const std::string vision_dir = argv[1];
    const std::string log_dir = argv[2];
    const std::string referee_dir = argv[3];
    const std::string seek_dir = argv[4];
    const auto legacy = testkit::Wire().message(2, testkit::Wire().message(1, testkit::ssl::legacy_field())).bytes();
    referee::RefereeMessage ref;
    ref.command = referee::Command::PrepareKickoffBlue;
    ref.command_counter = 3;
    ref.designated_position_m = Eigen::Vector2d(0.0, 0.0);
    const auto referee_bytes = referee::encode_referee(ref);
    bool ok = write(vision_dir + "/seed_detection", detection()) && write(vision_dir + "/seed_geometry", geometry());
    ok = ok && write(log_dir + "/seed_log",
                     log_of({{4, geometry()}, {4, detection()}, {3, referee_bytes}, {4, detection()}, {5, {1, 2, 3}}}));
    ok = ok && write(log_dir + "/seed_header_only", log_of({}));
    ok = ok && write(log_dir + "/seed_ours", log_of({{4, geometry()},
                                                     {4, detection()},
                                                     {1000, batch_record(0)},
                                                     {1001, telemetry()},
                                                     {4, detection()},
                                                     {1000, batch_record(1)}}));
    ok = ok && write(vision_dir + "/seed_legacy_geometry", legacy) &&
         write(vision_dir + "/seed_geometry_everything", geometry_with_everything());
    ok = ok && write(log_dir + "/seed_legacy_and_guessed",
                     log_of({{2, legacy}, {2, detection()}, {1, referee_with_events()}, {1, detection()}}));
    ok = ok && write(referee_dir + "/seed_referee", referee_bytes) &&
         write(referee_dir + "/seed_referee_events", referee_with_events());
    ok = ok && write(seek_dir + "/seed_indexed", indexed_log({detection(), geometry(), detection(), detection()})) &&
         write(log_dir + "/seed_indexed", indexed_log({geometry(), detection(), detection()}));
    if (!ok) {
        std::fprintf(stderr, "make_seeds: cannot write the seeds\n");
        return 1;
    }
    return 0;
}
