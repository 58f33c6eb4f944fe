#include "robot_contact.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <new>

namespace rd::sim {

namespace {

using Lanes = float __attribute__((vector_size(16)));  // four floats (SSE, NEON or plain code)
constexpr std::size_t kLanes = 4;
constexpr std::size_t kRing = RobotHull::kPointsPerRing;
static_assert(kRing % kLanes == 0);

struct Points {
    alignas(16) std::array<float, kRing> x{};
    alignas(16) std::array<float, kRing> y{};
};

Lanes load(const float* p) {
    Lanes v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
}

// The outline's points placed at (x, y) turned by (c, s).
Points placed(const RobotHull::Outline& o, float x, float y, float c, float s) {
    Points out;
    for (std::size_t j = 0; j < kRing; ++j) {
        out.x[j] = c * o.x[j] - s * o.y[j] + x;
        out.y[j] = s * o.x[j] + c * o.y[j] + y;
    }
    return out;
}

struct Axis {
    float separation = -std::numeric_limits<float>::infinity();
    std::size_t edge = 0;
};

// The edge of `o` along whose normal `p` (in o's frame) lies farthest out: the separating
// axis test's best axis from this outline (its separation > 0: apart by at least that).
Axis best_axis(const RobotHull::Outline& o, const Points& p) {
    Axis best;
    for (std::size_t k = 0; k < kRing; ++k) {
        const Lanes nx = {o.normal_x[k], o.normal_x[k], o.normal_x[k], o.normal_x[k]};
        const Lanes ny = {o.normal_y[k], o.normal_y[k], o.normal_y[k], o.normal_y[k]};
        Lanes low = load(&p.x[0]) * nx + load(&p.y[0]) * ny;
        for (std::size_t j = kLanes; j < kRing; j += kLanes) {
            const Lanes d = load(&p.x[j]) * nx + load(&p.y[j]) * ny;
            low = d < low ? d : low;
        }
        const float deepest = std::min(std::min(low[0], low[1]), std::min(low[2], low[3]));
        const float separation = deepest - o.offset[k];
        if (separation > best.separation) best = {separation, k};
    }
    return best;
}

std::size_t deepest_point(const RobotHull::Outline& o, std::size_t edge, const Points& p) {
    std::size_t at = 0;
    float low = std::numeric_limits<float>::infinity();
    for (std::size_t j = 0; j < kRing; ++j) {
        const float d = o.normal_x[edge] * p.x[j] + o.normal_y[edge] * p.y[j];
        if (d < low) {
            low = d;
            at = j;
        }
    }
    return at;
}

// The other outline's deepest point against `o`'s edge and, where the edge from it
// towards its deeper neighbour runs along `o`'s edge, that edge's far end clipped to
// `o`'s edge's extent; each point with its distance from the edge.
OutlineContact clipped(const RobotHull::Outline& o, std::size_t edge, const Points& p) {
    const float nx = o.normal_x[edge];
    const float ny = o.normal_y[edge];
    const auto distance = [&](float x, float y) { return nx * x + ny * y - o.offset[edge]; };
    const std::size_t j = deepest_point(o, edge, p);
    const std::size_t next = (j + 1) % kRing;
    const std::size_t before = (j + kRing - 1) % kRing;
    const std::size_t k = distance(p.x[next], p.y[next]) < distance(p.x[before], p.y[before]) ? next : before;
    // Along the edge: its ends at lo and hi.
    const float ux = -ny, uy = nx;
    const std::size_t edge_end = (edge + 1) % kRing;
    const float lo = ux * o.x[edge] + uy * o.y[edge];
    const float hi = ux * o.x[edge_end] + uy * o.y[edge_end];
    const float t1 = ux * p.x[j] + uy * p.y[j];
    const float t2 = ux * p.x[k] + uy * p.y[k];
    OutlineContact c;
    c.normal_x = nx;
    c.normal_y = ny;
    const auto add = [&](float s) {
        const float x = p.x[j] + s * (p.x[k] - p.x[j]);
        const float y = p.y[j] + s * (p.y[k] - p.y[j]);
        c.x[static_cast<std::size_t>(c.points)] = x;
        c.y[static_cast<std::size_t>(c.points)] = y;
        c.distance_m[static_cast<std::size_t>(c.points)] = distance(x, y);
        ++c.points;
    };
    add(0.0f);
    if (t2 != t1) {
        // The edge's part within the other's extent, from the deepest point on: its far end.
        const float sa = (lo - t1) / (t2 - t1);
        const float sb = (hi - t1) / (t2 - t1);
        const float to = std::min(1.0f, std::max(sa, sb));
        if (std::min(sa, sb) <= 0.0f && to > 0.0f) add(to);
    }
    return c;
}

}  // namespace

OutlineContact outline_contact(const RobotHull::Outline& a, const RobotHull::Outline& b, float x, float y, float cos_b,
                               float sin_b) {
    // b's points in a's frame, a's in b's: each outline's edges tested against the other.
    const Points b_in_a = placed(b, x, y, cos_b, sin_b);
    const Points a_in_b = placed(a, -cos_b * x - sin_b * y, sin_b * x - cos_b * y, cos_b, -sin_b);
    const Axis from_a = best_axis(a, b_in_a);
    const Axis from_b = best_axis(b, a_in_b);
    // a's edge unless b's is clearly better: the same edge step after step in a flat push.
    constexpr float kPreferA_m = 5e-5f;
    if (from_a.separation + kPreferA_m >= from_b.separation) {
        // b's points against a's edge: the normal from b to a is the edge's, reversed.
        OutlineContact c = clipped(a, from_a.edge, b_in_a);
        c.normal_x = -c.normal_x;
        c.normal_y = -c.normal_y;
        return c;
    }
    // a's points against b's edge: b's points are their feet on that edge; back to a's frame.
    OutlineContact c = clipped(b, from_b.edge, a_in_b);
    for (std::size_t i = 0; i < static_cast<std::size_t>(c.points); ++i) {
        const float foot_x = c.x[i] - c.distance_m[i] * c.normal_x;
        const float foot_y = c.y[i] - c.distance_m[i] * c.normal_y;
        c.x[i] = cos_b * foot_x - sin_b * foot_y + x;
        c.y[i] = sin_b * foot_x + cos_b * foot_y + y;
    }
    const float nx = c.normal_x;
    c.normal_x = cos_b * nx - sin_b * c.normal_y;
    c.normal_y = sin_b * nx + cos_b * c.normal_y;
    return c;
}

RobotContactAlgorithm::RobotContactAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                             const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b)
    : btActivatingCollisionAlgorithm(ci, a, b),
      manifold_(m_dispatcher->getNewManifold(a->getCollisionObject(), b->getCollisionObject())) {}

RobotContactAlgorithm::~RobotContactAlgorithm() {
    if (manifold_ != nullptr) m_dispatcher->releaseManifold(manifold_);
}

void RobotContactAlgorithm::processCollision(const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b,
                                             const btDispatcherInfo& /*info*/, btManifoldResult* out) {
    out->setPersistentManifold(manifold_);
    const auto& hull_a = *static_cast<const RobotHull*>(a->getCollisionShape());
    const auto& hull_b = *static_cast<const RobotHull*>(b->getCollisionShape());
    const btTransform& ta = a->getWorldTransform();
    const btTransform& tb = b->getWorldTransform();
    // Turned about z only: each basis' first column is (cos, sin, 0).
    const float ca = ta.getBasis()[0].x();
    const float sa = ta.getBasis()[1].x();
    const float cb = tb.getBasis()[0].x();
    const float sb = tb.getBasis()[1].x();
    const btVector3 d = tb.getOrigin() - ta.getOrigin();
    const float x = ca * d.x() + sa * d.y();
    const float y = -sa * d.x() + ca * d.y();
    const float margins = hull_a.getMargin() + hull_b.getMargin();
    const float reach = manifold_->getContactBreakingThreshold() + out->m_closestPointDistanceThreshold;
    const float apart = hull_a.outline().radius_m + hull_b.outline().radius_m + margins + reach;
    if (x * x + y * y <= apart * apart) {
        const OutlineContact c =
            outline_contact(hull_a.outline(), hull_b.outline(), x, y, ca * cb + sa * sb, ca * sb - sa * cb);
        // Back to the world, on b's surface (its margin out along the normal), at b's height.
        const float nx = ca * c.normal_x - sa * c.normal_y;
        const float ny = sa * c.normal_x + ca * c.normal_y;
        for (std::size_t i = 0; i < static_cast<std::size_t>(c.points); ++i) {
            const float distance = c.distance_m[i] - margins;
            if (distance >= reach) continue;
            const float px = ca * c.x[i] - sa * c.y[i] + ta.getOrigin().x() + hull_b.getMargin() * nx;
            const float py = sa * c.x[i] + ca * c.y[i] + ta.getOrigin().y() + hull_b.getMargin() * ny;
            out->addContactPoint(btVector3(nx, ny, 0.0f), btVector3(px, py, tb.getOrigin().z()), distance);
        }
    }
    out->refreshContactPoints();
}

btCollisionAlgorithm* RobotContactAlgorithm::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b) {
    void* memory = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(RobotContactAlgorithm));
    return new (memory) RobotContactAlgorithm(ci, a, b);
}

}  // namespace rd::sim
