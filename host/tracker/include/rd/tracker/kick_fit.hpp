#pragma once
// A kick from rest, fitted to the detections around it: the ball lay at p0 until the kick
// at t_kick, then slid off at v0, decelerating along its motion:
//     p(t) = p0                                        t <= t_kick
//     p(t) = p0 + v0 tau - decel u tau^2 / 2           tau = t - t_kick, u = v0 / |v0|
// For a given t_kick this is linear in (p0, v0) per axis; t_kick is searched between the
// first detection of the ball at rest and the last instant but one of the moved ones (one
// taken for moved may still show the ball lying: before t_kick the model holds it at rest),
// so the detections that still showed it lying (from any camera, by capture time) anchor
// where it started and those that show it moving say when and how fast. They must show it
// at two instants at least (one cannot tell a late fast kick from an early slow one, nor a
// push off the dribbler from a shot). Every kick time whose fit is within two sigmas of the
// best is admissible (a kick faster than max_speed is not: with a detection of the ball at
// rest that noise put a few mm forward the best alone can be far off); the estimate is the
// middle of the speeds they imply, a quarter of their spread its standard deviation.
//
// A robot's kicker drives the ball along the robot's heading: given that direction (and how
// well it is known), the ball is taken to leave along it, its speed across it a prior of
// zero with sigma_rad times the speed along; the detections alone then need not tell the
// line, which two or three noisy ones near the rest point tell badly. A direction the
// detections clearly contradict (a push off the dribbler sideways) is not used.
#include <Eigen/Core>
#include <optional>
#include <span>

#include "rd/tracker/ball_flight.hpp"

namespace rd::tracker {

struct KickFit {
    double t_kick_s = 0.0;
    Eigen::Vector2d rest_m{0.0, 0.0};
    // At the last moved detection's time.
    double t_s = 0.0;
    Eigen::Vector2d pos_m{0.0, 0.0};
    Eigen::Vector2d vel_mps{0.0, 0.0};
    double speed_sigma_mps = 0.0;  // along the motion
    double cross_sigma_mps = 0.0;  // across it
    double chi2 = 0.0;             // in units of the detection noise
    int dof = 0;
};

struct KickDirection {
    Eigen::Vector2d unit{1.0, 0.0};
    double sigma_rad = 0.05;
};

// rest: detections of the ball lying still (at least 2); moved: the ones since it moved
// (at two instants at least). Nullopt when no kick from rest fits at all.
[[nodiscard]] std::optional<KickFit> fit_kick(std::span<const SeenBall> rest, std::span<const SeenBall> moved,
                                              double decel_mps2, double sigma_m, double max_speed_mps,
                                              const std::optional<KickDirection>& direction = std::nullopt);

}  // namespace rd::tracker
