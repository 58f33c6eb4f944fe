#pragma once
// An independent truth for the tracker: a golf ball on carpet integrated in fine steps
// (0.1 ms), not the tracker's model. The ball slides under kinetic friction while its
// contact point slips, the friction torque spins it up until it rolls (for a kick
// without spin at v0 / (1 + k), the 5/7 rule for k = 2/5), then it rolls against a
// rolling resistance that varies a little over the carpet, and air drag. It bounces
// off the boundary walls and off robots (moving or not) with restitution and friction
// at the contact, which leaves it slipping and spinning the wrong way, so it slides
// again, on a curve when the bounce was oblique. Robots kick it from rest.
//
// Seen by cameras at a height with overlapping fields of view: each frame exposes at
// its own (jittered) instant and is stamped with a per-camera clock offset; positions
// carry Gaussian noise; a ball hidden behind or under a robot (the line of sight from
// the camera passes through its body) or outside the view is not reported; frames are
// delivered in the order they were sent (processing latency varies), so capture times
// arrive out of order across cameras.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <vector>

#include "rd/vision/types.hpp"
#include "synthetic.hpp"

namespace rd::testkit {

struct BallPhysics {
    static constexpr double kGravity_mps2 = 9.81;
    double radius_m = 0.0215;
    double inertia_factor = 0.39;  // I = k m r^2: a golf ball is nearly, not quite, a solid sphere (0.4)
    double slide_friction = 0.35;  // kinetic friction coefficient on carpet: 3.4 m/s^2 while sliding
    double rolling_decel_mps2 = 0.5;
    double carpet_variation = 0.05;   // +- fraction of the rolling deceleration over the field
    double drag_per_m = 0.0047;       // air drag deceleration = drag_per_m * v^2
    double wall_restitution = 0.6;    // normal speed kept off the boundary walls
    double robot_restitution = 0.45;  // ... off robots (dampened fronts, soft covers)
    double contact_friction = 0.3;    // tangential impulse limit at walls and robots
    double wall_x_m = 6.3;            // the walls: |x| = field length / 2 + boundary (Division A)
    double wall_y_m = 4.8;
    [[nodiscard]] double sliding_decel_mps2() const { return slide_friction * kGravity_mps2; }
};

struct WorldRobot {
    vision::TeamColor team = vision::TeamColor::Yellow;
    std::uint8_t id = 0;
    // Where the robot is at t (heading in rad); it is a cylinder the ball bounces off.
    std::function<Eigen::Vector3d(double t_s)> pose;
    double radius_m = 0.09;
    double height_m = 0.15;
};

struct Kick {
    double t_s = 0.0;
    Eigen::Vector2d velocity_mps{0.0, 0.0};
    double spin_fraction = 0.0;  // > 0 topspin, < 0 backspin, as a fraction of rolling spin
};

// Something that happens to the ball; the tracker is scored in the time after it.
enum class BallEventKind : std::uint8_t { Kick, WallBounce, RobotBounce, StartedRolling, Placed };
struct BallEvent {
    BallEventKind kind;
    double t_s;
};

struct BallState {
    Eigen::Vector2d pos_m{0.0, 0.0};
    Eigen::Vector2d vel_mps{0.0, 0.0};
    Eigen::Vector3d spin_radps{0.0, 0.0, 0.0};
    bool rolling = false;
};

struct WorldCamera {
    std::uint32_t id = 0;
    Eigen::Vector2d min_m;  // field of view on the floor
    Eigen::Vector2d max_m;
    Eigen::Vector3d position_m{0.0, 0.0, 4.0};
    double phase_s = 0.0;
    double clock_offset_s = 0.0;  // this camera's time stamps minus true exposure
};

struct WorldSensor {
    double rate_hz = 60.0;
    double sigma_m = 0.003;
    double exposure_jitter_s = 0.0003;  // exposure instant around its nominal time
    double stamp_jitter_s = 0.0002;     // time stamp noise on top of the camera's offset
    double latency_min_s = 0.004;       // t_sent - t_capture, uniform between these
    double latency_max_s = 0.009;
    double miss_probability = 0.02;  // ball not found in a frame that sees it
    std::uint64_t seed = 1;
};

// 4 cameras 4 m up over the quadrants of a Division A field, overlapping by 0.6 m,
// unsynchronised, with clock offsets of up to 0.7 ms.
[[nodiscard]] std::vector<WorldCamera> world_cameras();

class BallWorld {
   public:
    explicit BallWorld(const BallPhysics& physics) : physics_(physics) {}

    void place(const BallState& state) { ball_ = state; }
    // A ball put down rolling at v (spin matching).
    void place_rolling(const Eigen::Vector2d& pos_m, const Eigen::Vector2d& vel_mps);
    void add_robot(const WorldRobot& robot) { robots_.push_back(robot); }
    void add_kick(const Kick& kick) { kicks_.push_back(kick); }
    // The ball taken away at t_s and put down at pos, at rest (a robot dribbled it off
    // unseen, or a human placed it).
    void add_teleport(double t_s, const Eigen::Vector2d& pos_m) { teleports_.push_back({t_s, pos_m}); }

    // Frames of every camera in [0, t_end_s), in the order they were sent, with the
    // truth at each frame's true exposure time.
    [[nodiscard]] std::vector<Measurement> run(double t_end_s, const std::vector<WorldCamera>& cameras,
                                               const WorldSensor& sensor);
    [[nodiscard]] const std::vector<BallEvent>& events() const { return events_; }
    [[nodiscard]] const BallPhysics& physics() const { return physics_; }
    // The truth at any time of the last run (sampled every 1 ms).
    [[nodiscard]] BallState truth_at(double t_s) const;

   private:
    struct Teleport {
        double t_s;
        Eigen::Vector2d pos_m;
    };
    void step(double t_s, double dt_s);
    void collide(double t_s);
    void bounce(const Eigen::Vector2d& normal, const Eigen::Vector2d& surface_vel, double restitution);
    [[nodiscard]] bool occluded(const Eigen::Vector2d& ball, const WorldCamera& cam, double t_s) const;
    [[nodiscard]] double rolling_decel(const Eigen::Vector2d& pos_m) const;

    BallPhysics physics_;
    BallState ball_;
    std::vector<WorldRobot> robots_;
    std::vector<Kick> kicks_;
    std::vector<Teleport> teleports_;
    std::vector<BallEvent> events_;
    std::vector<BallState> trace_;  // every 1 ms
};

}  // namespace rd::testkit
