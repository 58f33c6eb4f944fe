#pragma once
// SSL-Vision data after conversion at the boundary: metres, radians, seconds, in the
// vision frame (x along the field length, origin at the centre).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rd::vision {

enum class TeamColor : std::uint8_t { Yellow = 0, Blue = 1 };

inline constexpr std::uint32_t kMaxRobotId = 15;      // SSL pattern ids 0..15
inline constexpr std::uint32_t kMaxCameraId = 31;     // SSL-Vision uses up to 8; generous
inline constexpr std::size_t kMaxBallsPerFrame = 32;  // more is noise or an attack
inline constexpr std::size_t kMaxRobotsPerTeam = 32;
inline constexpr double kMaxAbsCoordinate_m = 20.0;  // far outside any SSL field

struct BallObservation {
    Eigen::Vector2d pos_m{0.0, 0.0};
    double confidence = 0.0;
};

struct RobotObservation {
    TeamColor team = TeamColor::Yellow;
    std::uint8_t id = 0;
    Eigen::Vector2d pos_m{0.0, 0.0};
    double theta_rad = 0.0;
    bool has_theta = false;
    double confidence = 0.0;
};

struct DetectionFrame {
    std::uint32_t camera_id = 0;
    std::uint32_t frame_number = 0;
    double t_capture_s = 0.0;  // SSL-Vision's clock
    double t_sent_s = 0.0;
    std::vector<BallObservation> balls;
    std::vector<RobotObservation> robots;
};

// SSL_FieldShapeType, with the wire's numbers.
enum class FieldShape : std::uint8_t {
    Undefined = 0,
    CenterCircle,
    TopTouchLine,
    BottomTouchLine,
    LeftGoalLine,
    RightGoalLine,
    HalfwayLine,
    CenterLine,
    LeftPenaltyStretch,
    RightPenaltyStretch,
    LeftFieldLeftPenaltyStretch,
    LeftFieldRightPenaltyStretch,
    RightFieldLeftPenaltyStretch,
    RightFieldRightPenaltyStretch,
};
inline constexpr std::size_t kFieldShapeCount = 14;

struct FieldLine {
    std::string name;
    FieldShape shape = FieldShape::Undefined;  // from the type, else from the name
    Eigen::Vector2d p1_m{0.0, 0.0};            // on the centre of the line
    Eigen::Vector2d p2_m{0.0, 0.0};
    double thickness_m = 0.0;
};

struct FieldArc {
    std::string name;
    FieldShape shape = FieldShape::Undefined;
    Eigen::Vector2d center_m{0.0, 0.0};
    double radius_m = 0.0;
    double a1_rad = 0.0;  // counter-clockwise from a1 to a2
    double a2_rad = 0.0;
    double thickness_m = 0.0;
};

struct FieldMarkings {
    std::vector<FieldLine> lines;
    std::vector<FieldArc> arcs;
};

// Where a size came from.
enum class SizeSource : std::uint8_t {
    Default,  // the Division A value below; the vision sent nothing for it
    Message,  // the field-size message
    Lines,    // derived from the field lines or arcs (grSim, ER-Force's simulator)
    Legacy,   // derived from SSL-Vision 2010's geometry (defense radius and stretch)
};

// Defaults are the SSL Division A field (2024 rules), used until geometry arrives and
// for each size the geometry leaves out.
struct FieldGeometry {
    double length_m = 12.0;
    double width_m = 9.0;
    double goal_width_m = 1.8;
    double goal_depth_m = 0.18;
    double boundary_width_m = 0.3;  // beside the touch lines
    double penalty_area_depth_m = 1.8;
    double penalty_area_width_m = 3.6;
    double center_circle_radius_m = 0.5;
    double line_thickness_m = 0.01;
    double goal_center_to_penalty_mark_m = 8.0;
    double goal_height_m = 0.155;
    double ball_radius_m = 0.0215;
    double max_robot_radius_m = 0.09;
    double boundary_width_goal_line_m = 0.3;  // behind the goal lines (= boundary_width_m if not sent)
    std::optional<double> goal_substitution_area_width_m;
    SizeSource penalty_area_from = SizeSource::Default;
    SizeSource center_circle_from = SizeSource::Default;
    std::shared_ptr<const FieldMarkings> markings;  // null: none sent; shared, snapshots copy it often
    bool from_vision = false;                       // false: the defaults above
};

// SSL_BallModelStraightTwoPhase as decelerations (positive): the ball slides at
// slide_decel until its speed is k_switch times the kick speed, then rolls.
struct BallModelTwoPhase {
    double slide_decel_mps2 = 0.0;
    double roll_decel_mps2 = 0.0;
    double k_switch = 0.0;
};

struct BallModelChip {
    double damping_xy_first_hop = 0.0;
    double damping_xy_other_hops = 0.0;
    double damping_z = 0.0;
};

struct BallModels {
    std::optional<BallModelTwoPhase> straight_two_phase;
    std::optional<BallModelChip> chip_fixed_loss;
};

// One camera's calibration; the derived world position (for chip reconstruction and
// overlap weighting) when SSL-Vision sends it.
struct CameraInfo {
    std::uint32_t id = 0;
    double focal_length_px = 0.0;
    Eigen::Vector2d principal_point_px{0.0, 0.0};
    double distortion = 0.0;
    std::array<double, 4> q{};  // q0..q3 as sent: the world-to-camera rotation quaternion
    Eigen::Vector3d translation_m{0.0, 0.0, 0.0};
    std::optional<Eigen::Vector3d> position_m;  // derived_camera_world_t{x,y,z}
    std::optional<std::uint32_t> image_width_px;
    std::optional<std::uint32_t> image_height_px;
};

// SSL_WrapperPacket.source, with the wire's numbers.
enum class VisionSource : std::uint8_t {
    Unknown = 0,
    Other,
    SslVision,
    VisionProcessor,
    GrSim,
    ErForceSim,
};

// The wire format a packet is in: SSL-Vision 2014 (port 10006, log type 4, simulators'
// 10020) or SSL-Vision 2010 (port 10005, log type 2).
enum class Format : std::uint8_t { Current, Legacy2010 };

struct VisionPacket {
    std::optional<DetectionFrame> detection;
    std::optional<FieldGeometry> geometry;
    std::vector<CameraInfo> cameras;  // from the geometry
    std::optional<BallModels> ball_models;
    VisionSource source = VisionSource::Unknown;
    std::optional<std::uint32_t> unknown_source;  // a source number this build does not know
};

}  // namespace rd::vision
