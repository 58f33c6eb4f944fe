#include "rd/sim/vision_emitter.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "rd/vision/encode.hpp"

namespace rd::sim {

namespace {

using vision::FieldShape;

constexpr double kPi = 3.14159265358979323846;

vision::FieldLine line(const char* name, FieldShape shape, double x1, double y1, double x2, double y2, double t) {
    return {name, shape, {x1, y1}, {x2, y2}, t};
}

std::shared_ptr<const vision::FieldMarkings> markings(const FieldConfig& f) {
    auto m = std::make_shared<vision::FieldMarkings>();
    const double hl = 0.5 * f.length_m;
    const double hw = 0.5 * f.width_m;
    const double t = f.line_thickness_m;
    const double pd = f.penalty_depth_m;
    const double pw = 0.5 * f.penalty_width_m;
    m->lines = {
        line("TopTouchLine", FieldShape::TopTouchLine, -hl, hw, hl, hw, t),
        line("BottomTouchLine", FieldShape::BottomTouchLine, -hl, -hw, hl, -hw, t),
        line("LeftGoalLine", FieldShape::LeftGoalLine, -hl, -hw, -hl, hw, t),
        line("RightGoalLine", FieldShape::RightGoalLine, hl, -hw, hl, hw, t),
        line("HalfwayLine", FieldShape::HalfwayLine, 0.0, -hw, 0.0, hw, t),
        line("CenterLine", FieldShape::CenterLine, -hl, 0.0, hl, 0.0, t),
        line("LeftPenaltyStretch", FieldShape::LeftPenaltyStretch, -hl + pd, -pw, -hl + pd, pw, t),
        line("RightPenaltyStretch", FieldShape::RightPenaltyStretch, hl - pd, -pw, hl - pd, pw, t),
        line("LeftFieldLeftPenaltyStretch", FieldShape::LeftFieldLeftPenaltyStretch, -hl, -pw, -hl + pd, -pw, t),
        line("LeftFieldRightPenaltyStretch", FieldShape::LeftFieldRightPenaltyStretch, -hl, pw, -hl + pd, pw, t),
        line("RightFieldLeftPenaltyStretch", FieldShape::RightFieldLeftPenaltyStretch, hl, pw, hl - pd, pw, t),
        line("RightFieldRightPenaltyStretch", FieldShape::RightFieldRightPenaltyStretch, hl, -pw, hl - pd, -pw, t),
    };
    m->arcs = {{"CenterCircle", FieldShape::CenterCircle, {0.0, 0.0}, f.center_circle_radius_m, 0.0, 2.0 * kPi, t}};
    return m;
}

}  // namespace

vision::FieldGeometry field_geometry(const FieldConfig& f, const BallParams& ball) {
    vision::FieldGeometry g;
    g.length_m = f.length_m;
    g.width_m = f.width_m;
    g.goal_width_m = f.goal_width_m;
    g.goal_depth_m = f.goal_depth_m;
    g.boundary_width_m = f.boundary_width_m;
    g.penalty_area_depth_m = f.penalty_depth_m;
    g.penalty_area_width_m = f.penalty_width_m;
    g.center_circle_radius_m = f.center_circle_radius_m;
    g.line_thickness_m = f.line_thickness_m;
    g.goal_center_to_penalty_mark_m = f.penalty_mark_m;
    g.goal_height_m = f.goal_height_m;
    g.ball_radius_m = ball.radius_m;
    g.max_robot_radius_m = 0.09;
    g.boundary_width_goal_line_m = f.boundary_width_m;
    g.penalty_area_from = vision::SizeSource::Message;
    g.center_circle_from = vision::SizeSource::Message;
    g.markings = markings(f);
    g.from_vision = true;
    return g;
}

VisionEmitter::VisionEmitter(const FieldConfig& field, const BallParams& ball, const VisionConfig& config,
                             std::uint64_t seed, double epoch_s)
    : config_(config),
      random_(seed * 31u + 5u),
      epoch_s_(epoch_s),
      period_ns_(static_cast<std::int64_t>(std::llround(1e9 / config.frame_rate_hz))),
      geometry_(field_geometry(field, ball)) {
    models_.straight_two_phase = vision::BallModelTwoPhase{ball.slide_decel_mps2, ball.roll_decel_mps2, ball.k_switch};
    models_.chip_fixed_loss =
        vision::BallModelChip{ball.hop_damping_first, ball.hop_damping_other, ball.floor_restitution};
    const double x_min = -0.5 * field.length_m - field.boundary_width_m;
    const double y_min = -0.5 * field.width_m - field.boundary_width_m;
    const double dx = (field.length_m + 2.0 * field.boundary_width_m) / config.camera_columns;
    const double dy = (field.width_m + 2.0 * field.boundary_width_m) / config.camera_rows;
    for (int c = 0; c < config.camera_columns; ++c) {
        for (int r = 0; r < config.camera_rows; ++r) {
            const double x0 = x_min + c * dx;
            const double y0 = y_min + r * dy;
            areas_.push_back(
                {x0 - config.overlap_m, x0 + dx + config.overlap_m, y0 - config.overlap_m, y0 + dy + config.overlap_m});
            vision::CameraInfo cam;
            cam.id = static_cast<std::uint32_t>(cameras_.size());
            cam.focal_length_px = 500.0;
            cam.principal_point_px = {390.0, 290.0};
            // Looking straight down: the world turned by pi about x.
            cam.q = {1.0, 0.0, 0.0, 0.0};
            const Eigen::Vector3d at(x0 + 0.5 * dx, y0 + 0.5 * dy, config.camera_height_m);
            cam.translation_m = {-at.x(), at.y(), at.z()};
            cam.position_m = at;
            cam.image_width_px = 780;
            cam.image_height_px = 580;
            cameras_.push_back(cam);
        }
    }
}

void VisionEmitter::capture(std::int64_t now_ns, const BallState& ball, const std::vector<TruthRobot>& robots,
                            std::vector<OutgoingPacket>& out) {
    next_frame_ns_ = now_ns + period_ns_;
    const double t_capture = epoch_s_ + static_cast<double>(now_ns) * 1e-9;
    const auto deliver_ns = now_ns + static_cast<std::int64_t>(std::llround(config_.latency_s * 1e9));
    if (now_ns >= next_geometry_ns_) {
        next_geometry_ns_ = now_ns + static_cast<std::int64_t>(std::llround(config_.geometry_period_s * 1e9));
        vision::VisionPacket g;
        g.geometry = geometry_;
        g.cameras = cameras_;
        g.ball_models = models_;
        g.source = vision::VisionSource::Other;
        out.push_back({deliver_ns, vision::encode_vision(g)});
    }
    ++frame_number_;
    for (std::size_t c = 0; c < cameras_.size(); ++c) {
        if (config_.frame_drop_probability > 0.0 && random_.unit() < config_.frame_drop_probability) continue;
        const Eigen::Vector3d& cam = *cameras_[c].position_m;
        vision::DetectionFrame frame;
        frame.camera_id = cameras_[c].id;
        frame.frame_number = frame_number_;
        frame.t_capture_s = t_capture;
        frame.t_sent_s = t_capture + config_.processing_s;
        const auto missed = [&] {
            return config_.detection_miss_probability > 0.0 && random_.unit() < config_.detection_miss_probability;
        };
        // The floor point on the camera's ray through the ball's centre.
        const double z = std::max(0.0, ball.pos_m.z() - geometry_.ball_radius_m);
        const double scale = cam.z() / std::max(cam.z() - z, 0.1);
        const Eigen::Vector2d seen = cam.head<2>() + (ball.pos_m.head<2>() - cam.head<2>()) * scale;
        if (areas_[c].contains(seen) && !missed()) {
            const Eigen::Vector2d noise(random_.normal(), random_.normal());
            frame.balls.push_back({seen + config_.position_noise_m * noise, 0.95});
        }
        for (const TruthRobot& r : robots) {
            if (!areas_[c].contains(r.state.pos_m) || missed()) continue;
            vision::RobotObservation o;
            o.team = r.team;
            o.id = r.id;
            const Eigen::Vector2d noise(random_.normal(), random_.normal());
            o.pos_m = r.state.pos_m + config_.position_noise_m * noise;
            o.theta_rad = std::remainder(r.state.theta_rad + config_.angle_noise_rad * random_.normal(), 2.0 * kPi);
            o.has_theta = true;
            o.confidence = 0.98;
            frame.robots.push_back(o);
        }
        vision::VisionPacket p;
        p.detection = std::move(frame);
        p.source = vision::VisionSource::Other;
        out.push_back({deliver_ns, vision::encode_vision(p)});
    }
}

}  // namespace rd::sim
