#pragma once
// A chipped ball in flight, as the cameras see it. A ball whose centre is h above the
// plane SSL-Vision projects onto (a ball on the floor: its radius up) is reported where
// the ray from the camera through it meets that plane:
//     seen = c + (p - c) * H / (H - h)      (c, H: the camera's floor point and height)
// which is linear in the flight's unknowns once written as p + (seen - c) * h / H = seen.
// So a parabola (x0 + vx t, y0 + vy t, h0 + vz t - g t^2 / 2) is a linear least-squares
// fit of detections from any cameras whose positions the geometry gives; a prior (a hop
// predicted from the last one) enters as pseudo-measurements. Hops: the vertical speed
// is reversed and damped, the speed along the floor damped (the vision's chip model).
#include <Eigen/Core>
#include <optional>
#include <span>

namespace rd::tracker {

inline constexpr double kGravity_mps2 = 9.81;

struct SeenBall {
    double t_s = 0.0;
    Eigen::Vector2d seen_m{0.0, 0.0};         // the detection
    Eigen::Vector3d camera_m{0.0, 0.0, 0.0};  // the camera that made it (z: above the floor; 0: unknown)
};

struct HopDamping {
    double xy_first = 0.7;  // speed along the floor kept at the first hop
    double xy_other = 0.95;
    double z = 0.6;  // vertical speed kept at each hop
};

// One hop: the state at t0_s (x, y, h; vx, vy, vz), h above the ground ball's plane.
struct Hop {
    double t0_s = 0.0;
    Eigen::Vector3d pos_m{0.0, 0.0, 0.0};
    Eigen::Vector3d vel_mps{0.0, 0.0, 0.0};
    [[nodiscard]] Eigen::Vector3d pos_at(double t_s) const;
    [[nodiscard]] Eigen::Vector3d vel_at(double t_s) const;
    // When it is back on the floor (h = 0, falling), and where.
    [[nodiscard]] double landing_s() const;
    [[nodiscard]] Eigen::Vector2d landing_m() const { return pos_at(landing_s()).head<2>(); }
    // The next hop, from the landing (the first hop of a chip damps more).
    [[nodiscard]] Hop bounced(const HopDamping& d, bool first) const;
};

// Where a camera reports the ball of this hop at t_s.
[[nodiscard]] Eigen::Vector2d seen_from(const Hop& hop, double t_s, const Eigen::Vector3d& camera_m,
                                        double ball_radius_m);

struct HopFit {
    Hop hop;
    double chi2 = 0.0;  // in units of the detection noise
    int dof = 0;
};

// The hop through the detections (at least 4), times relative to t0_s; with a prior
// (its standard deviations: position, then velocity) when given.
[[nodiscard]] std::optional<HopFit> fit_hop(std::span<const SeenBall> seen, double t0_s, double ball_radius_m,
                                            double sigma_m, const Hop* prior = nullptr,
                                            const Eigen::Matrix<double, 6, 1>* prior_sigmas = nullptr);

// The same detections as a ball on the floor decelerating at decel_mps2 along its motion
// (x0 + v t - decel u t^2 / 2, u along the first to the last): the best such line, at the
// last detection's time.
struct GroundFit {
    double t_s = 0.0;
    Eigen::Vector2d pos_m{0.0, 0.0};
    Eigen::Vector2d vel_mps{0.0, 0.0};
    double chi2 = 0.0;
    int dof = 0;
};
[[nodiscard]] std::optional<GroundFit> fit_ground(std::span<const SeenBall> seen, double decel_mps2, double sigma_m);

}  // namespace rd::tracker
