// The robot's hull gives Bullet the very support points Bullet's own hull search gives
// (bit for bit, the first on a tie): the physics does not change with it.
#include <btBulletCollisionCommon.h>

#include <cmath>
#include <cstring>
#include <random>

#include "robot_hull.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using rd::sim::RobotHull;

namespace {

// The same points in Bullet's own hull type, which Bullet searches its own way.
btConvexHullShape bullet_hull(const RobotHull& h) {
    btConvexHullShape b;
    for (int i = 0; i < h.getNumPoints(); ++i) b.addPoint(h.getUnscaledPoints()[i], false);
    b.setMargin(h.getMargin());
    b.recalcLocalAabb();
    return b;
}

bool same_bits(const btVector3& a, const btVector3& b) {
    return std::memcmp(a.m_floats, b.m_floats, 3 * sizeof(btScalar)) == 0;
}

void check_direction(const RobotHull& ours, const btConvexHullShape& bullets, const btVector3& d) {
    const btVector3 a = ours.localGetSupportVertexWithoutMarginNonVirtual(d);
    const btVector3 b = bullets.localGetSupportVertexWithoutMarginNonVirtual(d);
    CHECK_TEXT(same_bits(a, b), "support point differs from Bullet's");
    CHECK(same_bits(ours.localGetSupportVertexNonVirtual(d), bullets.localGetSupportVertexNonVirtual(d)));
}

}  // namespace

TEST_GROUP(RobotHull){};

TEST(RobotHull, IsAConvexPolyhedronOfBothRingsWithTheFlatFront) {
    const RobotHull h{rd::sim::RobotBody{}};
    CHECK(h.isConvex());
    CHECK(h.isPolyhedral());
    LONGS_EQUAL(RobotHull::kPoints, h.getNumPoints());
    // The flat front: nothing ahead of front_m (plus the margin).
    const btVector3 ahead = h.localGetSupportVertexWithoutMarginNonVirtual(btVector3(1, 0, 0));
    DOUBLES_EQUAL(rd::sim::RobotBody{}.front_m, ahead.x(), 1e-6);
    const btVector3 behind = h.localGetSupportVertexWithoutMarginNonVirtual(btVector3(-1, 0, 0));
    DOUBLES_EQUAL(-rd::sim::RobotBody{}.radius_m, behind.x(), 1e-3);  // a ring's points: the circle within 1 mm
}

TEST(RobotHull, GivesBulletsOwnSupportPointsInRandomDirections) {
    const RobotHull ours{rd::sim::RobotBody{}};
    const btConvexHullShape bullets = bullet_hull(ours);
    std::mt19937 rng(7);
    std::normal_distribution<float> n(0.0f, 1.0f);
    for (int i = 0; i < 20000; ++i) check_direction(ours, bullets, btVector3(n(rng), n(rng), n(rng)));
}

TEST(RobotHull, GivesBulletsOwnSupportPointsOnTies) {
    // In the plane both rings tie (Bullet takes the lower one, first in its list); along an
    // axis or a flat side several points tie; a zero direction ties them all.
    const RobotHull ours{rd::sim::RobotBody{}};
    const btConvexHullShape bullets = bullet_hull(ours);
    for (int k = 0; k < 3600; ++k) {
        const float a = static_cast<float>(k) * 0.1f * 3.14159265f / 180.0f;
        check_direction(ours, bullets, btVector3(std::cos(a), std::sin(a), 0.0f));
        check_direction(ours, bullets, btVector3(std::cos(a), std::sin(a), 1e-9f));
    }
    for (const btVector3& d : {btVector3(0, 0, 1), btVector3(0, 0, -1), btVector3(1, 0, 0), btVector3(0, 1, 0),
                               btVector3(0, -1, 0), btVector3(0, 0, 0), btVector3(-0.0f, 0, 0)})
        check_direction(ours, bullets, d);
}
