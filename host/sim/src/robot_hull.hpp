#pragma once
// The robot's hull for Bullet: a 178 mm circle cut by the flat front, at the floor and the
// top (convex, a ring of points at each height). Bullet's collision tests ask a hull for
// its farthest point in a direction many times per contact, and its own search goes
// through the points one at a time; this hull searches them four at a time and returns
// the very point Bullet's search would (the first of those with the largest dot product),
// so the physics is the same bit for bit, sooner.
#include <btBulletCollisionCommon.h>

#include <array>

#include "rd/sim/physics.hpp"

namespace rd::sim {

class RobotHull final : public btConvexHullShape {
   public:
    static constexpr int kPointsPerRing = 20;
    static constexpr int kPoints = 2 * kPointsPerRing;

    explicit RobotHull(const RobotBody& body);
    [[nodiscard]] btVector3 localGetSupportingVertexWithoutMargin(const btVector3& dir) const override;

   private:
    // The points by coordinate, for the search.
    alignas(16) std::array<float, kPoints> x_{};
    alignas(16) std::array<float, kPoints> y_{};
    alignas(16) std::array<float, kPoints> z_{};
};

}  // namespace rd::sim
