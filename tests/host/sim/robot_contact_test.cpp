// Robot against robot in the plane (robot_contact.hpp) finds what Bullet's general test
// (GJK, EPA in an overlap) finds for the same two hulls, and in the physics two robots
// driven into each other stop at their hulls.
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <btBulletCollisionCommon.h>

#include <cmath>
#include <random>

#include "rd/sim/physics.hpp"
#include "robot_contact.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using rd::sim::RobotHull;

namespace {

struct Closest final : public btDiscreteCollisionDetectorInterface::Result {
    bool found = false;
    btVector3 normal{0, 0, 0};
    btScalar distance = 0;
    void setShapeIdentifiersA(int, int) override {}
    void setShapeIdentifiersB(int, int) override {}
    void addContactPoint(const btVector3& n, const btVector3&, btScalar depth) override {
        found = true;
        normal = n;
        distance = depth;
    }
};

btTransform placed(double x, double y, double theta) {
    return btTransform(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(theta)),
                       btVector3(static_cast<btScalar>(x), static_cast<btScalar>(y), 0.0745f));
}

// Bullet's own answer: the distance between the hulls with their margins, and the normal
// from b to a.
Closest bullets(const RobotHull& hull, const btTransform& a, const btTransform& b) {
    btVoronoiSimplexSolver simplex;
    btGjkEpaPenetrationDepthSolver epa;
    btGjkPairDetector gjk(&hull, &hull, &simplex, &epa);
    btGjkPairDetector::ClosestPointInput in;
    in.m_transformA = a;
    in.m_transformB = b;
    in.m_maximumDistanceSquared = 1e6f;
    Closest out;
    gjk.getClosestPoints(in, out, nullptr);
    return out;
}

rd::sim::OutlineContact ours(const RobotHull& hull, double x, double y, double theta_a, double theta_b) {
    // b in a's frame.
    const double c = std::cos(theta_a), s = std::sin(theta_a);
    return rd::sim::outline_contact(hull.outline(), hull.outline(), static_cast<float>(c * x + s * y),
                                    static_cast<float>(-s * x + c * y), static_cast<float>(std::cos(theta_b - theta_a)),
                                    static_cast<float>(std::sin(theta_b - theta_a)));
}

}  // namespace

TEST_GROUP(RobotContact){};

TEST(RobotContact, BackToBackTheGapIsTheCentresLessTheBacksOffsets) {
    const RobotHull hull{rd::sim::RobotBody{}};
    // The ring's middle edge is the back (its points either side of straight behind).
    const float back = hull.outline().offset[RobotHull::kPointsPerRing / 2 - 1];
    DOUBLES_EQUAL(rd::sim::RobotBody{}.radius_m, back, 1e-3);
    // a turned round, b ahead of it on +x: 3 cm apart, then 2 cm into each other.
    for (const double gap : {0.03, -0.02}) {
        const auto c = ours(hull, 2 * back + gap, 0.0, 3.14159265358979, 0.0);
        LONGS_EQUAL(2, c.points);  // edge against edge: both ends
        for (int i = 0; i < 2; ++i) DOUBLES_EQUAL(gap, c.distance_m[static_cast<std::size_t>(i)], 1e-5);
        DOUBLES_EQUAL(1.0, c.normal_x, 1e-5);  // a's frame (turned round): from b back to a
        DOUBLES_EQUAL(0.0, c.normal_y, 1e-5);
    }
}

TEST(RobotContact, FrontToFrontTheFlatFacesMeet) {
    const RobotHull hull{rd::sim::RobotBody{}};
    const double front = rd::sim::RobotBody{}.front_m;
    const auto c = ours(hull, 2 * front - 0.004, 0.01, 0.0, 3.14159265358979);
    LONGS_EQUAL(2, c.points);
    for (int i = 0; i < 2; ++i) DOUBLES_EQUAL(-0.004, c.distance_m[static_cast<std::size_t>(i)], 1e-5);
    DOUBLES_EQUAL(-1.0, c.normal_x, 1e-5);
    DOUBLES_EQUAL(0.0, c.normal_y, 1e-5);
}

TEST(RobotContact, AgreesWithBulletsGeneralTestInRandomPlacements) {
    const RobotHull hull{rd::sim::RobotBody{}};
    const float margins = 2 * hull.getMargin();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> angle(-3.14159265358979, 3.14159265358979);
    std::uniform_real_distribution<double> apart(0.12, 0.19);
    int touching = 0;
    for (int i = 0; i < 3000; ++i) {
        const double ta = angle(rng), tb = angle(rng), dir = angle(rng), r = apart(rng);
        const double x = 1.0 + r * std::cos(dir), y = -0.5 + r * std::sin(dir);
        const Closest b = bullets(hull, placed(1.0, -0.5, ta), placed(x, y, tb));
        const auto c = ours(hull, x - 1.0, y + 0.5, ta, tb);
        const double distance = std::min(c.distance_m[0], c.points > 1 ? c.distance_m[1] : 1.0f) - margins;
        // Near a contact (deep in each other, EPA stops short of the depth by its tolerance).
        if (!b.found || std::abs(b.distance) > 0.01) continue;
        ++touching;
        if (b.distance > 0) {
            // Apart, a corner facing a corner: the test over the edges' normals is short
            // of the true gap by at most 1 - cos 9 degrees of it.
            DOUBLES_EQUAL(b.distance, distance, 2e-4);
        } else {
            // In each other: EPA stops short of the depth (its polytope inside the
            // margins' rounded corners), never beyond it.
            CHECK(distance <= b.distance + 1e-4);
            CHECK(distance > b.distance - 6e-4);
        }
        const double ca = std::cos(ta), sa = std::sin(ta);
        const double nx = ca * c.normal_x - sa * c.normal_y, ny = sa * c.normal_x + ca * c.normal_y;
        CHECK(nx * b.normal.x() + ny * b.normal.y() > 0.98);
    }
    CHECK(touching > 500);
}

TEST(RobotContact, TwoRobotsDrivenIntoEachOtherMeetAtTheirHullsAndBounce) {
    rd::sim::Physics p(rd::sim::division_b(), 2);
    p.place_robot(0, {-0.3, 0.0}, 3.14159265358979);  // backs to each other
    p.place_robot(1, {0.3, 0.0}, 0.0);
    double closest = 1.0;
    bool parted = false;  // after they met
    for (int i = 0; i < 1500; ++i) {
        p.push_robot(0, {15.0, 0.0}, 0.0);
        p.push_robot(1, {-15.0, 0.0}, 0.0);
        p.step(1e-3);
        closest = std::min(closest, (p.robot(1).pos_m - p.robot(0).pos_m).norm());
        parted = parted || (closest < 0.2 && p.robot(0).vel_mps.x() < 0.0);
    }
    const double backs = 2 * rd::sim::RobotBody{}.radius_m;
    CHECK(closest > backs - 0.003);  // into each other by no more than a few millimetres
    CHECK(closest < backs + 0.004);  // and touching (the margins)
    CHECK(parted);                   // the robots' restitution
}
