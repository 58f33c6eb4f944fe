#pragma once
// One immutable picture of the game per vision frame, in the team-relative frame:
// our goal at -x, positions in metres, angles in radians, rates per second. Every
// position in it is team-relative, including those inside the referee message and the
// field markings (the cameras' calibration excepted, see below).
// Every field is visited by world::walk (snapshot_walk.hpp): digests and the view's
// JSON go through it, and a field added here without it does not compile.
// The soccer module and the view read it; nothing writes to it after it is built.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "rd/codec/telemetry_frame.hpp"
#include "rd/referee/game_state.hpp"
#include "rd/referee/referee_message.hpp"
#include "rd/vision/types.hpp"

namespace rd::world {

struct Ball {
    Eigen::Vector2d pos_m{0.0, 0.0};  // in flight: the floor point under its centre
    Eigen::Vector2d vel_mps{0.0, 0.0};
    double last_seen_s = 0.0;
    // A chipped ball in flight (both landing fields present only then): its centre's
    // height above a ball on the floor, and where and when (vision clock) it next lands.
    double height_m = 0.0;
    std::optional<Eigen::Vector2d> landing_m;
    std::optional<double> landing_s;
};

struct Robot {
    std::uint8_t id = 0;
    Eigen::Vector2d pos_m{0.0, 0.0};
    double theta_rad = 0.0;
    Eigen::Vector2d vel_mps{0.0, 0.0};
    double omega_radps = 0.0;
    double last_seen_s = 0.0;
};

// What one of our robots last reported over the radio (its telemetry frame), converted
// to SI units, and how old that report is at this snapshot.
struct RobotTelemetry {
    std::uint8_t id = 0;
    std::uint16_t sequence = 0;  // the robot's telemetry counter
    double battery_V = 0.0;
    double capacitor_V = 0.0;
    std::uint8_t ir_pairs_blocked = 0;  // bit i: IR pair i blocked
    bool ball_sensed = false;           // debounced, by the robot
    codec::KickerState kicker_state = codec::KickerState::Idle;
    std::array<double, codec::kWheelCount> wheel_speed_radps{};
    std::uint16_t faults = 0;  // codec::RobotFault bits
    std::uint16_t last_command_sequence = 0;
    double link_quality = 0.0;    // 0..1: valid frames / frames the robot saw
    std::int64_t receive_ns = 0;  // host clock when the report arrived
    double age_s = 0.0;           // snapshot receive_ns - receive_ns
};

// What the camera of this frame saw, before tracking, in the team frame: the view draws
// these as faint marks beside the tracked objects.
struct DetectedBall {
    Eigen::Vector2d pos_m{0.0, 0.0};
    double confidence = 0.0;
};

struct DetectedRobot {
    std::uint8_t id = 0;
    Eigen::Vector2d pos_m{0.0, 0.0};
    std::optional<double> theta_rad;  // SSL-Vision may not send one
    double confidence = 0.0;
};

struct Detections {
    std::uint32_t camera_id = 0;
    std::uint32_t frame_number = 0;
    double t_capture_s = 0.0;  // vision clock
    std::vector<DetectedBall> balls;
    std::vector<DetectedRobot> ours;  // as detected, in the camera's order
    std::vector<DetectedRobot> theirs;
};

// A game event in the team frame: why play stopped, who, where. See
// referee::GameEvent for what each field holds per event type.
struct GameEvent {
    referee::GameEventType type = referee::GameEventType::Unknown;
    std::optional<vision::TeamColor> team;
    bool ours = false;  // team is our team
    std::optional<std::uint8_t> robot;
    std::optional<std::uint8_t> other_robot;
    std::optional<Eigen::Vector2d> location_m;  // team frame, like every position here
    std::optional<Eigen::Vector2d> kick_location_m;
    std::optional<Eigen::Vector2d> end_location_m;
    std::optional<Eigen::Vector2d> ball_location_m;
    std::optional<double> speed_mps;
    std::optional<double> distance_m;
    std::optional<double> duration_s;
};

struct Referee {
    referee::GameState game;                               // phase, whose turn; ball_at_kick_m team-relative
    bool ours = false;                                     // game.team is our team
    std::optional<referee::RefereeMessage> last_message;   // positions inside converted to the team frame
    std::optional<Eigen::Vector2d> designated_position_m;  // = last_message's, for convenience
    std::uint8_t our_goalkeeper_id = 0;
    std::uint8_t their_goalkeeper_id = 0;
    std::vector<GameEvent> game_events;  // of the last message, oldest first
};

struct Snapshot {
    std::uint64_t sequence = 0;   // one per vision frame
    std::int64_t receive_ns = 0;  // host clock when the frame arrived
    double t_capture_s = 0.0;     // vision clock: the newest measurement
    double t_s = 0.0;             // vision clock: the instant everything below is predicted to
    vision::TeamColor our_color = vision::TeamColor::Yellow;
    bool flipped = false;  // team frame = vision frame rotated by pi (our goal was at +x)
    std::optional<Ball> ball;
    std::vector<Robot> ours;  // sorted by id
    std::vector<Robot> theirs;
    vision::FieldGeometry field;
    Referee referee;
    // From the latest geometry; null / none until it arrives. The cameras' calibration is
    // SSL-Vision's as sent (its own world frame: a camera model, not a position to play by).
    std::shared_ptr<const std::vector<vision::CameraInfo>> cameras;
    std::optional<vision::BallModels> ball_models;
    vision::VisionSource vision_source = vision::VisionSource::Unknown;
    std::vector<RobotTelemetry> telemetry;  // ours that have reported, sorted by id (seen by vision or not)
    Detections detections;                  // the camera frame this snapshot was made from
};

}  // namespace rd::world
