#pragma once
// The tracker against the built-in simulator's ground truth: the ball on Bullet
// (host/sim/physics: the simulator's own floor model, flight under gravity, hops with
// its damping, its walls), seen through the simulator's SSL-Vision (host/sim/
// vision_emitter: 4 cameras 4 m up, a ball in the air seen where the camera's ray meets
// the floor, noise) and decoded from the packets' bytes as rd decodes them. Neither the
// motion nor the projection is the tracker's code.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "accuracy.hpp"
#include "rd/sim/physics.hpp"
#include "rd/sim/vision_emitter.hpp"
#include "rd/tracker/tracker.hpp"
#include "rd/vision/types.hpp"

namespace rd::testkit {

struct SimSceneOptions {
    double roll_decel_mps2 = 0.35;
    double noise_m = 0.003;
    std::uint64_t seed = 1;
    // How far the kicker stands back from the ball it kicks (0: the ball at its flat front,
    // inside the 90 mm circle the tracker takes a robot for; see the README's tracker notes).
    double kicker_clearance_m = 0.0;
};

// A floor contact of the ball after flight (a hop), in the vision clock.
struct Touchdown {
    double t_s = 0.0;
    Eigen::Vector2d pos_m{0.0, 0.0};
};

struct SimBallScene {
    vision::VisionPacket geometry;               // field, cameras, ball models, as decoded
    std::vector<vision::DetectionFrame> frames;  // in delivery order
    std::vector<sim::OutgoingPacket> packets;    // the emitter's bytes (geometry and detections), in order
    std::vector<sim::BallState> truth;           // every 1 ms from t = 0
    std::vector<double> kicks_s;
    std::vector<Touchdown> touchdowns;
    [[nodiscard]] sim::BallState truth_at(double t_s) const;
};

// A ball put down at `from` moving at `vel` along the floor (it slides, then rolls).
[[nodiscard]] SimBallScene sim_rolling_scene(const SimSceneOptions& o, const Eigen::Vector2d& from,
                                             const Eigen::Vector2d& vel, double duration_s);
// A ball at rest in front of a standing robot, kicked at kick_at_s with `kick` (m/s, world
// frame; z > 0 is a chip).
[[nodiscard]] SimBallScene sim_kick_scene(const SimSceneOptions& o, const Eigen::Vector3d& kick, double kick_at_s,
                                          double duration_s);

// The tracker as the pipeline sets it up from the scene's geometry packet.
[[nodiscard]] tracker::Tracker sim_tracker(const SimBallScene& s);

struct SimBallScore {
    Rmse raw_m;
    Rmse pos_m;  // the ball's centre on the floor plan (x, y) against the truth's
    Rmse vel_mps;
    Rmse height_m;
    double worst_pos_m = 0.0;
    double worst_vel_mps = 0.0;
    std::uint64_t frames_without_ball = 0;
};

// Every frame through the tracker; the estimate at its latest time against the truth then,
// at the instants the window accepts (true time).
[[nodiscard]] SimBallScore score_sim(tracker::Tracker& tracker, const SimBallScene& s,
                                     const std::function<bool(double t_s)>& window);

// From the first (n = 1) or n-th frame that shows the kick (the ball 1 cm from where it
// lay) to span_s after the kick.
[[nodiscard]] std::function<bool(double)> sim_after_kick_seen(const SimBallScene& s, int n, double span_s = 0.1);

// The landing point the tracker predicts (BallEstimate::landing) at `at_s`, against the
// first touchdown: the distance, or a negative value when it predicts none then.
[[nodiscard]] double landing_error_m(tracker::Tracker& tracker, const SimBallScene& s, double at_s);

}  // namespace rd::testkit
