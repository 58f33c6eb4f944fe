#pragma once
// A route's motion: synchronised 2-D trajectories (legs), each from where the one before
// ends, through the route's via points at the velocities chosen for them.
#include <array>
#include <cstddef>
#include <limits>
#include <new>
#include <span>
#include <type_traits>

#include "rd/motion/trajectory_2d.hpp"

namespace rd::motion {

inline constexpr double kNever = std::numeric_limits<double>::infinity();

class RouteMotion {
   public:
    static constexpr int kMaxLegs = 6;

    RouteMotion() = default;
    // Copies only the legs it holds: the planner keeps several ways a frame.
    RouteMotion(const RouteMotion& other) { copy_from(other); }
    RouteMotion& operator=(const RouteMotion& other) {
        if (this != &other) copy_from(other);
        return *this;
    }
    ~RouteMotion() = default;

    // False (and nothing added) when it holds kMaxLegs already.
    bool add(const Trajectory2D& leg);
    [[nodiscard]] int legs() const { return count_; }
    [[nodiscard]] const Trajectory2D& leg(int i) const {
        return *std::launder(reinterpret_cast<const Trajectory2D*>(store_.data() + slot(i)));
    }
    [[nodiscard]] double leg_start(int i) const { return start_[static_cast<std::size_t>(i)]; }
    [[nodiscard]] double duration() const { return duration_; }
    // After the end: the end state moving on at the end velocity.
    [[nodiscard]] State2D at(double t) const;
    // The same, for times that never decrease from call to call.
    struct Cursor {
        int leg = 0;
        Trajectory2D::Cursor inner;
    };
    [[nodiscard]] State2D at(double t, Cursor& cursor) const;

   private:
    // Legs live in raw storage, constructed as they are added: a way that is never planned
    // far costs nothing to make or copy.
    static_assert(std::is_trivially_destructible_v<Trajectory2D>);  // a leg is overwritten in place
    static constexpr std::size_t slot(int i) { return static_cast<std::size_t>(i) * sizeof(Trajectory2D); }
    void copy_from(const RouteMotion& other);

    alignas(Trajectory2D) std::array<std::byte, kMaxLegs * sizeof(Trajectory2D)> store_;
    std::array<double, kMaxLegs> start_{};
    int count_ = 0;
    double duration_ = 0;
};

// The velocity to pass a via point at, coming from `from` and going on to `next`: along the
// way in, so the leg to it runs straight from rest and its first command points at it; as
// fast as that leg can reach and the way on can still stop from, less the sharper the turn
// (a turn of 90 degrees or more stops there).
[[nodiscard]] Eigen::Vector2d via_velocity(const State2D& from, const Eigen::Vector2d& via, const Eigen::Vector2d& next,
                                           const Limits& limits);

// Appends the leg from `at` to `via` (passing it on the way to `next`) and moves `at` there.
// A leg that cannot be synchronised is planned again slower through the via, then at rest.
// False (nothing added) when even that fails or `out` is full.
bool add_leg(State2D& at, const Eigen::Vector2d& via, const Eigen::Vector2d& next, const Limits& limits,
             RouteMotion& out);

// The legs from `from` through `vias` to `to` (arriving at to_vel), appended to `out`; false
// when they do not fit or a leg to a via cannot be synchronised.
bool chain(const State2D& from, std::span<const Eigen::Vector2d> vias, const Eigen::Vector2d& to,
           const Eigen::Vector2d& to_vel, const Limits& limits, RouteMotion& out);

}  // namespace rd::motion
