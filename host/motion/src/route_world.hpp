#pragma once
// What a route must keep out of, for one request: the obstacle discs (moving ones along
// pos + vel * t up to the horizon), the defense areas the rules forbid and the field, each a
// zone with a signed depth (> 0: inside). Rule zones (the areas, the field lines, discs the
// caller marks soft) are soft: a way into one is a fault to keep small, never a reason to
// brake; robots (and the wall, when the boundary area is allowed) are hard.
#include <array>
#include <cstdint>
#include <vector>

#include "rd/motion/route.hpp"
#include "route_motion.hpp"

namespace rd::motion {

class RouteWorld {
   public:
    explicit RouteWorld(const RouteRequest& request);

    [[nodiscard]] int zone_count() const { return static_cast<int>(zones_.size()); }
    [[nodiscard]] double depth(int zone, const Eigen::Vector2d& p, double t) const;
    [[nodiscard]] bool is_disc(int zone) const {
        return zone >= 0 && zones_[static_cast<std::size_t>(zone)].kind == Kind::Disc;
    }
    // A disc's centre and radius (grown by the robot's radius and the clearance) at time t.
    [[nodiscard]] Eigen::Vector2d centre(int zone, double t) const;
    [[nodiscard]] double radius(int zone) const { return zones_[static_cast<std::size_t>(zone)].radius; }
    [[nodiscard]] double speed_bound() const { return speed_bound_; }

    // Whether a point is allowed to stand at (obstacles where they are at time t).
    [[nodiscard]] bool allowed(const Eigen::Vector2d& p, double t) const;
    // The allowed point nearest to p (p itself when allowed), `gap` beyond the zones' edges.
    [[nodiscard]] Eigen::Vector2d nearest_allowed(const Eigen::Vector2d& p, double t, double gap = 1e-6) const;

    // Whether the straight segment a-b cuts `slack_m` or more into a disc that stands still
    // (discs holding a or b aside): a way along it can hardly miss the disc, so is not worth
    // planning.
    [[nodiscard]] bool crosses_standing_disc(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double slack_m) const;

    // How a motion may treat the zones it starts in.
    struct Start {
        std::vector<double> allowance;       // per zone: the depth it may reach unhindered ...
        std::vector<double> until;           // ... up to this time (then only a hair)
        std::vector<unsigned char> leaving;  // per zone: started inside; any depth until it has left
        double deadline = 0;                 // by when every zone it is leaving must be left
        [[nodiscard]] bool leaves_any() const;
    };
    // Zones the point is inside at time t are to be left by `deadline` (leave = true), or
    // only not entered deeper (leave = false); the others may not be entered at all.
    [[nodiscard]] Start start_at(const Eigen::Vector2d& p, double t, bool leave, double deadline) const;
    // A soft zone the robot runs into even when it brakes at once may be entered that deep
    // (no way is better there) until a little after it could have stopped.
    void allow_braking(Start& start, const State2D& robot, const Limits& limits) const;

    struct Check {
        double hard_hit = kNever;  // first time a hard zone is hit
        double soft_hit = kNever;  // first time a soft zone is hit
        double soft_depth = 0;     // the deepest a soft zone is entered past its allowance
        int first_zone = -1;       // the zone hit first, and when
        double first_time = kNever;
        double margin = kNever;  // the least room left to a zone (at the samples away from the ends)
        [[nodiscard]] bool clear() const { return first_zone < 0; }
    };
    // Checks a motion from absolute time t0 on, leg by leg as they are added (so a way whose
    // first leg hits a robot is not planned further). Stops at the first hard hit; at the
    // first hit of any kind when `full` is false. One at a time per world.
    class Checker {
       public:
        // `ends` (the way's start and goal): the margin is not counted near them, where every
        // way to the same goal is as tight.
        Checker(const RouteWorld& world, double t0, const Start& start, bool full,
                const std::array<Eigen::Vector2d, 2>& ends = {Eigen::Vector2d::Constant(kNever),
                                                              Eigen::Vector2d::Constant(kNever)});
        // The legs added since the last call; false once stopped.
        bool extend(const RouteMotion& motion);
        [[nodiscard]] const Check& result() const { return out_; }

       private:
        bool hit(int zone, double t, double excess);
        const RouteWorld& w_;
        double t0_;
        const Start& start_;
        bool full_;
        std::array<Eigen::Vector2d, 2> ends_;
        Check out_;
        RouteMotion::Cursor cursor_;
        int leg_ = -1;
        double leg_end_ = -1, tau_ = 0;
        bool stopped_ = false;
    };
    [[nodiscard]] Check check(const RouteMotion& motion, double t0, const Start& start, bool full) const;

    // What to pass round when zone is hit at p, time t: a disc, or for an area or the field
    // edge a disc standing in for it.
    struct Hit {
        Eigen::Vector2d centre{0, 0};
        double radius = 0;
        bool area = false;  // a defense area or the field edge, not an obstacle
    };
    [[nodiscard]] Hit what_is_hit(int zone, const Eigen::Vector2d& p, double t) const;

   private:
    enum class Kind : std::uint8_t { Disc, Field, OurArea, TheirArea };
    struct Zone {
        Kind kind;
        bool soft;
        Eigen::Vector2d pos{0, 0}, vel{0, 0};
        double radius = 0;  // discs: grown by the robot radius and the clearance
        double speed = 0;   // how fast the zone's edge can come closer (discs: |vel|)
    };

    const RouteRequest& r_;
    std::vector<Zone> zones_;
    double area_margin_;
    double field_margin_;
    double speed_bound_;  // fastest the robot can move on any plan from its start
    // Whether a zone can matter to a leg at all: the leg's box against the zone's over the
    // leg's time (a disc's from where it is at the start to where at the end).
    [[nodiscard]] bool may_touch(int zone, const std::array<Eigen::Vector2d, 2>& box, double t_begin, double t_end,
                                 double allowance) const;

    mutable std::vector<unsigned char> left_;  // check(): the zones left so far
    mutable std::vector<int> active_;          // check(): the zones that may matter to this leg
};

}  // namespace rd::motion
