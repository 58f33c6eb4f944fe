#pragma once
// The field's rigid bodies on Bullet: the floor, the boundary walls, both goals, the
// robots (the paper's 178 mm cylinders, 145 mm high, with the flat front the dribbler
// sits in) and the ball. Robots move in the plane under the forces their drive model
// computes (boards/sim: the wheels' pushes on the floor); everything they hit, Bullet
// resolves. The ball:
//   - on the floor it slides, then rolls (two decelerations; the switch at a fraction of
//     the speed it had when it was last kicked or knocked), with no spin of its own;
//   - off the floor it flies under gravity and bounces (restitution of the floor, and a
//     fixed loss of its speed along the floor at each hop);
//   - a dribbler that holds it pulls it to the mouth with a force the roller can give.
// Deterministic: the same calls give the same states. Vision frame, SI units.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "rd/sim/field_config.hpp"

namespace rd::sim {

struct BallParams {
    double radius_m = 0.0215;
    double mass_kg = 0.046;
    double slide_decel_mps2 = 3.0;  // sliding on carpet (anchors: 2.5-3.9)
    double roll_decel_mps2 = 0.35;  // rolling (anchors: 0.26-0.4)
    double k_switch = 5.0 / 7.0;    // a solid sphere rolls once it has lost 2/7 of its speed
    double floor_restitution = 0.55;
    double wall_restitution = 0.6;
    double robot_restitution = 0.45;
    double goal_restitution = 0.2;    // the goal's damped inner walls
    double hop_damping_first = 0.75;  // speed along the floor kept at the first hop of a chip
    double hop_damping_other = 0.95;
    double hold_max_force_N = 0.9;  // the roller's grip (mu N: 0.6 x 1.5 N, boards/sim)
    double hold_stiffness_Npm = 150.0;
};

struct RobotBody {
    double mass_kg = 2.5;
    double yaw_inertia_kgm2 = 0.0099;
    double radius_m = 0.089;
    double height_m = 0.145;
    // Centre to the flat front of the hull: the kick bar's plane, where a held ball rests
    // (boards/sim's ball_in_mouth: 18 % of the ball inside the 73 mm front, in the mouth's
    // recess, which a convex hull cannot have: so the hull's front is the recess' back).
    double front_m = 0.0633;
};

struct PlanarState {
    Eigen::Vector2d pos_m{0.0, 0.0};
    double theta_rad = 0.0;
    Eigen::Vector2d vel_mps{0.0, 0.0};  // world frame
    double omega_radps = 0.0;
};

struct BallState {
    Eigen::Vector3d pos_m{0.0, 0.0, 0.0};
    Eigen::Vector3d vel_mps{0.0, 0.0, 0.0};
    [[nodiscard]] bool on_floor(double radius_m) const { return pos_m.z() < radius_m + 0.002; }
};

class Physics {
   public:
    Physics(const FieldConfig& field, std::size_t robots, const RobotBody& body = {}, const BallParams& ball = {});
    ~Physics();
    Physics(const Physics&) = delete;
    Physics& operator=(const Physics&) = delete;

    void place_robot(std::size_t i, const Eigen::Vector2d& pos_m, double theta_rad);
    // World frame, in the plane.
    void set_robot_velocity(std::size_t i, const Eigen::Vector2d& vel_mps, double omega_radps);
    // z below the radius puts the ball on the floor; `rolling`: no sliding phase first.
    void place_ball(const Eigen::Vector3d& pos_m, const Eigen::Vector3d& vel_mps, bool rolling = false);
    // A kick: the ball leaves with this velocity (its sliding starts again).
    void kick_ball(const Eigen::Vector3d& vel_mps);

    // For the next step only: the drive's force (world frame) and torque on robot i.
    void push_robot(std::size_t i, const Eigen::Vector2d& force_N, double torque_Nm);
    // For the next step only: robot i's dribbler holds the ball at `mouth_m` (world).
    void hold_ball(std::size_t i, const Eigen::Vector2d& mouth_m);

    void step(double h_s);

    [[nodiscard]] const PlanarState& robot(std::size_t i) const { return robot_states_.at(i); }
    // (cos, sin) of robot i's heading.
    [[nodiscard]] const Eigen::Vector2d& robot_heading(std::size_t i) const;
    [[nodiscard]] BallState ball() const;
    [[nodiscard]] std::size_t robot_count() const;
    [[nodiscard]] const BallParams& ball_params() const { return ball_params_; }
    [[nodiscard]] const RobotBody& robot_body() const { return body_; }
    [[nodiscard]] const FieldConfig& field() const { return field_; }
    [[nodiscard]] std::uint64_t hops() const { return hops_; }

   private:
    struct Bullet;
    void apply_ball_floor(double h_s);
    [[nodiscard]] PlanarState read_robot(std::size_t i) const;

    FieldConfig field_;
    RobotBody body_;
    BallParams ball_params_;
    std::unique_ptr<Bullet> bullet_;
    double switch_speed_mps_ = 0.0;  // below it the ball rolls
    bool first_hop_ = true;
    double last_vz_ = 0.0;
    std::uint64_t hops_ = 0;
    // Read from Bullet once per step (or placement): the firmware models, the referee and
    // vision read every robot several times a millisecond.
    std::vector<PlanarState> robot_states_;
};

}  // namespace rd::sim
