#pragma once
// What a route must keep out of, for one request: robots and the ball (moving ones along
// pos + vel * t up to the horizon), the defense areas the rules forbid, and the field.
// Each constraint is a signed depth (> 0: inside). A robot that starts inside one may leave
// it: a constraint is only hit where its depth grows past where it started.
#include <array>
#include <vector>

#include "rd/motion/route.hpp"

namespace rd::motion {

class RouteWorld {
   public:
    explicit RouteWorld(const RouteRequest& request);

    // Whether a point is allowed to stand at (obstacles where they are at time t).
    [[nodiscard]] bool allowed(const Eigen::Vector2d& p, double t) const;
    // The allowed point nearest to p (p itself when allowed).
    [[nodiscard]] Eigen::Vector2d nearest_allowed(const Eigen::Vector2d& p, double t) const;
    // First time the motion (first, then second when given) hits something; infinite if never.
    [[nodiscard]] double first_hit(const Trajectory2D& first, const Trajectory2D* second) const;
    // The obstacle (index) or area (-1) hit at p, time t, and how far to stand off it.
    struct Hit {
        Eigen::Vector2d centre{0, 0};
        double radius = 0;
        bool area = false;  // a defense area or the field edge, not an obstacle
    };
    [[nodiscard]] Hit what_is_hit(const Eigen::Vector2d& p, double t) const;

   private:
    struct Disc {
        Eigen::Vector2d pos, vel;
        double radius;     // inflated by the robot radius and the clearance
        double hit_depth;  // deeper than this is a hit (it may start inside)
        // Nearer the centre than this is that hit: (radius - hit_depth)^2, -1 if never.
        double hit_within_sq;
    };
    [[nodiscard]] Eigen::Vector2d disc_at(const Disc& d, double t) const;
    [[nodiscard]] double field_depth(const Eigen::Vector2d& p) const;
    [[nodiscard]] bool hits(const Eigen::Vector2d& p, double t) const;

    const RouteRequest& r_;
    std::vector<Disc> discs_;
    double area_margin_;
    double field_hit_depth_, our_hit_depth_, their_hit_depth_;
};

}  // namespace rd::motion
