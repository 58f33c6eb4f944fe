#include "geometry_decode.hpp"

#include <array>
#include <cmath>
#include <string_view>

namespace rd::vision::detail {

namespace {

constexpr double kMmToM = 1e-3;
constexpr std::int32_t kMaxSize_mm = 100000;
constexpr int kMaxLines = 64;  // a full field has 12-20
constexpr int kMaxArcs = 16;
constexpr std::size_t kMaxNameBytes = 64;
constexpr int kMaxCameras = static_cast<int>(kMaxCameraId) + 1;
constexpr double kMaxDecel_mps2 = 50.0;

constexpr std::array<std::string_view, kFieldShapeCount> kShapeNames{
    "Undefined",
    "CenterCircle",
    "TopTouchLine",
    "BottomTouchLine",
    "LeftGoalLine",
    "RightGoalLine",
    "HalfwayLine",
    "CenterLine",
    "LeftPenaltyStretch",
    "RightPenaltyStretch",
    "LeftFieldLeftPenaltyStretch",
    "LeftFieldRightPenaltyStretch",
    "RightFieldLeftPenaltyStretch",
    "RightFieldRightPenaltyStretch",
};

bool positive(std::int32_t mm) { return mm > 0 && mm <= kMaxSize_mm; }
bool non_negative(std::int32_t mm) { return mm >= 0 && mm <= kMaxSize_mm; }
bool point_ok(const Eigen::Vector2d& p) { return p.allFinite() && p.cwiseAbs().maxCoeff() <= kMaxAbsCoordinate_m; }

// Sizes no SSL field has: a 2010 geometry read as the current one gives a 10 mm field.
bool plausible(const FieldGeometry& f) {
    constexpr double kMinField_m = 1.0;
    return f.length_m >= kMinField_m && f.width_m >= kMinField_m && f.goal_width_m < f.width_m &&
           f.goal_depth_m < f.length_m / 2.0;
}

Failure<DecodeError> bad(std::string what) { return fail(DecodeError::BadGeometry, std::move(what)); }

Result<FieldMarkings, DecodeError> markings(const proto::SSL_GeometryFieldSize& g) {
    if (g.field_lines_size() > kMaxLines || g.field_arcs_size() > kMaxArcs) {
        return bad("more field lines or arcs than a field has");
    }
    FieldMarkings m;
    for (const auto& l : g.field_lines()) {
        FieldLine line;
        line.name = l.name();
        line.shape = shape_of(l.has_type(), l.type(), l.name());
        line.p1_m = Eigen::Vector2d(l.p1().x(), l.p1().y()) * kMmToM;
        line.p2_m = Eigen::Vector2d(l.p2().x(), l.p2().y()) * kMmToM;
        line.thickness_m = l.thickness() * kMmToM;
        if (line.name.size() > kMaxNameBytes || !point_ok(line.p1_m) || !point_ok(line.p2_m) ||
            !(line.thickness_m >= 0.0 && line.thickness_m < 1.0)) {
            return bad("field line '" + line.name.substr(0, kMaxNameBytes) + "' out of range");
        }
        m.lines.push_back(std::move(line));
    }
    for (const auto& a : g.field_arcs()) {
        FieldArc arc;
        arc.name = a.name();
        arc.shape = shape_of(a.has_type(), a.type(), a.name());
        arc.center_m = Eigen::Vector2d(a.center().x(), a.center().y()) * kMmToM;
        arc.radius_m = a.radius() * kMmToM;
        arc.a1_rad = a.a1();
        arc.a2_rad = a.a2();
        arc.thickness_m = a.thickness() * kMmToM;
        if (arc.name.size() > kMaxNameBytes || !point_ok(arc.center_m) ||
            !(arc.radius_m > 0.0 && arc.radius_m <= kMaxAbsCoordinate_m) || !std::isfinite(arc.a1_rad) ||
            !std::isfinite(arc.a2_rad) || !(arc.thickness_m >= 0.0 && arc.thickness_m < 1.0)) {
            return bad("field arc '" + arc.name.substr(0, kMaxNameBytes) + "' out of range");
        }
        m.arcs.push_back(std::move(arc));
    }
    return m;
}

const FieldLine* find(const FieldMarkings& m, FieldShape shape) {
    for (const auto& l : m.lines) {
        if (l.shape == shape) return &l;
    }
    return nullptr;
}

// The penalty area from the lines, as grSim and ER-Force's simulator send it: the
// stretch parallel to the goal line gives depth and width; else the two lines from
// the goal line to the stretch.
bool penalty_area_from_lines(const FieldMarkings& m, FieldGeometry& f) {
    const double goal_line_x = f.length_m / 2.0;
    for (const FieldShape s : {FieldShape::LeftPenaltyStretch, FieldShape::RightPenaltyStretch}) {
        if (const FieldLine* l = find(m, s)) {
            const double depth = goal_line_x - std::abs(0.5 * (l->p1_m.x() + l->p2_m.x()));
            const double width = std::abs(l->p1_m.y() - l->p2_m.y());
            if (depth > 0.0 && width > 0.0) {
                f.penalty_area_depth_m = depth;
                f.penalty_area_width_m = width;
                return true;
            }
        }
    }
    const std::array<std::array<FieldShape, 2>, 2> sides{
        {{FieldShape::LeftFieldLeftPenaltyStretch, FieldShape::LeftFieldRightPenaltyStretch},
         {FieldShape::RightFieldLeftPenaltyStretch, FieldShape::RightFieldRightPenaltyStretch}}};
    for (const auto& pair : sides) {
        const FieldLine* a = find(m, pair[0]);
        const FieldLine* b = find(m, pair[1]);
        if (a == nullptr || b == nullptr) continue;
        const double depth = std::abs(a->p1_m.x() - a->p2_m.x());
        const double width = std::abs(0.5 * (a->p1_m.y() + a->p2_m.y()) - 0.5 * (b->p1_m.y() + b->p2_m.y()));
        if (depth > 0.0 && width > 0.0) {
            f.penalty_area_depth_m = depth;
            f.penalty_area_width_m = width;
            return true;
        }
    }
    return false;
}

bool centre_circle_from_arcs(const FieldMarkings& m, FieldGeometry& f) {
    for (const auto& a : m.arcs) {
        if (a.shape != FieldShape::CenterCircle) continue;
        f.center_circle_radius_m = a.radius_m;
        return true;
    }
    return false;
}

Result<FieldGeometry, DecodeError> convert(const proto::SSL_GeometryFieldSize& g) {
    if (!positive(g.field_length()) || !positive(g.field_width()) || !positive(g.goal_width()) ||
        !positive(g.goal_depth()) || !non_negative(g.boundary_width())) {
        return bad("field, goal or boundary size out of range");
    }
    FieldGeometry f;
    f.length_m = g.field_length() * kMmToM;
    f.width_m = g.field_width() * kMmToM;
    f.goal_width_m = g.goal_width() * kMmToM;
    f.goal_depth_m = g.goal_depth() * kMmToM;
    f.boundary_width_m = g.boundary_width() * kMmToM;
    f.boundary_width_goal_line_m = f.boundary_width_m;
    if (!plausible(f))
        return bad("field " + std::to_string(g.field_length()) + " x " + std::to_string(g.field_width()) +
                   " mm with a " + std::to_string(g.goal_width()) + " mm goal is not a field");
    const auto optional_mm = [](bool has, std::int32_t mm, bool zero_ok, double& out) {
        if (!has) return true;
        if (!(zero_ok ? non_negative(mm) : positive(mm))) return false;
        out = mm * kMmToM;
        return true;
    };
    const auto optional_float_mm = [](bool has, float mm, double& out) {
        if (!has) return true;
        if (!(std::isfinite(mm) && mm > 0.0f && mm < 1000.0f)) return false;
        out = mm * kMmToM;
        return true;
    };
    double substitution = 0.0;
    if (!optional_mm(g.has_center_circle_radius(), g.center_circle_radius(), false, f.center_circle_radius_m) ||
        !optional_mm(g.has_line_thickness(), g.line_thickness(), false, f.line_thickness_m) ||
        !optional_mm(g.has_goal_center_to_penalty_mark(), g.goal_center_to_penalty_mark(), false,
                     f.goal_center_to_penalty_mark_m) ||
        !optional_mm(g.has_goal_height(), g.goal_height(), false, f.goal_height_m) ||
        !optional_float_mm(g.has_ball_radius(), g.ball_radius(), f.ball_radius_m) ||
        !optional_float_mm(g.has_max_robot_radius(), g.max_robot_radius(), f.max_robot_radius_m) ||
        !optional_mm(g.has_boundary_width_goal_line(), g.boundary_width_goal_line(), true,
                     f.boundary_width_goal_line_m) ||
        !optional_mm(g.has_goal_substitution_area_width(), g.goal_substitution_area_width(), true, substitution)) {
        return bad("a field size (10-17) out of range");
    }
    if (g.has_goal_substitution_area_width()) f.goal_substitution_area_width_m = substitution;
    if (g.has_center_circle_radius()) f.center_circle_from = SizeSource::Message;
    if (g.has_penalty_area_depth() && g.has_penalty_area_width()) {
        if (!positive(g.penalty_area_depth()) || !positive(g.penalty_area_width())) {
            return bad("penalty area size out of range");
        }
        f.penalty_area_depth_m = g.penalty_area_depth() * kMmToM;
        f.penalty_area_width_m = g.penalty_area_width() * kMmToM;
        f.penalty_area_from = SizeSource::Message;
    }
    auto m = markings(g);
    if (!m) return fail(m.error(), m.message());
    // Simulators send no penalty or centre-circle sizes, only the lines they draw.
    if (f.penalty_area_from == SizeSource::Default && penalty_area_from_lines(m.value(), f)) {
        f.penalty_area_from = SizeSource::Lines;
    }
    if (f.center_circle_from == SizeSource::Default && centre_circle_from_arcs(m.value(), f)) {
        f.center_circle_from = SizeSource::Lines;
    }
    if ((f.penalty_area_from != SizeSource::Default &&
         (f.penalty_area_depth_m >= f.length_m / 2.0 || f.penalty_area_width_m >= f.width_m)) ||
        (f.center_circle_from != SizeSource::Default && f.center_circle_radius_m >= f.width_m / 2.0)) {
        return bad("penalty area or centre circle larger than the field");
    }
    if (!m.value().lines.empty() || !m.value().arcs.empty()) {
        f.markings = std::make_shared<const FieldMarkings>(std::move(m.value()));
    }
    f.from_vision = true;
    return f;
}

Result<std::vector<CameraInfo>, DecodeError> cameras(
    const google::protobuf::RepeatedPtrField<proto::SSL_GeometryCameraCalibration>& calib) {
    if (calib.size() > kMaxCameras) return bad("more camera calibrations than camera ids");
    std::vector<CameraInfo> out;
    out.reserve(static_cast<std::size_t>(calib.size()));
    for (const auto& c : calib) {
        CameraInfo cam;
        cam.id = c.camera_id();
        cam.focal_length_px = c.focal_length();
        cam.principal_point_px = {c.principal_point_x(), c.principal_point_y()};
        cam.distortion = c.distortion();
        cam.q = {c.q0(), c.q1(), c.q2(), c.q3()};
        cam.translation_m = Eigen::Vector3d(c.tx(), c.ty(), c.tz()) * kMmToM;
        const bool finite = std::isfinite(cam.focal_length_px) && cam.principal_point_px.allFinite() &&
                            std::isfinite(cam.distortion) && std::isfinite(cam.q[0]) && std::isfinite(cam.q[1]) &&
                            std::isfinite(cam.q[2]) && std::isfinite(cam.q[3]) && cam.translation_m.allFinite();
        if (cam.id > kMaxCameraId || !finite) return bad("camera calibration " + std::to_string(cam.id) + " invalid");
        if (c.has_derived_camera_world_tx() && c.has_derived_camera_world_ty() && c.has_derived_camera_world_tz()) {
            const Eigen::Vector3d p =
                Eigen::Vector3d(c.derived_camera_world_tx(), c.derived_camera_world_ty(), c.derived_camera_world_tz()) *
                kMmToM;
            if (!p.allFinite() || p.cwiseAbs().maxCoeff() > kMaxAbsCoordinate_m) {
                return bad("camera " + std::to_string(cam.id) + " position out of range");
            }
            cam.position_m = p;
        }
        if (c.has_pixel_image_width()) cam.image_width_px = c.pixel_image_width();
        if (c.has_pixel_image_height()) cam.image_height_px = c.pixel_image_height();
        out.push_back(cam);
    }
    return out;
}

Result<BallModels, DecodeError> ball_models(const proto::SSL_GeometryModels& m) {
    BallModels out;
    if (m.has_straight_two_phase()) {
        const auto& s = m.straight_two_phase();
        // "Should be negative" says the format; a sender that gives magnitudes means the same.
        const BallModelTwoPhase b{std::abs(s.acc_slide()), std::abs(s.acc_roll()), s.k_switch()};
        if (!(b.slide_decel_mps2 <= kMaxDecel_mps2) || !(b.roll_decel_mps2 <= kMaxDecel_mps2) ||
            !(b.k_switch > 0.0 && b.k_switch <= 1.0)) {
            return bad("straight two-phase ball model out of range");
        }
        out.straight_two_phase = b;
    }
    if (m.has_chip_fixed_loss()) {
        const auto& c = m.chip_fixed_loss();
        const auto unit = [](double v) { return v >= 0.0 && v <= 1.0; };
        if (!unit(c.damping_xy_first_hop()) || !unit(c.damping_xy_other_hops()) || !unit(c.damping_z())) {
            return bad("chip ball model out of range");
        }
        out.chip_fixed_loss = BallModelChip{c.damping_xy_first_hop(), c.damping_xy_other_hops(), c.damping_z()};
    }
    return out;
}

}  // namespace

FieldShape shape_of(bool has_type, int type, const std::string& name) {
    if (has_type && type > 0 && static_cast<std::size_t>(type) < kFieldShapeCount) return static_cast<FieldShape>(type);
    for (std::size_t i = 1; i < kShapeNames.size(); ++i) {
        if (name == kShapeNames[i]) return static_cast<FieldShape>(i);
    }
    return FieldShape::Undefined;
}

Result<Geometry, DecodeError> convert(const proto::SSL_GeometryData& g) {
    Geometry out;
    auto field = convert(g.field());
    if (!field) return fail(field.error(), field.message());
    out.field = std::move(field.value());
    auto cams = cameras(g.calib());
    if (!cams) return fail(cams.error(), cams.message());
    out.cameras = std::move(cams.value());
    if (g.has_models()) {
        auto models = ball_models(g.models());
        if (!models) return fail(models.error(), models.message());
        out.ball_models = models.value();
    }
    return out;
}

Result<Geometry, DecodeError> convert(const proto::legacy::SSL_GeometryData& g) {
    const auto& l = g.field();
    if (!positive(l.field_length()) || !positive(l.field_width()) || !positive(l.goal_width()) ||
        !positive(l.goal_depth()) || !non_negative(l.boundary_width()) || !positive(l.line_width()) ||
        !positive(l.center_circle_radius()) || !positive(l.defense_radius()) || !non_negative(l.defense_stretch()) ||
        !positive(l.penalty_spot_from_field_line_dist())) {
        return bad("2010 geometry size out of range");
    }
    Geometry out;
    FieldGeometry& f = out.field;
    f.length_m = l.field_length() * kMmToM;
    f.width_m = l.field_width() * kMmToM;
    f.goal_width_m = l.goal_width() * kMmToM;
    f.goal_depth_m = l.goal_depth() * kMmToM;
    f.boundary_width_m = l.boundary_width() * kMmToM;
    f.boundary_width_goal_line_m = f.boundary_width_m;
    f.line_thickness_m = l.line_width() * kMmToM;
    f.center_circle_radius_m = l.center_circle_radius() * kMmToM;
    f.center_circle_from = SizeSource::Message;
    // The 2010 defense area: quarter circles of defense_radius around the goal posts
    // joined by defense_stretch; its bounding rectangle stands in for the penalty area.
    f.penalty_area_depth_m = l.defense_radius() * kMmToM;
    f.penalty_area_width_m = (2.0 * l.defense_radius() + l.defense_stretch()) * kMmToM;
    f.penalty_area_from = SizeSource::Legacy;
    f.goal_center_to_penalty_mark_m = l.penalty_spot_from_field_line_dist() * kMmToM;
    if (!plausible(f) || f.penalty_area_depth_m >= f.length_m / 2.0 || f.penalty_area_width_m >= f.width_m) {
        return bad("2010 geometry is not a field");
    }
    f.from_vision = true;
    auto cams = cameras(g.calib());
    if (!cams) return fail(cams.error(), cams.message());
    out.cameras = std::move(cams.value());
    return out;
}

}  // namespace rd::vision::detail

namespace rd::vision {

std::string_view name(FieldShape s) {
    const auto i = static_cast<std::size_t>(s);
    return i < detail::kShapeNames.size() ? detail::kShapeNames[i] : detail::kShapeNames[0];
}

}  // namespace rd::vision
