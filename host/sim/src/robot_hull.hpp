#pragma once
// The robot's hull for Bullet: a 178 mm circle cut by the flat front, at the floor and the
// top (convex, a ring of points at each height). Bullet's collision tests ask a hull for
// its farthest point in a direction many times per contact, and its own search goes
// through the points one at a time; this hull searches them four at a time and returns
// the very point Bullet's search would (the first of those with the largest dot product),
// so the physics is the same bit for bit, sooner.
#include <btBulletCollisionCommon.h>

#include <array>
#include <cstddef>

#include "rd/sim/physics.hpp"

namespace rd::sim {

class RobotHull final : public btConvexHullShape {
   public:
    static constexpr int kPointsPerRing = 20;
    static constexpr int kPoints = 2 * kPointsPerRing;

    // The hull seen from above (without the margin): a ring's points counter-clockwise,
    // edge k from point k to k + 1 (the last edge is the flat front), each edge's outward
    // unit normal and its distance from the centre. Four points at a time for the search.
    struct Outline {
        alignas(16) std::array<float, kPointsPerRing> x{};
        alignas(16) std::array<float, kPointsPerRing> y{};
        std::array<float, kPointsPerRing> normal_x{};
        std::array<float, kPointsPerRing> normal_y{};
        std::array<float, kPointsPerRing> offset{};
        float radius_m = 0.0f;  // of the circle round it
    };

    explicit RobotHull(const RobotBody& body);
    [[nodiscard]] btVector3 localGetSupportingVertexWithoutMargin(const btVector3& dir) const override;
    [[nodiscard]] const Outline& outline() const { return outline_; }

   private:
    Outline outline_;
    // The points by coordinate, for the search.
    alignas(16) std::array<float, kPoints> x_{};
    alignas(16) std::array<float, kPoints> y_{};
    alignas(16) std::array<float, kPoints> z_{};
};

}  // namespace rd::sim
