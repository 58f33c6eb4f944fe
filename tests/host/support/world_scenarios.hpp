#pragma once
// The tracker's test scenes on BallWorld (independent physics; see ball_world.hpp):
// a rolling ball, kicks from rest, bounces off walls and robots, a ball that vanishes
// and turns up elsewhere, and robots driving straight, turning and circling. Shared
// by the tracker tests (short runs, thresholds) and tests/bench/tracker_accuracy.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ball_world.hpp"
#include "rd/tracker/tracker.hpp"

namespace rd::testkit {

struct WorldScene {
    std::unique_ptr<BallWorld> world;  // stable address: score windows refer to it
    std::vector<Measurement> frames;
    vision::FieldGeometry field;  // Division A; the walls of BallPhysics
    // What a simulator's geometry would send (nominal values, not the truth's).
    vision::BallModels nominal_model;
};

struct SceneOptions {
    double rolling_decel_mps2 = 0.5;
    std::uint64_t seed = 1;
    WorldSensor sensor;
};

// Rolling (spin matched) from (-4.5, -3) at 2 m/s across the cameras' overlaps.
[[nodiscard]] WorldScene rolling_scene(const SceneOptions& o);
// At rest in front of a standing robot, then kicked along +x at speed_mps at
// 1 s + kick_delay_s (the kick's place between the cameras' frames matters).
[[nodiscard]] WorldScene kick_scene(const SceneOptions& o, double speed_mps, double spin_fraction = 0.0,
                                    double kick_delay_s = 0.0);
// Rolling at 2.5 m/s into the +x wall beside the goal at angle_deg from its normal.
[[nodiscard]] WorldScene wall_scene(const SceneOptions& o, double angle_deg);
// Rolling at 2.5 m/s into a robot (standing, or driving at it at 1 m/s), off-centre by offset_m.
[[nodiscard]] WorldScene robot_bounce_scene(const SceneOptions& o, bool robot_moving, double offset_m);
// At rest, taken away at 1 s to under a parked robot, put down 1.6 m from where it was at 1.8 s.
[[nodiscard]] WorldScene vanish_scene(const SceneOptions& o);

// The tracker as the pipeline sets it up: field geometry, and the simulator's ball
// model when with_model; told that this world's robots are round (no flat front).
[[nodiscard]] tracker::Tracker make_tracker(const WorldScene& s, bool with_model);

struct RobotScene {
    std::string name;
    WorldRobot robot;
    std::vector<Measurement> frames;
};
// circling (1 m, 1.5 rad/s, heading along the tangent), straight 2 m/s, straight while
// spinning at 3 rad/s, straight with a quarter turn, accelerating to 3 m/s and braking.
[[nodiscard]] std::vector<RobotScene> robot_scenes(std::uint64_t seed = 1);

}  // namespace rd::testkit
