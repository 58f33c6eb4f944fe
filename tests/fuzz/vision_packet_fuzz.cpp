// The vision packet path over arbitrary bytes, in both wire formats (2014 and 2010):
// decode, then the tracker and a world snapshot for whatever was accepted. Properties
// beyond "no crash, no UB" (ASan/UBSan):
//  - an accepted frame holds only finite positions within the field bounds, valid ids
//    and wrapped angles;
//  - an accepted geometry holds only finite, positive, plausible sizes, finite lines,
//    arcs and camera positions, and ball models within their ranges;
//  - an accepted packet has a detection or a geometry, and says which half it refused;
//  - the format guess names a format the packet parses in;
//  - refused packets leave the pipeline's snapshot count unchanged.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numbers>

#include "rd/perception/pipeline.hpp"
#include "rd/vision/decode.hpp"

namespace {

void check_frame(const rd::vision::DetectionFrame& f) {
    using namespace rd::vision;
    const auto ok = [](const Eigen::Vector2d& p) {
        return p.allFinite() && std::abs(p.x()) <= kMaxAbsCoordinate_m && std::abs(p.y()) <= kMaxAbsCoordinate_m;
    };
    if (f.balls.size() > kMaxBallsPerFrame || f.camera_id > kMaxCameraId || !std::isfinite(f.t_capture_s)) {
        std::abort();
    }
    for (const auto& b : f.balls) {
        if (!ok(b.pos_m)) std::abort();
    }
    for (const auto& r : f.robots) {
        if (!ok(r.pos_m) || r.id > kMaxRobotId || !(std::abs(r.theta_rad) <= std::numbers::pi + 1e-9)) std::abort();
    }
}

bool finite_point(const Eigen::Vector2d& p) {
    return p.allFinite() && p.cwiseAbs().maxCoeff() <= rd::vision::kMaxAbsCoordinate_m;
}

void check_geometry(const rd::vision::DecodedPacket& p) {
    const rd::vision::FieldGeometry& g = *p.geometry;
    const double sizes[] = {g.length_m,
                            g.width_m,
                            g.goal_width_m,
                            g.goal_depth_m,
                            g.penalty_area_depth_m,
                            g.penalty_area_width_m,
                            g.center_circle_radius_m,
                            g.line_thickness_m,
                            g.goal_height_m,
                            g.ball_radius_m,
                            g.max_robot_radius_m};
    for (const double v : sizes) {
        if (!(std::isfinite(v) && v > 0.0)) std::abort();
    }
    if (!(g.length_m >= 1.0 && g.width_m >= 1.0 && g.goal_width_m < g.width_m) || !(g.boundary_width_m >= 0.0)) {
        std::abort();
    }
    if (g.markings) {
        for (const auto& l : g.markings->lines) {
            if (!finite_point(l.p1_m) || !finite_point(l.p2_m) || !(l.thickness_m >= 0.0)) std::abort();
        }
        for (const auto& a : g.markings->arcs) {
            if (!finite_point(a.center_m) || !(a.radius_m > 0.0) || !std::isfinite(a.a1_rad)) std::abort();
        }
    }
    for (const auto& c : p.cameras) {
        if (c.id > rd::vision::kMaxCameraId || (c.position_m && !c.position_m->allFinite())) std::abort();
    }
    if (p.ball_models && p.ball_models->straight_two_phase) {
        const auto& m = *p.ball_models->straight_two_phase;
        if (!(m.roll_decel_mps2 >= 0.0 && m.roll_decel_mps2 <= 50.0 && m.k_switch > 0.0 && m.k_switch <= 1.0)) {
            std::abort();
        }
    }
}

void check(const rd::Result<rd::vision::DecodedPacket, rd::vision::DecodeError>& packet) {
    if (!packet.ok()) return;
    const auto& p = packet.value();
    if (!p.detection && !p.geometry) std::abort();
    if (p.detection) check_frame(*p.detection);
    if (p.geometry) check_geometry(p);
    if (p.detection && p.refused_detection) std::abort();
    if (p.geometry && p.refused_geometry) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using rd::vision::Format;
    const std::span<const std::uint8_t> bytes(data, size);
    const auto packet = rd::vision::decode_vision(bytes);
    check(packet);
    const auto legacy = rd::vision::decode_vision(bytes, nullptr, Format::Legacy2010);
    check(legacy);
    if (const auto guess = rd::vision::guess_vision_format(bytes)) {
        // It parses in the guessed format; its values may still be refused.
        const auto& in_format = *guess == Format::Current ? packet : legacy;
        if (!in_format.ok() && (in_format.error() == rd::vision::DecodeError::NotProtobuf ||
                                in_format.error() == rd::vision::DecodeError::Empty)) {
            std::abort();
        }
    }
    // The same bytes twice through one pipeline: the tracker sees repeated and
    // out-of-order times, which hostile senders can produce.
    rd::perception::Pipeline pipeline;
    for (int i = 0; i < 2; ++i) {
        const auto before = pipeline.stats().snapshots;
        const auto snapshot = pipeline.on_vision(i, bytes, i == 0 ? Format::Current : Format::Legacy2010);
        const bool made = snapshot != nullptr;
        if (made != (pipeline.stats().snapshots == before + 1)) std::abort();
        const auto& decoded = i == 0 ? packet : legacy;
        if (made && decoded.ok() && !decoded.value().detection) std::abort();
        if (made && snapshot->ball && !snapshot->ball->pos_m.allFinite()) std::abort();
    }
    return 0;
}
