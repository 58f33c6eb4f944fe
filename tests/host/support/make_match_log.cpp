// Writes a synthetic SSL log: the busy match scene seen by 4 cameras (sigma 3 mm),
// geometry every 3 s (as SSL-Vision repeats it), and referee packets (STOP with a
// game event, then FORCE_START halfway); ends with the index record unless told not
// to. gzip if FILE ends in .gz. Deterministic. Generated a second at a time, so an
// hour-long log needs no more memory than a short one. --place adds a robot standing
// still (vision frame, metres, heading 0; repeatable); --alone leaves out the match
// scene (only the placed robots and a ball lying at the centre). --telemetry V: each placed
// yellow robot reports (radio team id 1, at the referee rate) its capacitor at V volts,
// the ball sensed, the kicker ready. --line and --arc give the geometry field markings
// (vision frame, metres and radians; repeatable): the view then draws those, not the sizes.
//   make_match_log FILE SECONDS [--rate HZ] [--referee-rate HZ] [--no-index]
//                  [--place yellow|blue,ID,X,Y]... [--alone] [--telemetry V]
//                  [--line X1,Y1,X2,Y2]... [--arc X,Y,R,A1,A2]...
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rd/codec/telemetry_frame.hpp"
#include "rd/log/log_writer.hpp"
#include "rd/log/rd_record_types.hpp"
#include "rd/referee/referee_message.hpp"
#include "rd/vision/encode.hpp"
#include "synthetic.hpp"

using namespace rd;

namespace {

struct Args {
    const char* file = nullptr;
    double seconds = 0.0;
    double camera_hz = 60.0;
    double referee_hz = 10.0;
    bool index = true;
    bool alone = false;
    std::optional<double> telemetry_V;
    std::vector<testkit::TrueRobot> placed;
    vision::FieldMarkings markings;
};

bool parse_place(const char* text, testkit::TrueRobot& r) {
    char color[8] = {};
    unsigned id = 0;
    double x = 0.0;
    double y = 0.0;
    if (std::sscanf(text, "%7[a-z],%u,%lf,%lf", color, &id, &x, &y) != 4 || id > 15) return false;
    if (std::strcmp(color, "yellow") != 0 && std::strcmp(color, "blue") != 0) return false;
    r.team = color[0] == 'b' ? vision::TeamColor::Blue : vision::TeamColor::Yellow;
    r.id = static_cast<std::uint8_t>(id);
    r.pos_m = Eigen::Vector2d(x, y);
    return std::abs(x) <= 7.0 && std::abs(y) <= 5.5;
}

bool parse_line(const char* text, vision::FieldMarkings& m) {
    vision::FieldLine l;
    double x1 = 0.0, y1 = 0.0, x2 = 0.0, y2 = 0.0;
    if (std::sscanf(text, "%lf,%lf,%lf,%lf", &x1, &y1, &x2, &y2) != 4) return false;
    l.name = "TestLine" + std::to_string(m.lines.size());
    l.p1_m = Eigen::Vector2d(x1, y1);
    l.p2_m = Eigen::Vector2d(x2, y2);
    l.thickness_m = 0.01;
    m.lines.push_back(l);
    return l.p1_m.allFinite() && l.p2_m.allFinite();
}

bool parse_arc(const char* text, vision::FieldMarkings& m) {
    vision::FieldArc a;
    double x = 0.0, y = 0.0;
    if (std::sscanf(text, "%lf,%lf,%lf,%lf,%lf", &x, &y, &a.radius_m, &a.a1_rad, &a.a2_rad) != 5) return false;
    a.name = "TestArc" + std::to_string(m.arcs.size());
    a.center_m = Eigen::Vector2d(x, y);
    a.thickness_m = 0.01;
    m.arcs.push_back(a);
    return a.center_m.allFinite() && a.radius_m > 0.0 && a.radius_m < 10.0;
}

bool parse(int argc, char** argv, Args& a) {
    if (argc < 3) return false;
    a.file = argv[1];
    a.seconds = std::strtod(argv[2], nullptr);
    for (int i = 3; i < argc; ++i) {
        if (std::strcmp(argv[i], "--no-index") == 0) {
            a.index = false;
        } else if (std::strcmp(argv[i], "--rate") == 0 && i + 1 < argc) {
            a.camera_hz = std::strtod(argv[++i], nullptr);
        } else if (std::strcmp(argv[i], "--referee-rate") == 0 && i + 1 < argc) {
            a.referee_hz = std::strtod(argv[++i], nullptr);
        } else if (std::strcmp(argv[i], "--place") == 0 && i + 1 < argc) {
            testkit::TrueRobot r;
            if (!parse_place(argv[++i], r)) return false;
            a.placed.push_back(r);
        } else if (std::strcmp(argv[i], "--line") == 0 && i + 1 < argc) {
            if (!parse_line(argv[++i], a.markings)) return false;
        } else if (std::strcmp(argv[i], "--arc") == 0 && i + 1 < argc) {
            if (!parse_arc(argv[++i], a.markings)) return false;
        } else if (std::strcmp(argv[i], "--alone") == 0) {
            a.alone = true;
        } else if (std::strcmp(argv[i], "--telemetry") == 0 && i + 1 < argc) {
            a.telemetry_V = std::strtod(argv[++i], nullptr);
            if (!(*a.telemetry_V >= 0.0 && *a.telemetry_V <= 255.0)) return false;
        } else {
            return false;
        }
    }
    return a.seconds > 0.0 && a.seconds < 36000.0 && a.camera_hz >= 1.0 && a.camera_hz <= 500.0 && a.referee_hz > 0.0 &&
           a.referee_hz <= 100.0;
}

referee::RefereeMessage referee_at(bool stopped, std::int64_t at_ns) {
    referee::RefereeMessage m;
    m.packet_timestamp_us = static_cast<std::uint64_t>(at_ns / 1000);
    m.command = stopped ? referee::Command::Stop : referee::Command::ForceStart;
    m.command_counter = stopped ? 1 : 2;
    m.stage = referee::Stage::NormalFirstHalf;
    m.blue_team_on_positive_half = true;
    if (stopped) {
        referee::GameEvent e;
        e.type = referee::GameEventType::BallLeftFieldTouchLine;
        e.team = vision::TeamColor::Yellow;
        e.robot = 3;
        e.location_m = Eigen::Vector2d(1.2, 4.5);
        m.game_events.push_back(e);
    }
    return m;
}

bool write_telemetry(log::LogWriter& w, std::int64_t at_ns, const Args& args, std::uint16_t sequence) {
    for (const auto& r : args.placed) {
        if (r.team != vision::TeamColor::Yellow) continue;
        codec::Telemetry t;
        t.team_id = 1;
        t.sequence = sequence;
        t.robot_id = r.id;
        t.battery_V = 16.2f;
        t.capacitor_V = static_cast<float>(*args.telemetry_V);
        t.ball_detected = true;
        t.kicker_state = codec::KickerState::Ready;
        t.link_quality = 0.9f;
        std::array<std::uint8_t, codec::kTelemetryFrameBytes> bytes{};
        const auto encoded = codec::encode_telemetry(t, bytes);
        if (encoded.error != codec::EncodeError::Ok) return false;
        if (!w.write(at_ns, log::kRdTelemetry, std::span(bytes).first(encoded.size)).ok()) return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    Args args;
    if (!parse(argc, argv, args)) {
        std::fprintf(stderr,
                     "usage: make_match_log FILE SECONDS [--rate HZ] [--referee-rate HZ] [--no-index]\n"
                     "                      [--place yellow|blue,ID,X,Y]... [--alone] [--telemetry V]\n"
                     "                      [--line X1,Y1,X2,Y2]... [--arc X,Y,R,A1,A2]...\n"
                     "  SECONDS in (0, 36000), camera rate in [1, 500] Hz, referee rate in (0, 100] Hz\n");
        return 2;
    }
    auto w = log::LogWriter::create(args.file, log::WriterOptions{args.index});
    if (!w) {
        std::fprintf(stderr, "make_match_log: %s\n", w.message().c_str());
        return 1;
    }
    const auto host_ns = [](double t_s) { return static_cast<std::int64_t>((t_s + 1.7e9 + 0.002) * 1e9); };
    vision::VisionPacket geometry;
    geometry.geometry = vision::FieldGeometry{};
    geometry.geometry->from_vision = true;
    if (!args.markings.lines.empty() || !args.markings.arcs.empty())
        geometry.geometry->markings = std::make_shared<const vision::FieldMarkings>(args.markings);
    geometry.source = vision::VisionSource::SslVision;
    const auto geometry_bytes = vision::encode_vision(geometry);
    testkit::SensorConfig sensor;
    sensor.rate_hz = args.camera_hz;
    const auto cameras = testkit::quadrant_cameras();
    double next_geometry_s = 0.0;
    double next_referee_s = 0.0;
    std::uint16_t telemetry_sequence = 0;
    bool ok = true;
    for (int second = 0; second < static_cast<int>(std::ceil(args.seconds)) && ok; ++second) {
        sensor.seed = 1 + static_cast<std::uint64_t>(second);
        const double t1 = std::min(args.seconds, second + 1.0);
        const testkit::Scene scene = [&](double t) {
            testkit::Truth truth;
            if (args.alone) {
                truth.ball_m = Eigen::Vector2d(0.0, 0.0);
                truth.ball_vel_mps = Eigen::Vector2d(0.0, 0.0);
            } else {
                truth = testkit::match_scene(t);
            }
            truth.robots.insert(truth.robots.end(), args.placed.begin(), args.placed.end());
            return truth;
        };
        const auto ms = testkit::observe(scene, cameras, sensor, second, t1);
        for (const auto& m : ms) {
            if (!ok) break;
            const double t = m.frame.t_sent_s;
            if (t >= next_geometry_s) {
                ok = w.value().write(host_ns(t), log::MessageType::Vision2014, geometry_bytes).ok();
                next_geometry_s += 3.0;
            }
            vision::VisionPacket p;
            p.detection = m.frame;
            p.detection->frame_number += static_cast<std::uint32_t>(second * args.camera_hz);
            p.source = vision::VisionSource::SslVision;
            ok = ok && w.value().write(host_ns(t), log::MessageType::Vision2014, vision::encode_vision(p)).ok();
            if (ok && t >= next_referee_s) {
                const auto message = referee_at(t < args.seconds / 2.0, host_ns(t));
                ok = w.value().write(host_ns(t), log::MessageType::Referee2013, referee::encode_referee(message)).ok();
                if (args.telemetry_V) ok = ok && write_telemetry(w.value(), host_ns(t), args, telemetry_sequence++);
                next_referee_s += 1.0 / args.referee_hz;
            }
        }
    }
    if (!ok || !w.value().close().ok()) {
        std::fprintf(stderr, "make_match_log: write failed\n");
        return 1;
    }
    std::printf("%s: %llu records%s\n", args.file, static_cast<unsigned long long>(w.value().records()),
                args.index ? " and the index" : "");
    return 0;
}
