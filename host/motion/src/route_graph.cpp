#include "route_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace rd::motion {
namespace {

constexpr int kCorners = 8;               // an octagon round each disc
constexpr double kRim_m = 0.02;           // the octagon's edges this far outside the disc
constexpr double kTouch_m = 1e-4;         // an edge may touch a disc this deeply (rounding)
constexpr std::size_t kMaxChecks = 3000;  // a search gives up after checking this many edges

bool inside_box(const GraphScene::Box& b, const Eigen::Vector2d& p, double shrink) {
    return p.x() > b.min.x() + shrink && p.x() < b.max.x() - shrink && p.y() > b.min.y() + shrink &&
           p.y() < b.max.y() - shrink;
}

// Whether the segment a-b passes through the box's inside (the box shrunk a hair, so an
// edge that runs along its side does not).
bool crosses_box(const GraphScene::Box& box, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    constexpr double kShrink = 1e-6;
    double t0 = 0, t1 = 1;
    const Eigen::Vector2d d = b - a;
    for (int k = 0; k < 2; ++k) {
        const double lo = box.min[k] + kShrink, hi = box.max[k] - kShrink;
        if (std::abs(d[k]) < 1e-12) {
            if (a[k] <= lo || a[k] >= hi) return false;
            continue;
        }
        double e0 = (lo - a[k]) / d[k], e1 = (hi - a[k]) / d[k];
        if (e0 > e1) std::swap(e0, e1);
        t0 = std::max(t0, e0);
        t1 = std::min(t1, e1);
        if (t0 >= t1) return false;
    }
    return true;
}

double distance_to_segment_sq(const Eigen::Vector2d& c, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double n = ab.squaredNorm();
    const double t = n > 0 ? std::clamp((c - a).dot(ab) / n, 0.0, 1.0) : 0.0;
    return (a + t * ab - c).squaredNorm();
}

struct Search {
    const GraphScene& scene;
    std::vector<Eigen::Vector2d> nodes;
    std::vector<int>& blockers;
    std::span<const int> round;

    // -1: a-b is free; else the disc (or -2: an area) in its way. Discs holding an end are
    // not in the way (the start or the goal may stand on a rim).
    [[nodiscard]] int blocked(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
        const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
        for (std::size_t i = 0; i < scene.discs.size(); ++i) {
            const GraphScene::Disc& d = scene.discs[i];
            const double r = d.radius - kTouch_m;
            if (d.centre.x() + r < lo.x() || d.centre.x() - r > hi.x() || d.centre.y() + r < lo.y() ||
                d.centre.y() - r > hi.y()) {
                continue;  // its box and the segment's apart
            }
            if ((a - d.centre).squaredNorm() < r * r || (b - d.centre).squaredNorm() < r * r) continue;
            if (distance_to_segment_sq(d.centre, a, b) < r * r) return static_cast<int>(i);
        }
        for (const GraphScene::Box& box : scene.areas) {
            if (crosses_box(box, a, b)) return -2;
        }
        return -1;
    }
    void note_blocker(int disc) const {
        if (disc < 0) return;
        if (std::find(round.begin(), round.end(), disc) != round.end()) return;
        if (std::find(blockers.begin(), blockers.end(), disc) == blockers.end()) blockers.push_back(disc);
    }
    [[nodiscard]] bool free_point(const Eigen::Vector2d& p) const {
        if (!inside_box(scene.field, p, 0)) return false;
        for (const GraphScene::Disc& d : scene.discs) {
            if ((p - d.centre).squaredNorm() < d.radius * d.radius) return false;
        }
        return std::none_of(scene.areas.begin(), scene.areas.end(),
                            [&](const GraphScene::Box& b) { return inside_box(b, p, 1e-6); });
    }
};

}  // namespace

bool shortest_way(const GraphScene& scene, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                  std::span<const int> round, std::vector<Eigen::Vector2d>& vias, std::vector<int>& blockers) {
    vias.clear();
    Search s{scene, {from, to}, blockers, round};
    for (const int i : round) {
        const GraphScene::Disc& d = scene.discs[static_cast<std::size_t>(i)];
        // Corners half a step off the direction to the start, so that one edge faces it.
        const Eigen::Vector2d toward = from - d.centre;
        const double phase = std::atan2(toward.y(), toward.x()) + std::numbers::pi / kCorners;
        const double rim = (d.radius + kRim_m) / std::cos(std::numbers::pi / kCorners);
        for (int k = 0; k < kCorners; ++k) {
            const double a = phase + 2 * std::numbers::pi * k / kCorners;
            const Eigen::Vector2d p = d.centre + rim * Eigen::Vector2d(std::cos(a), std::sin(a));
            if (s.free_point(p)) s.nodes.push_back(p);
        }
    }
    for (const Eigen::Vector2d& c : scene.corners) {
        if (s.free_point(c)) s.nodes.push_back(c);
    }
    // A*: an edge is checked for discs in the way only when it would shorten the way to its
    // end (most never do).
    const std::size_t n = s.nodes.size();
    constexpr double kInf = std::numeric_limits<double>::infinity();
    std::vector<double> g(n, kInf), h(n);
    for (std::size_t i = 0; i < n; ++i) h[i] = (s.nodes[i] - to).norm();
    std::vector<int> parent(n, -1);
    std::vector<unsigned char> closed(n, 0);
    struct Entry {
        double f;
        std::size_t node;
        bool operator<(const Entry& o) const { return f > o.f; }  // a min-heap
    };
    std::vector<Entry> heap;
    heap.reserve(2 * n);
    g[0] = 0;
    heap.push_back({h[0], 0});
    std::size_t checks = 0;
    while (!heap.empty()) {
        std::pop_heap(heap.begin(), heap.end());
        const std::size_t u = heap.back().node;
        heap.pop_back();
        if (closed[u]) continue;
        closed[u] = 1;
        if (u == 1) break;
        for (std::size_t m = 1; m < n; ++m) {
            if (closed[m]) continue;
            const double tentative = g[u] + (s.nodes[u] - s.nodes[m]).norm();
            if (tentative >= g[m]) continue;
            if (++checks > kMaxChecks) return false;
            const int in_way = s.blocked(s.nodes[u], s.nodes[m]);
            if (in_way != -1) {
                s.note_blocker(in_way);
                continue;
            }
            g[m] = tentative;
            parent[m] = static_cast<int>(u);
            heap.push_back({tentative + h[m], m});
            std::push_heap(heap.begin(), heap.end());
        }
    }
    if (!closed[1]) return false;
    for (int i = parent[1]; i > 0; i = parent[static_cast<std::size_t>(i)]) {
        vias.push_back(s.nodes[static_cast<std::size_t>(i)]);
    }
    std::reverse(vias.begin(), vias.end());
    return true;
}

}  // namespace rd::motion
