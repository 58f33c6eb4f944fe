#include "rd/soccer/geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "rd/soccer/field.hpp"

namespace rd::soccer {

Eigen::Vector2d closest_point_on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return a + t * ab;
}

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (p - closest_point_on_segment(p, a, b)).norm();
}

double angle_of(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }
Eigen::Vector2d unit(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

namespace {

// Where a ray from `from` along `ray` meets the goal line, as the mouth's parameter; a
// ray parallel to it or running away from it reaches that end of the line.
double mouth_parameter(const Eigen::Vector2d& from, const Eigen::Vector2d& ray, const Eigen::Vector2d& post_a,
                       const Eigen::Vector2d& dir, const Eigen::Vector2d& normal, double from_side, double len) {
    const double denom = ray.dot(normal);
    if (std::abs(denom) < 1e-9 || -from_side / denom <= 0.0) return ray.dot(dir) > 0.0 ? 1e9 : -1e9;
    const Eigen::Vector2d hit = from + ray * (-from_side / denom);
    return (hit - post_a).dot(dir) / len;
}

}  // namespace

std::optional<Opening> widest_opening(const Eigen::Vector2d& from, const Eigen::Vector2d& post_a,
                                      const Eigen::Vector2d& post_b, std::span<const Circle> blockers) {
    // Work in the parameter s in [0, 1] along the mouth; a blocker casts a shadow interval.
    const Eigen::Vector2d mouth = post_b - post_a;
    const double len = mouth.norm();
    if (len <= 0.0) return std::nullopt;
    const Eigen::Vector2d dir = mouth / len;
    const Eigen::Vector2d normal(-dir.y(), dir.x());
    const double from_side = (from - post_a).dot(normal);
    if (std::abs(from_side) < 1e-6) return std::nullopt;  // on the goal line: no view of the mouth
    // A few blockers (a team): their shadows on the stack, no allocation per call.
    constexpr std::size_t kInline = 16;
    std::array<std::pair<double, double>, kInline> inline_shadows;
    std::vector<std::pair<double, double>> more;
    if (blockers.size() > kInline) more.resize(blockers.size());
    const std::span<std::pair<double, double>> room = more.empty()
                                                          ? std::span<std::pair<double, double>>(inline_shadows)
                                                          : std::span<std::pair<double, double>>(more);
    std::size_t shadows = 0;
    for (const Circle& c : blockers) {
        const Eigen::Vector2d rel = c.centre - from;
        const double dist = rel.norm();
        const double r = c.radius_m + kBallRadius_m;
        const double c_side = (c.centre - post_a).dot(normal);
        // Only blockers between the kicker and the goal line cast a shadow on the mouth.
        if (c_side * from_side <= 0.0 && std::abs(c_side) > r) continue;
        if (std::abs(c_side) > std::abs(from_side) + r) continue;
        if (dist <= r) return std::nullopt;  // the kicker is inside a blocker's reach
        // The two tangent rays: the way to the centre turned either way by asin(r / dist),
        // by its sine and cosine (no angles needed).
        const double sin_half = r / dist;
        const double cos_half = std::sqrt(1.0 - sin_half * sin_half);
        const Eigen::Vector2d u = rel / dist;
        const Eigen::Vector2d left(u.x() * cos_half - u.y() * sin_half, u.x() * sin_half + u.y() * cos_half);
        const Eigen::Vector2d right(u.x() * cos_half + u.y() * sin_half, u.y() * cos_half - u.x() * sin_half);
        const double s_left = mouth_parameter(from, left, post_a, dir, normal, from_side, len);
        const double s_right = mouth_parameter(from, right, post_a, dir, normal, from_side, len);
        room[shadows++] = {std::min(s_left, s_right), std::max(s_left, s_right)};
    }
    const auto cast = room.first(shadows);
    std::sort(cast.begin(), cast.end());
    // The ball must pass inside the posts: shrink the mouth by the ball radius.
    const double margin = kBallRadius_m / len;
    double cursor = margin;
    const double end = 1.0 - margin;
    double best_lo = 0.0, best_hi = -1.0, best_angle = -1.0;
    const auto consider = [&](double lo, double hi) {
        if (hi <= lo) return;
        const Eigen::Vector2d a = post_a + dir * (lo * len) - from;
        const Eigen::Vector2d b = post_a + dir * (hi * len) - from;
        // The angle between the two (0 to pi), by one arctangent.
        const double angle = std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
        if (angle > best_angle) {
            best_angle = angle;
            best_lo = lo;
            best_hi = hi;
        }
    };
    for (const auto& [lo, hi] : cast) {
        if (lo > cursor) consider(cursor, std::min(lo, end));
        cursor = std::max(cursor, hi);
        if (cursor >= end) break;
    }
    if (cursor < end) consider(cursor, end);
    if (best_angle < 0.0) return std::nullopt;
    return Opening{post_a + dir * (best_lo * len), post_a + dir * (best_hi * len), best_angle};
}

double line_clearance(const Eigen::Vector2d& from, const Eigen::Vector2d& to, std::span<const Circle> circles) {
    double clearance = std::numeric_limits<double>::infinity();
    for (const Circle& c : circles) {
        if ((c.centre - from).norm() <= c.radius_m || (c.centre - to).norm() <= c.radius_m) continue;
        clearance = std::min(clearance, distance_to_segment(c.centre, from, to) - c.radius_m);
    }
    return clearance;
}

}  // namespace rd::soccer
