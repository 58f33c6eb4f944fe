#pragma once
// The team-relative frame: the vision frame, rotated by pi when our goal is at +x.
// Derived once, here; skills never flip coordinates themselves.
#include <Eigen/Core>

#include "rd/vision/types.hpp"

namespace rd::world {

struct TeamFrame {
    bool flipped = false;

    [[nodiscard]] Eigen::Vector2d point(const Eigen::Vector2d& p) const { return flipped ? (-p).eval() : p; }
    [[nodiscard]] Eigen::Vector2d vector(const Eigen::Vector2d& v) const { return flipped ? (-v).eval() : v; }
    [[nodiscard]] double angle(double rad) const;  // stays in [-pi, pi)
    // The frame is its own inverse: the same calls map team coordinates back to vision.
};

// The field's lines and arcs rotated by pi (for a flipped team frame): points and arcs
// move, and each shape becomes its mirror (left goal line <-> right goal line, top touch
// line <-> bottom, ...), so `shape` names what the line is in the team frame. `name`
// stays as the vision sent it.
[[nodiscard]] vision::FieldMarkings rotated_markings(const vision::FieldMarkings& markings);

}  // namespace rd::world
