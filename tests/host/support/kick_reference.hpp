#pragma once
// What the detections of a kick from rest allow at best, to score the tracker against
// instead of against an absolute number where noise alone decides: the posterior mean of
// the truth's own model (the ball lay at p0, left it at an unknown instant at an unknown
// speed up to the rules' 6.5 m/s, and slid along a line at BallWorld's sliding
// deceleration), with flat priors, from every detection since it lay still. It knows what
// no tracker can (the true deceleration, the true kind of event) and nothing the tracker
// could not know otherwise: its error is what the noise of those detections costs.
#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "ball_world.hpp"
#include "world_scoring.hpp"

namespace rd::testkit {

struct TimedDetection {
    double t_s = 0.0;
    Eigen::Vector2d z_m{0.0, 0.0};
};

inline constexpr double kMaxKickSpeed_mps = 6.5;

// The velocity at t_s; nullopt while the detections cannot tell one (fewer than two instants moved).
[[nodiscard]] std::optional<Eigen::Vector2d> reference_kick_velocity(std::span<const TimedDetection> detections,
                                                                     double t_s, double decel_mps2, double sigma_m);

struct ReferenceScore {
    Worst tracker_mps;    // the tracker's velocity error, worst over the window
    Worst reference_mps;  // the reference's
    Worst excess_mps;     // the tracker's minus the reference's, worst at any one instant
    std::uint64_t n = 0;
};

// The tracker and the reference after each frame in the window (a kick scene: one kick).
[[nodiscard]] ReferenceScore score_kick_against_reference(tracker::Tracker& tracker,
                                                          const std::vector<Measurement>& frames,
                                                          const BallWorld& world, const FrameWindow& window,
                                                          double sigma_m);

}  // namespace rd::testkit
