#pragma once
// Bullet's contact test for two robots, in the plane. Robots stand upright at one height
// and turn about z only, so two hulls overlap exactly where their outlines (the 2D
// polygons of robot_hull.hpp) do: the separating axis test over the outlines' edge
// normals finds the least push that parts them, or their gap when apart. Bullet's
// general test (GJK, then EPA for an overlap) searches the 3D hulls' 40 points by
// support queries, many per pair and step; robots in a scrum (the scripted opponent's
// play) made that the simulator's largest cost. The contact it reports is Bullet's
// (into the pair's persistent manifold, the margins around the hulls, the normal from
// the second body to the first, the depth negative in an overlap), with both ends of
// an edge lying along another (as Bullet's polyhedral clipping would give), so that two
// flat faces pressed together bear on both ends.
#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>
#include <btBulletCollisionCommon.h>

#include <array>

#include "robot_hull.hpp"

namespace rd::sim {

// Where two outlines meet, in the first one's frame (metres): the unit normal from the
// second towards the first, and one or two of the second's points (on its outline) with
// their signed distances from the first (negative: that deep in it). Two where an edge
// lies along an edge (the edge clipped to the other's), else the deepest point.
struct OutlineContact {
    float normal_x = 0.0f;
    float normal_y = 0.0f;
    int points = 0;
    std::array<float, 2> x{};
    std::array<float, 2> y{};
    std::array<float, 2> distance_m{};
};

// `b` placed at (x, y) turned by (cos, sin) in `a`'s frame.
[[nodiscard]] OutlineContact outline_contact(const RobotHull::Outline& a, const RobotHull::Outline& b, float x, float y,
                                             float cos_b, float sin_b);

class RobotContactAlgorithm final : public btActivatingCollisionAlgorithm {
   public:
    RobotContactAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* a,
                          const btCollisionObjectWrapper* b);
    ~RobotContactAlgorithm() override;
    RobotContactAlgorithm(const RobotContactAlgorithm&) = delete;
    RobotContactAlgorithm& operator=(const RobotContactAlgorithm&) = delete;

    void processCollision(const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b,
                          const btDispatcherInfo& info, btManifoldResult* out) override;
    btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                   btManifoldResult*) override {
        return 1.0f;  // robots do not sweep (only the ball does)
    }
    void getAllContactManifolds(btManifoldArray& manifolds) override {
        if (manifold_ != nullptr) manifolds.push_back(manifold_);
    }

    // For btCollisionDispatcher::registerCollisionCreateFunc, RobotHull with RobotHull.
    struct CreateFunc final : public btCollisionAlgorithmCreateFunc {
        btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                       const btCollisionObjectWrapper* a,
                                                       const btCollisionObjectWrapper* b) override;
    };

   private:
    btPersistentManifold* manifold_ = nullptr;
};

}  // namespace rd::sim
