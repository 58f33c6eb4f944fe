#include "rd/vision/decode.hpp"

#include <cmath>
#include <numbers>
#include <numeric>
#include <string>

#include "geometry_decode.hpp"
#include "ssl_vision_wrapper.pb.h"
#include "ssl_vision_wrapper_legacy.pb.h"

namespace rd::vision {

namespace {

constexpr double kMmToM = 1e-3;

bool finite(double v) { return std::isfinite(v); }

bool on_field(const Eigen::Vector2d& p) {
    return std::abs(p.x()) <= kMaxAbsCoordinate_m && std::abs(p.y()) <= kMaxAbsCoordinate_m;
}

// Returns false (and counts) when the detection is not usable.
template <typename Det>
bool position_of(const Det& d, Eigen::Vector2d& out, DroppedDetections& dropped) {
    if (!finite(d.x()) || !finite(d.y()) || !finite(d.confidence())) {
        ++dropped.non_finite;
        return false;
    }
    out = Eigen::Vector2d(d.x(), d.y()) * kMmToM;
    if (!on_field(out)) {
        ++dropped.out_of_field;
        return false;
    }
    return true;
}

void add_robots(const google::protobuf::RepeatedPtrField<proto::SSL_DetectionRobot>& in, TeamColor team,
                DetectionFrame& frame, DroppedDetections& dropped) {
    for (const auto& r : in) {
        RobotObservation o;
        if (!position_of(r, o.pos_m, dropped)) continue;
        if (!r.has_robot_id() || r.robot_id() > kMaxRobotId) {
            ++dropped.bad_robot_id;
            continue;
        }
        o.team = team;
        o.id = static_cast<std::uint8_t>(r.robot_id());
        o.confidence = r.confidence();
        if (r.has_orientation()) {
            if (!finite(r.orientation())) {
                ++dropped.non_finite;
                continue;
            }
            o.theta_rad = std::remainder(static_cast<double>(r.orientation()), 2.0 * std::numbers::pi);
            o.has_theta = true;
        }
        frame.robots.push_back(o);
    }
}

Result<DetectionFrame, DecodeError> convert(const proto::SSL_DetectionFrame& d, DroppedDetections& dropped) {
    if (!finite(d.t_capture()) || !finite(d.t_sent()) || d.t_capture() < 0.0 || d.t_sent() < 0.0) {
        return fail(DecodeError::BadTimestamp, "t_capture/t_sent not finite and non-negative");
    }
    if (d.camera_id() > kMaxCameraId) {
        return fail(DecodeError::BadCameraId,
                    "camera_id " + std::to_string(d.camera_id()) + " > " + std::to_string(kMaxCameraId));
    }
    if (static_cast<std::size_t>(d.balls_size()) > kMaxBallsPerFrame ||
        static_cast<std::size_t>(d.robots_yellow_size()) > kMaxRobotsPerTeam ||
        static_cast<std::size_t>(d.robots_blue_size()) > kMaxRobotsPerTeam) {
        return fail(DecodeError::TooManyObjects, "more detections than any real camera reports");
    }
    DetectionFrame f;
    f.camera_id = d.camera_id();
    f.frame_number = d.frame_number();
    f.t_capture_s = d.t_capture();
    f.t_sent_s = d.t_sent();
    f.balls.reserve(static_cast<std::size_t>(d.balls_size()));
    for (const auto& b : d.balls()) {
        BallObservation o;
        if (!position_of(b, o.pos_m, dropped)) continue;
        o.confidence = b.confidence();
        f.balls.push_back(o);
    }
    f.robots.reserve(static_cast<std::size_t>(d.robots_yellow_size() + d.robots_blue_size()));
    add_robots(d.robots_yellow(), TeamColor::Yellow, f, dropped);
    add_robots(d.robots_blue(), TeamColor::Blue, f, dropped);
    return f;
}

template <typename Wrapper>
bool parse(std::span<const std::uint8_t> bytes, Wrapper& w) {
    // Partial parse + IsInitialized: the same check as ParseFromArray (all required
    // fields present) without protobuf logging an error for every hostile packet.
    return w.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size())) && w.IsInitialized();
}

// A message whose only problem is a missing required field inside the geometry or the
// detection still parses: each half is checked on its own.
template <typename Wrapper>
bool parse_halves(std::span<const std::uint8_t> bytes, Wrapper& w) {
    return w.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size()));
}

VisionSource source_of(const proto::SSL_WrapperPacket& w, DecodedPacket& out) {
    if (!w.has_source()) return VisionSource::Unknown;
    if (w.source() >= 0 && w.source() <= static_cast<int>(VisionSource::ErForceSim)) {
        return static_cast<VisionSource>(w.source());
    }
    out.unknown_source = static_cast<std::uint32_t>(w.source());
    return VisionSource::Unknown;
}

template <typename Wrapper>
Result<DecodedPacket, DecodeError> decode(const Wrapper& wrapper, DroppedDetections& drop) {
    if (!wrapper.has_detection() && !wrapper.has_geometry()) {
        return fail(DecodeError::Empty, "wrapper has neither detection nor geometry");
    }
    DecodedPacket out;
    if (wrapper.has_detection()) {
        if (!wrapper.detection().IsInitialized()) {
            out.refused_detection = RefusedPart{DecodeError::NotProtobuf, "detection frame lacks a required field"};
        } else if (auto frame = convert(wrapper.detection(), drop); frame) {
            out.detection = std::move(frame.value());
        } else {
            out.refused_detection = RefusedPart{frame.error(), frame.message()};
        }
    }
    if (wrapper.has_geometry()) {
        if (!wrapper.geometry().IsInitialized()) {
            out.refused_geometry = RefusedPart{DecodeError::BadGeometry, "geometry lacks a required field"};
        } else if (auto g = detail::convert(wrapper.geometry()); g) {
            out.geometry = std::move(g.value().field);
            out.cameras = std::move(g.value().cameras);
            out.ball_models = g.value().ball_models;
        } else {
            out.refused_geometry = RefusedPart{g.error(), g.message()};
        }
    }
    if (!out.detection && !out.geometry) {
        const RefusedPart& why = out.refused_detection ? *out.refused_detection : *out.refused_geometry;
        return fail(why.error, why.message);
    }
    return out;
}

}  // namespace

std::string_view name(DecodeError e) {
    switch (e) {
        case DecodeError::TooLarge: return "too-large";
        case DecodeError::NotProtobuf: return "not-protobuf";
        case DecodeError::Empty: return "empty";
        case DecodeError::BadTimestamp: return "bad-timestamp";
        case DecodeError::BadCameraId: return "bad-camera-id";
        case DecodeError::TooManyObjects: return "too-many-objects";
        case DecodeError::BadGeometry: return "bad-geometry";
    }
    return "unknown";
}

std::uint64_t VisionStats::refused_total() const { return std::accumulate(refused.begin(), refused.end(), 0ull); }

void VisionStats::count_accepted(const DecodedPacket& p) {
    ++accepted;
    if (p.refused_detection) ++parts_refused[static_cast<std::size_t>(p.refused_detection->error)];
    if (p.refused_geometry) ++parts_refused[static_cast<std::size_t>(p.refused_geometry->error)];
    if (p.unknown_source) ++unknown_source;
}

Result<DecodedPacket, DecodeError> decode_vision(std::span<const std::uint8_t> bytes, DroppedDetections* dropped,
                                                 Format format) {
    if (bytes.size() > kMaxPacketBytes) return fail(DecodeError::TooLarge, "packet larger than a UDP datagram");
    DroppedDetections local;
    DroppedDetections& drop = dropped != nullptr ? *dropped : local;
    if (format == Format::Legacy2010) {
        proto::legacy::SSL_WrapperPacket wrapper;
        if (!parse_halves(bytes, wrapper)) return fail(DecodeError::NotProtobuf, "not an SSL-Vision 2010 packet");
        return decode(wrapper, drop);
    }
    proto::SSL_WrapperPacket wrapper;
    if (!parse_halves(bytes, wrapper)) return fail(DecodeError::NotProtobuf, "not an SSL_WrapperPacket");
    auto out = decode(wrapper, drop);
    if (out) out.value().source = source_of(wrapper, out.value());
    return out;
}

std::optional<Format> guess_vision_format(std::span<const std::uint8_t> bytes) {
    if (bytes.size() > kMaxPacketBytes) return std::nullopt;
    proto::legacy::SSL_WrapperPacket legacy;
    if (parse(bytes, legacy) && legacy.has_geometry()) return Format::Legacy2010;
    proto::SSL_WrapperPacket current;
    if (parse(bytes, current) && (current.has_detection() || current.has_geometry())) return Format::Current;
    return std::nullopt;
}

}  // namespace rd::vision
