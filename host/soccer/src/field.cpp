#include "rd/soccer/field.hpp"

#include <algorithm>
#include <cmath>

namespace rd::soccer {

namespace {

// A defense area as a box: x from the goal line inward by depth, |y| <= width / 2.
struct Box {
    double x_min, x_max, y_min, y_max;
    [[nodiscard]] Field::Gap gap(const Eigen::Vector2d& p) const {
        const Eigen::Vector2d q{std::clamp(p.x(), x_min, x_max), std::clamp(p.y(), y_min, y_max)};
        const double d = (q - p).norm();
        if (d < 1e-12) return {0.0, {0.0, 0.0}};
        return {d, (q - p) / d};
    }
    [[nodiscard]] bool contains(const Eigen::Vector2d& p) const {
        return p.x() >= x_min && p.x() <= x_max && p.y() >= y_min && p.y() <= y_max;
    }
    // Nearest point on the boundary, leaving only through the sides that face the field.
    [[nodiscard]] Eigen::Vector2d push_out(const Eigen::Vector2d& p, bool open_toward_plus_x) const {
        const double to_front = open_toward_plus_x ? x_max - p.x() : p.x() - x_min;
        const double to_left = y_max - p.y();
        const double to_right = p.y() - y_min;
        constexpr double kBeyond = 1e-6;  // just outside the closed box, not on its edge
        if (to_front <= to_left && to_front <= to_right) {
            return {open_toward_plus_x ? x_max + kBeyond : x_min - kBeyond, p.y()};
        }
        if (to_left <= to_right) return {p.x(), y_max + kBeyond};
        return {p.x(), y_min - kBeyond};
    }
};

Box our_box(const Field& f, double margin) {
    // Behind the goal line the area extends through the run-off: nobody may cut through it.
    return {-f.half_length() - f.boundary_m - margin, -f.half_length() + f.defense_depth_m + margin,
            -0.5 * f.defense_width_m - margin, 0.5 * f.defense_width_m + margin};
}

Box their_box(const Field& f, double margin) {
    return {f.half_length() - f.defense_depth_m - margin, f.half_length() + f.boundary_m + margin,
            -0.5 * f.defense_width_m - margin, 0.5 * f.defense_width_m + margin};
}

}  // namespace

Field Field::from(const vision::FieldGeometry& g) {
    Field f;
    f.length_m = g.length_m;
    f.width_m = g.width_m;
    f.boundary_m = g.boundary_width_m;
    f.goal_width_m = g.goal_width_m;
    f.goal_depth_m = g.goal_depth_m;
    f.defense_depth_m = g.penalty_area_depth_m;
    f.defense_width_m = g.penalty_area_width_m;
    return f;
}

bool Field::in_field(const Eigen::Vector2d& p, double margin) const {
    return std::abs(p.x()) <= half_length() - margin && std::abs(p.y()) <= half_width() - margin;
}

bool Field::in_our_defense(const Eigen::Vector2d& p, double margin) const { return our_box(*this, margin).contains(p); }

bool Field::in_their_defense(const Eigen::Vector2d& p, double margin) const {
    return their_box(*this, margin).contains(p);
}

Eigen::Vector2d Field::clamp_to_field(const Eigen::Vector2d& p, double margin) const {
    const double hx = std::max(0.0, half_length() - margin);
    const double hy = std::max(0.0, half_width() - margin);
    return {std::clamp(p.x(), -hx, hx), std::clamp(p.y(), -hy, hy)};
}

Eigen::Vector2d Field::out_of_our_defense(const Eigen::Vector2d& p, double margin) const {
    const Box b = our_box(*this, margin);
    return b.contains(p) ? b.push_out(p, true) : p;
}

Eigen::Vector2d Field::out_of_their_defense(const Eigen::Vector2d& p, double margin) const {
    const Box b = their_box(*this, margin);
    return b.contains(p) ? b.push_out(p, false) : p;
}

std::vector<Eigen::Vector2d> Field::around_their_defense(double margin, double step) const {
    const Box b = their_box(*this, margin);
    std::vector<Eigen::Vector2d> out;
    for (double y = b.y_min; y <= b.y_max + 1e-9; y += step) out.emplace_back(b.x_min, y);
    for (double x = b.x_min; x <= half_length() + boundary_m + 1e-9; x += step) {
        out.emplace_back(x, b.y_max);
        out.emplace_back(x, b.y_min);
    }
    return out;
}

Field::Gap Field::gap_to_our_defense(const Eigen::Vector2d& p, double margin) const {
    return our_box(*this, margin).gap(p);
}

Field::Gap Field::gap_to_their_defense(const Eigen::Vector2d& p, double margin) const {
    return their_box(*this, margin).gap(p);
}

}  // namespace rd::soccer
