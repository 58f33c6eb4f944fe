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

// Who reported on one of our robots: the robot itself (its telemetry frame over our
// radio), or the simulator it plays on (grSim's robot status, the simulation protocol's
// robot feedback: rd on another simulator through grsim: or simctl:).
enum class TelemetrySource : std::uint8_t { Robot, Simulator };

// A kick the simulator saw one of our robots make.
struct KickSeen {
    codec::KickKind kind = codec::KickKind::Straight;
    std::int64_t receive_ns = 0;  // host clock when the report arrived
    double age_s = 0.0;           // snapshot receive_ns - receive_ns
};

// What one of our robots last reported, converted to SI units, and how old that report
// is at this snapshot. A robot reports every field; a simulator only whether the ball
// touches the robot (and grSim a kick): the rest is absent, not made up. grSim reports a
// robot only when that changes, so an old simulator report still holds (age_s says when it
// came, not that the robot went quiet), and a robot it never reported has no entry.
struct RobotTelemetry {
    std::uint8_t id = 0;
    TelemetrySource source = TelemetrySource::Robot;
    std::optional<std::uint16_t> sequence;  // the robot's telemetry counter
    std::optional<double> battery_V;
    std::optional<double> capacitor_V;
    std::optional<std::uint8_t> ir_pairs_blocked;  // bit i: IR pair i blocked
    std::optional<bool> ball_sensed;               // the robot's debounced sensor; a simulator's ball contact
    std::optional<codec::KickerState> kicker_state;
    std::optional<std::array<double, codec::kWheelCount>> wheel_speed_radps;
    std::optional<std::uint16_t> faults;  // codec::RobotFault bits
    std::optional<std::uint16_t> last_command_sequence;
    std::optional<double> link_quality;  // 0..1: valid frames / frames the robot saw
    std::optional<KickSeen> last_kick;   // a simulator's; robots do not report their kicks
    std::int64_t receive_ns = 0;         // host clock when the report arrived
    double age_s = 0.0;                  // snapshot receive_ns - receive_ns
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
