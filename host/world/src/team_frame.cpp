#include "rd/world/team_frame.hpp"

#include <numbers>

#include "rd/tracker/robot_filter.hpp"

namespace rd::world {

double TeamFrame::angle(double rad) const {
    return flipped ? tracker::wrap_angle(rad + std::numbers::pi) : tracker::wrap_angle(rad);
}

namespace {

vision::FieldShape mirrored(vision::FieldShape s) {
    using vision::FieldShape;
    switch (s) {
        case FieldShape::TopTouchLine: return FieldShape::BottomTouchLine;
        case FieldShape::BottomTouchLine: return FieldShape::TopTouchLine;
        case FieldShape::LeftGoalLine: return FieldShape::RightGoalLine;
        case FieldShape::RightGoalLine: return FieldShape::LeftGoalLine;
        case FieldShape::LeftPenaltyStretch: return FieldShape::RightPenaltyStretch;
        case FieldShape::RightPenaltyStretch: return FieldShape::LeftPenaltyStretch;
        case FieldShape::LeftFieldLeftPenaltyStretch: return FieldShape::RightFieldRightPenaltyStretch;
        case FieldShape::RightFieldRightPenaltyStretch: return FieldShape::LeftFieldLeftPenaltyStretch;
        case FieldShape::LeftFieldRightPenaltyStretch: return FieldShape::RightFieldLeftPenaltyStretch;
        case FieldShape::RightFieldLeftPenaltyStretch: return FieldShape::LeftFieldRightPenaltyStretch;
        default: return s;  // the centre circle, halfway and centre lines map onto themselves
    }
}

}  // namespace

vision::FieldMarkings rotated_markings(const vision::FieldMarkings& markings) {
    const TeamFrame flip{true};
    vision::FieldMarkings out = markings;
    for (auto& l : out.lines) {
        l.shape = mirrored(l.shape);
        l.p1_m = flip.point(l.p1_m);
        l.p2_m = flip.point(l.p2_m);
    }
    for (auto& a : out.arcs) {
        a.shape = mirrored(a.shape);
        a.center_m = flip.point(a.center_m);
        // Both turned by pi, not wrapped: the arc keeps its extent (a full circle stays one).
        a.a1_rad += std::numbers::pi;
        a.a2_rad += std::numbers::pi;
    }
    return out;
}

}  // namespace rd::world
