// Geometry as the league's senders put it on the wire, built byte by byte from the
// published field numbers.
#include <cmath>

#include "rd/vision/decode.hpp"
#include "rd/vision/encode.hpp"
#include "ssl_samples.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;
using namespace rd::testkit;
using vision::FieldShape;
using vision::SizeSource;

namespace {

Wire geometry_packet(const Wire& field) { return Wire().message(2, Wire().message(1, field)); }

// Sizes 1-5 of a Division A field.
Wire division_a() { return Wire().varint(1, 12000).varint(2, 9000).varint(3, 1800).varint(4, 180).varint(5, 300); }

const vision::FieldLine* line(const vision::FieldGeometry& g, FieldShape s) {
    for (const auto& l : g.markings->lines) {
        if (l.shape == s) return &l;
    }
    return nullptr;
}

}  // namespace

TEST_GROUP(GeometryWire){};

// Every field of SSL_GeometryFieldSize, 1-17, by number.
TEST(GeometryWire, EveryFieldSizeFieldInMetres) {
    Wire f = division_a();
    f.varint(8, 1800).varint(9, 3600);  // penalty area
    f.varint(10, 500).varint(11, 10).varint(12, 8000).varint(13, 155);
    f.f32(14, 21.5f).f32(15, 90.0f);
    f.varint(16, 250).varint(17, 1200);
    f.message(6, ssl::field_line("LeftGoalLine", -6000, -4500, -6000, 4500, 4));
    f.message(7, ssl::field_arc("CenterCircle", 0, 0, 500, 1));
    const auto r = vision::decode_vision(geometry_packet(f).bytes());
    CHECK(r.ok());
    const vision::FieldGeometry& g = *r.value().geometry;
    DOUBLES_EQUAL(12.0, g.length_m, 1e-12);
    DOUBLES_EQUAL(9.0, g.width_m, 1e-12);
    DOUBLES_EQUAL(1.8, g.goal_width_m, 1e-12);
    DOUBLES_EQUAL(0.18, g.goal_depth_m, 1e-12);
    DOUBLES_EQUAL(0.3, g.boundary_width_m, 1e-12);
    DOUBLES_EQUAL(1.8, g.penalty_area_depth_m, 1e-12);
    DOUBLES_EQUAL(3.6, g.penalty_area_width_m, 1e-12);
    CHECK(g.penalty_area_from == SizeSource::Message);
    DOUBLES_EQUAL(0.5, g.center_circle_radius_m, 1e-12);
    CHECK(g.center_circle_from == SizeSource::Message);
    DOUBLES_EQUAL(0.01, g.line_thickness_m, 1e-12);
    DOUBLES_EQUAL(8.0, g.goal_center_to_penalty_mark_m, 1e-12);
    DOUBLES_EQUAL(0.155, g.goal_height_m, 1e-12);
    DOUBLES_EQUAL(0.0215, g.ball_radius_m, 1e-9);
    DOUBLES_EQUAL(0.09, g.max_robot_radius_m, 1e-9);
    DOUBLES_EQUAL(0.25, g.boundary_width_goal_line_m, 1e-12);
    DOUBLES_EQUAL(1.2, *g.goal_substitution_area_width_m, 1e-12);
    LONGS_EQUAL(1, g.markings->lines.size());
    CHECK(g.markings->lines[0].shape == FieldShape::LeftGoalLine);
    DOUBLES_EQUAL(-6.0, g.markings->lines[0].p1_m.x(), 1e-9);
    DOUBLES_EQUAL(4.5, g.markings->lines[0].p2_m.y(), 1e-9);
    DOUBLES_EQUAL(0.01, g.markings->lines[0].thickness_m, 1e-9);
    CHECK(g.markings->arcs[0].shape == FieldShape::CenterCircle);
    DOUBLES_EQUAL(2.0 * 3.14159265, g.markings->arcs[0].a2_rad, 1e-6);
    // Without field 16 the goal-line boundary is the touch-line one.
    const auto plain = vision::decode_vision(geometry_packet(division_a()).bytes());
    DOUBLES_EQUAL(0.3, plain.value().geometry->boundary_width_goal_line_m, 1e-12);
    CHECK_FALSE(plain.value().geometry->goal_substitution_area_width_m.has_value());
    CHECK(plain.value().geometry->markings == nullptr);
}

TEST(GeometryWire, GrSimLinesOnlyGiveThePenaltyAreaAndCentreCircle) {
    const Wire packet = Wire().message(2, Wire().message(1, ssl::grsim_division_b_field()));
    const auto r = vision::decode_vision(packet.bytes());
    CHECK(r.ok());
    const vision::FieldGeometry& g = *r.value().geometry;
    DOUBLES_EQUAL(9.0, g.length_m, 1e-9);
    DOUBLES_EQUAL(6.0, g.width_m, 1e-9);
    DOUBLES_EQUAL(1.0, g.penalty_area_depth_m, 1e-6);  // not Division A's 1.8
    DOUBLES_EQUAL(2.0, g.penalty_area_width_m, 1e-6);  // not 3.6
    CHECK(g.penalty_area_from == SizeSource::Lines);
    DOUBLES_EQUAL(0.5, g.center_circle_radius_m, 1e-9);
    CHECK(g.center_circle_from == SizeSource::Lines);
    // Shapes by name (grSim sends no type).
    LONGS_EQUAL(12, g.markings->lines.size());
    CHECK(line(g, FieldShape::RightFieldRightPenaltyStretch) != nullptr);
    CHECK(line(g, FieldShape::HalfwayLine) != nullptr);
    CHECK(g.markings->arcs[0].shape == FieldShape::CenterCircle);
}

// Only the side lines of the penalty area (no stretch), typed and oddly named.
TEST(GeometryWire, PenaltyAreaFromTheSideLinesAndShapeByType) {
    Wire f;
    f.varint(1, 9000).varint(2, 6000).varint(3, 1000).varint(4, 180).varint(5, 300);
    f.message(6, ssl::field_line("a", -4500, -1000, -3500, -1000, 10));  // LeftFieldLeftPenaltyStretch
    f.message(6, ssl::field_line("b", -4500, 1000, -3500, 1000, 11));    // LeftFieldRightPenaltyStretch
    f.message(6, ssl::field_line("HalfwayLine", 0, -3000, 0, 3000, 2));  // the type wins over the name
    const auto r = vision::decode_vision(geometry_packet(f).bytes());
    const vision::FieldGeometry& g = *r.value().geometry;
    DOUBLES_EQUAL(1.0, g.penalty_area_depth_m, 1e-6);
    DOUBLES_EQUAL(2.0, g.penalty_area_width_m, 1e-6);
    CHECK(g.penalty_area_from == SizeSource::Lines);
    CHECK(g.markings->lines[2].shape == FieldShape::TopTouchLine);
    CHECK(g.center_circle_from == SizeSource::Default);
}

TEST(GeometryWire, SizesFromTheMessageWinOverTheLines) {
    Wire f = ssl::grsim_division_b_field();
    f.varint(8, 1200).varint(9, 2400).varint(10, 600);
    const auto g = *vision::decode_vision(geometry_packet(f).bytes()).value().geometry;
    DOUBLES_EQUAL(1.2, g.penalty_area_depth_m, 1e-9);
    DOUBLES_EQUAL(0.6, g.center_circle_radius_m, 1e-9);
    CHECK(g.penalty_area_from == SizeSource::Message);
}

// SSL_GeometryData.models (3) and calib (2), and the wrapper's source (3).
TEST(GeometryWire, BallModelsCamerasAndSource) {
    const Wire two_phase = Wire().f64(1, -3.0).f64(2, -0.26).f64(3, 0.69);
    const Wire chip = Wire().f64(1, 0.75).f64(2, 0.95).f64(3, 0.5);
    Wire calib;
    calib.varint(1, 2).f32(2, 560.f).f32(3, 390.f).f32(4, 290.f).f32(5, 0.1f);
    calib.f32(6, 0.7f).f32(7, -0.7f).f32(8, 0.01f).f32(9, 0.02f).f32(10, 120.f).f32(11, -80.f).f32(12, 4000.f);
    calib.f32(13, -3000.f).f32(14, 2250.f).f32(15, 4000.f).varint(16, 780).varint(17, 580);
    Wire data;
    data.message(1, division_a()).message(2, calib).message(3, Wire().message(1, two_phase).message(2, chip));
    const Wire packet = Wire().message(2, data).varint(3, 4);  // SSL_SOURCE_GRSIM
    const auto r = vision::decode_vision(packet.bytes());
    CHECK(r.ok());
    const auto& m = *r.value().ball_models;
    DOUBLES_EQUAL(3.0, m.straight_two_phase->slide_decel_mps2, 1e-12);
    DOUBLES_EQUAL(0.26, m.straight_two_phase->roll_decel_mps2, 1e-12);
    DOUBLES_EQUAL(0.69, m.straight_two_phase->k_switch, 1e-12);
    DOUBLES_EQUAL(0.75, m.chip_fixed_loss->damping_xy_first_hop, 1e-12);
    DOUBLES_EQUAL(0.5, m.chip_fixed_loss->damping_z, 1e-12);
    LONGS_EQUAL(1, r.value().cameras.size());
    const auto& cam = r.value().cameras[0];
    LONGS_EQUAL(2, cam.id);
    DOUBLES_EQUAL(560.0, cam.focal_length_px, 1e-4);
    DOUBLES_EQUAL(-3.0, cam.position_m->x(), 1e-6);
    DOUBLES_EQUAL(2.25, cam.position_m->y(), 1e-6);
    DOUBLES_EQUAL(4.0, cam.position_m->z(), 1e-6);
    DOUBLES_EQUAL(4.0, cam.translation_m.z(), 1e-6);
    LONGS_EQUAL(780, *cam.image_width_px);
    CHECK(r.value().source == vision::VisionSource::GrSim);
    // A source number from the future is kept as a number, the packet used.
    const Wire future = Wire().message(2, data).varint(3, 9);
    const auto f = vision::decode_vision(future.bytes());
    CHECK(f.value().source == vision::VisionSource::Unknown);
    LONGS_EQUAL(9, *f.value().unknown_source);
    // Our encoder writes the same numbers back.
    const auto again = vision::decode_vision(vision::encode_vision(r.value()));
    DOUBLES_EQUAL(0.26, again.value().ball_models->straight_two_phase->roll_decel_mps2, 1e-12);
    DOUBLES_EQUAL(2.25, again.value().cameras[0].position_m->y(), 1e-6);
    CHECK(again.value().source == vision::VisionSource::GrSim);
}

TEST(GeometryWire, BadBallModelOrCalibrationRefusesTheGeometry) {
    Wire data;
    data.message(1, division_a()).message(3, Wire().message(1, Wire().f64(1, -3.0).f64(2, -0.26).f64(3, 1.5)));
    const auto r = vision::decode_vision(Wire().message(2, data).bytes());
    CHECK(r.error() == vision::DecodeError::BadGeometry);
    STRCMP_CONTAINS("ball model", r.message().c_str());
    Wire nan_field = division_a();
    nan_field.f32(14, std::nanf(""));
    CHECK(vision::decode_vision(geometry_packet(nan_field).bytes()).error() == vision::DecodeError::BadGeometry);
}

// The 2010 message: 14 required int32 sizes in mm.
TEST(GeometryWire, LegacyGeometry) {
    const Wire packet = geometry_packet(ssl::legacy_field());
    const auto r = vision::decode_vision(packet.bytes(), nullptr, vision::Format::Legacy2010);
    CHECK(r.ok());
    const vision::FieldGeometry& g = *r.value().geometry;
    DOUBLES_EQUAL(6.05, g.length_m, 1e-12);
    DOUBLES_EQUAL(4.05, g.width_m, 1e-12);
    DOUBLES_EQUAL(0.25, g.boundary_width_m, 1e-12);
    DOUBLES_EQUAL(0.7, g.goal_width_m, 1e-12);
    DOUBLES_EQUAL(0.18, g.goal_depth_m, 1e-12);
    DOUBLES_EQUAL(0.01, g.line_thickness_m, 1e-12);
    DOUBLES_EQUAL(0.5, g.center_circle_radius_m, 1e-12);
    DOUBLES_EQUAL(0.75, g.goal_center_to_penalty_mark_m, 1e-12);
    // The 2010 defense area (quarter circles of 0.8 m joined by 0.35 m) as a rectangle.
    DOUBLES_EQUAL(0.8, g.penalty_area_depth_m, 1e-12);
    DOUBLES_EQUAL(1.95, g.penalty_area_width_m, 1e-12);
    CHECK(g.penalty_area_from == SizeSource::Legacy);
    // Read as the current message it would be a 10 mm field: refused, not believed.
    const auto wrong = vision::decode_vision(packet.bytes());
    CHECK(wrong.error() == vision::DecodeError::BadGeometry);
    // With a detection beside it: the detection survives either way.
    const Wire both =
        Wire().message(1, ssl::detection_frame(1, 5.0, 10.f, 20.f)).message(2, Wire().message(1, ssl::legacy_field()));
    const auto kept = vision::decode_vision(both.bytes());
    CHECK(kept.value().detection.has_value());
    CHECK(kept.value().refused_geometry.has_value());
    const auto legacy = vision::decode_vision(both.bytes(), nullptr, vision::Format::Legacy2010);
    CHECK(legacy.value().detection.has_value());
    CHECK(legacy.value().geometry.has_value());
}

TEST(GeometryWire, FormatGuessedByParsing) {
    CHECK(vision::guess_vision_format(geometry_packet(ssl::legacy_field()).bytes()) == vision::Format::Legacy2010);
    CHECK(vision::guess_vision_format(geometry_packet(ssl::grsim_division_b_field()).bytes()) ==
          vision::Format::Current);
    CHECK(vision::guess_vision_format(geometry_packet(division_a()).bytes()) == vision::Format::Current);
    CHECK(vision::guess_vision_format(Wire().message(1, ssl::detection_frame(0, 1.0, 0.f, 0.f)).bytes()) ==
          vision::Format::Current);
    CHECK_FALSE(vision::guess_vision_format(ssl::referee(1, 1, 1).bytes()).has_value());
}

TEST(GeometryWire, BadGeometryKeepsTheDetectionBesideIt) {
    Wire bad_field;
    bad_field.varint(1, 0).varint(2, 6000).varint(3, 1000).varint(4, 180).varint(5, 300);  // zero length
    const Wire packet =
        Wire().message(1, ssl::detection_frame(2, 100.0, 1200.f, -300.f)).message(2, Wire().message(1, bad_field));
    const auto r = vision::decode_vision(packet.bytes());
    CHECK(r.ok());
    CHECK(r.value().detection.has_value());
    DOUBLES_EQUAL(1.2, r.value().detection->balls.at(0).pos_m.x(), 1e-6);
    CHECK_FALSE(r.value().geometry.has_value());
    CHECK(r.value().refused_geometry->error == vision::DecodeError::BadGeometry);
    vision::VisionStats stats;
    stats.count_accepted(r.value());
    LONGS_EQUAL(1, stats.accepted);
    LONGS_EQUAL(1, stats.parts_refused[static_cast<std::size_t>(vision::DecodeError::BadGeometry)]);
    // And the other way round: a detection without its required t_sent keeps the geometry.
    const Wire no_t_sent = Wire().varint(1, 1).f64(2, 1.0).varint(4, 0);
    const Wire other = Wire().message(1, no_t_sent).message(2, Wire().message(1, division_a()));
    const auto g = vision::decode_vision(other.bytes());
    CHECK(g.value().geometry.has_value());
    CHECK_FALSE(g.value().detection.has_value());
    CHECK(g.value().refused_detection.has_value());
}
