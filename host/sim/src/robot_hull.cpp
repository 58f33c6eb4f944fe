#include "robot_hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rd::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
using Lanes = float __attribute__((vector_size(16)));  // four floats (SSE, NEON or plain code)
using LaneIndex = int __attribute__((vector_size(16)));
constexpr int kLanes = 4;
static_assert(RobotHull::kPoints % kLanes == 0);

Lanes load(const float* p) {
    Lanes v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
}

}  // namespace

RobotHull::RobotHull(const RobotBody& b) {
    const double front_half_angle = std::acos(b.front_m / b.radius_m);
    for (const double z : {-0.5 * b.height_m, 0.5 * b.height_m}) {
        for (int k = 0; k < kPointsPerRing; ++k) {
            const double a = front_half_angle + (2.0 * kPi - 2.0 * front_half_angle) * k / (kPointsPerRing - 1);
            addPoint(btVector3(static_cast<btScalar>(b.radius_m * std::cos(a)),
                               static_cast<btScalar>(b.radius_m * std::sin(a)), static_cast<btScalar>(z)),
                     false);
        }
    }
    setMargin(0.002f);  // Bullet adds its margin around a hull: 4 cm by default
    recalcLocalAabb();
    for (int i = 0; i < kPoints; ++i) {
        const btVector3& p = getUnscaledPoints()[i];
        x_[static_cast<std::size_t>(i)] = p.x();
        y_[static_cast<std::size_t>(i)] = p.y();
        z_[static_cast<std::size_t>(i)] = p.z();
    }
    for (std::size_t k = 0; k < static_cast<std::size_t>(kPointsPerRing); ++k) {
        outline_.x[k] = x_[k];
        outline_.y[k] = y_[k];
        outline_.radius_m = std::max(outline_.radius_m, std::hypot(x_[k], y_[k]));
    }
    for (std::size_t k = 0; k < static_cast<std::size_t>(kPointsPerRing); ++k) {
        const std::size_t next = (k + 1) % static_cast<std::size_t>(kPointsPerRing);
        const double dx = static_cast<double>(outline_.x[next]) - outline_.x[k];
        const double dy = static_cast<double>(outline_.y[next]) - outline_.y[k];
        const double len = std::hypot(dx, dy);
        outline_.normal_x[k] = static_cast<float>(dy / len);
        outline_.normal_y[k] = static_cast<float>(-dx / len);
        outline_.offset[k] = static_cast<float>((dy * outline_.x[k] - dx * outline_.y[k]) / len);
    }
    // Bullet goes its own way (a loop over the points) for the hull type; any other convex
    // type it asks through the virtual function below. Polyhedral still: the same pairs.
    m_shapeType = CUSTOM_POLYHEDRAL_SHAPE_TYPE;
}

btVector3 RobotHull::localGetSupportingVertexWithoutMargin(const btVector3& dir) const {
    // As Bullet: the direction scaled, each dot product (x dx + y dy) + z dz in floats
    // (no fused multiply-add), the first point whose dot is greater than all before it:
    // in each lane the first of its greatest, then the greatest lane, the first on a tie.
    const btVector3 d = dir * getLocalScalingNV();
    const Lanes dx = {d.x(), d.x(), d.x(), d.x()};
    const Lanes dy = {d.y(), d.y(), d.y(), d.y()};
    const Lanes dz = {d.z(), d.z(), d.z(), d.z()};
    constexpr float kNone = -std::numeric_limits<float>::infinity();
    Lanes best = {kNone, kNone, kNone, kNone};
    LaneIndex best_at = {0, 0, 0, 0};
    LaneIndex at = {0, 1, 2, 3};
    for (std::size_t i = 0; i < kPoints; i += kLanes) {
        const Lanes xy = load(&x_[i]) * dx + load(&y_[i]) * dy;
        const Lanes dot = xy + load(&z_[i]) * dz;
        const LaneIndex greater = dot > best;  // a NaN never wins, as in Bullet's search
        best = greater ? dot : best;
        best_at = greater ? at : best_at;
        at += kLanes;
    }
    float top = kNone;
    int index = 0;  // Bullet's choice when no dot beats -infinity
    for (int lane = 0; lane < kLanes; ++lane) {
        if (best[lane] > top || (best[lane] == top && best_at[lane] < index)) {
            top = best[lane];
            index = best_at[lane];
        }
    }
    return getUnscaledPoints()[index] * getLocalScalingNV();
}

}  // namespace rd::sim
