#include "rd/vision/encode.hpp"

#include <cmath>

#include "rd/proto/wire_bytes.hpp"
#include "ssl_vision_wrapper.pb.h"

namespace rd::vision {

namespace {

constexpr double kMToMm = 1e3;

float mm(double m) { return static_cast<float>(m * kMToMm); }
std::int32_t mm_int(double m) { return static_cast<std::int32_t>(std::lround(m * kMToMm)); }

void fill(proto::SSL_DetectionRobot& out, const RobotObservation& r) {
    out.set_confidence(static_cast<float>(r.confidence));
    out.set_robot_id(r.id);
    out.set_x(mm(r.pos_m.x()));
    out.set_y(mm(r.pos_m.y()));
    if (r.has_theta) out.set_orientation(static_cast<float>(r.theta_rad));
    out.set_pixel_x(0.0f);
    out.set_pixel_y(0.0f);
}

void fill(proto::Vector2f& out, const Eigen::Vector2d& p) {
    out.set_x(mm(p.x()));
    out.set_y(mm(p.y()));
}

void fill(proto::SSL_GeometryFieldSize& out, const FieldGeometry& g) {
    out.set_field_length(mm_int(g.length_m));
    out.set_field_width(mm_int(g.width_m));
    out.set_goal_width(mm_int(g.goal_width_m));
    out.set_goal_depth(mm_int(g.goal_depth_m));
    out.set_boundary_width(mm_int(g.boundary_width_m));
    // Sizes derived from the lines go back as the lines they came from.
    if (g.penalty_area_from != SizeSource::Lines) {
        out.set_penalty_area_depth(mm_int(g.penalty_area_depth_m));
        out.set_penalty_area_width(mm_int(g.penalty_area_width_m));
    }
    if (g.center_circle_from != SizeSource::Lines) out.set_center_circle_radius(mm_int(g.center_circle_radius_m));
    out.set_line_thickness(mm_int(g.line_thickness_m));
    out.set_goal_center_to_penalty_mark(mm_int(g.goal_center_to_penalty_mark_m));
    out.set_goal_height(mm_int(g.goal_height_m));
    out.set_ball_radius(mm(g.ball_radius_m));
    out.set_max_robot_radius(mm(g.max_robot_radius_m));
    out.set_boundary_width_goal_line(mm_int(g.boundary_width_goal_line_m));
    if (g.goal_substitution_area_width_m)
        out.set_goal_substitution_area_width(mm_int(*g.goal_substitution_area_width_m));
    if (!g.markings) return;
    for (const FieldLine& l : g.markings->lines) {
        auto* o = out.add_field_lines();
        o->set_name(l.name);
        fill(*o->mutable_p1(), l.p1_m);
        fill(*o->mutable_p2(), l.p2_m);
        o->set_thickness(mm(l.thickness_m));
        if (l.shape != FieldShape::Undefined) o->set_type(static_cast<proto::SSL_FieldShapeType>(l.shape));
    }
    for (const FieldArc& a : g.markings->arcs) {
        auto* o = out.add_field_arcs();
        o->set_name(a.name);
        fill(*o->mutable_center(), a.center_m);
        o->set_radius(mm(a.radius_m));
        o->set_a1(static_cast<float>(a.a1_rad));
        o->set_a2(static_cast<float>(a.a2_rad));
        o->set_thickness(mm(a.thickness_m));
        if (a.shape != FieldShape::Undefined) o->set_type(static_cast<proto::SSL_FieldShapeType>(a.shape));
    }
}

void fill(proto::SSL_GeometryCameraCalibration& out, const CameraInfo& c) {
    out.set_camera_id(c.id);
    out.set_focal_length(static_cast<float>(c.focal_length_px));
    out.set_principal_point_x(static_cast<float>(c.principal_point_px.x()));
    out.set_principal_point_y(static_cast<float>(c.principal_point_px.y()));
    out.set_distortion(static_cast<float>(c.distortion));
    out.set_q0(static_cast<float>(c.q[0]));
    out.set_q1(static_cast<float>(c.q[1]));
    out.set_q2(static_cast<float>(c.q[2]));
    out.set_q3(static_cast<float>(c.q[3]));
    out.set_tx(mm(c.translation_m.x()));
    out.set_ty(mm(c.translation_m.y()));
    out.set_tz(mm(c.translation_m.z()));
    if (c.position_m) {
        out.set_derived_camera_world_tx(mm(c.position_m->x()));
        out.set_derived_camera_world_ty(mm(c.position_m->y()));
        out.set_derived_camera_world_tz(mm(c.position_m->z()));
    }
    if (c.image_width_px) out.set_pixel_image_width(*c.image_width_px);
    if (c.image_height_px) out.set_pixel_image_height(*c.image_height_px);
}

void fill(proto::SSL_GeometryModels& out, const BallModels& m) {
    if (m.straight_two_phase) {
        auto* s = out.mutable_straight_two_phase();
        s->set_acc_slide(-m.straight_two_phase->slide_decel_mps2);
        s->set_acc_roll(-m.straight_two_phase->roll_decel_mps2);
        s->set_k_switch(m.straight_two_phase->k_switch);
    }
    if (m.chip_fixed_loss) {
        auto* c = out.mutable_chip_fixed_loss();
        c->set_damping_xy_first_hop(m.chip_fixed_loss->damping_xy_first_hop);
        c->set_damping_xy_other_hops(m.chip_fixed_loss->damping_xy_other_hops);
        c->set_damping_z(m.chip_fixed_loss->damping_z);
    }
}

}  // namespace

std::vector<std::uint8_t> encode_vision(const VisionPacket& packet) {
    proto::SSL_WrapperPacket w;
    if (packet.detection) {
        const DetectionFrame& f = *packet.detection;
        auto* d = w.mutable_detection();
        d->set_frame_number(f.frame_number);
        d->set_t_capture(f.t_capture_s);
        d->set_t_sent(f.t_sent_s);
        d->set_camera_id(f.camera_id);
        for (const BallObservation& b : f.balls) {
            auto* o = d->add_balls();
            o->set_confidence(static_cast<float>(b.confidence));
            o->set_x(mm(b.pos_m.x()));
            o->set_y(mm(b.pos_m.y()));
            o->set_pixel_x(0.0f);
            o->set_pixel_y(0.0f);
        }
        for (const RobotObservation& r : f.robots) {
            fill(r.team == TeamColor::Yellow ? *d->add_robots_yellow() : *d->add_robots_blue(), r);
        }
    }
    if (packet.geometry) {
        auto* geometry = w.mutable_geometry();
        fill(*geometry->mutable_field(), *packet.geometry);
        for (const CameraInfo& c : packet.cameras) fill(*geometry->add_calib(), c);
        if (packet.ball_models) fill(*geometry->mutable_models(), *packet.ball_models);
    }
    if (packet.source != VisionSource::Unknown) w.set_source(static_cast<int>(packet.source));
    return proto::bytes_of(w);
}

}  // namespace rd::vision
