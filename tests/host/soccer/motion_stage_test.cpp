// The motion stage's own steering: the last decimetres to a spot to stand on.
#include "rd/soccer/motion_stage.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "rd/soccer/rules.hpp"
#include "scene.hpp"

#include <CppUTest/TestHarness.h>

using namespace rd::soccer;
using rd::referee::Phase;
using rd::soccer::test::Scene;

namespace {

// The field velocity commanded to robot 1, standing still at the origin facing +x, for an
// intent to stand at `target`.
Eigen::Vector2d commanded(const Eigen::Vector2d& target, bool wants_ball) {
    Scene scene;
    scene.phase(Phase::Running).ball(3.0, 2.0).ours(1, 0.0, 0.0);
    const Situation s = analyse(scene.get());
    Intent in;
    in.target_m = target;
    in.wants_ball = wants_ball;
    const RulesConfig rules_config;
    const RobotRules rules = rules_for(s, RoleKind::Other, false, rules_config);
    MotionStage stage;
    RobotDebug debug;
    const RobotAbilities robot;
    const auto c = stage.command(s, *s.ours(1), in, rules, robot, rules_config, false, debug);
    return {c.vx_mps, c.vy_mps};
}

}  // namespace

TEST_GROUP(MotionStage){};

// Within 0.25 m of its spot a robot steers itself in proportion to what is left (4 /s), never faster
// than it can brake from (3 m/s^2): it settles instead of swinging past (the planner's
// time-optimal command from a state the vision shows late overshoots). Farther out, and
// on the way to the ball, the planner drives: from rest, one period's acceleration.
TEST(MotionStage, ARobotSettlesOnItsSpotInProportion) {
    const RobotAbilities robot;
    for (const double d : {0.24, 0.1, 0.02}) {
        const Eigen::Vector2d v = commanded({d, 0.0}, false);
        const double expected =
            std::min({4.0 * d, std::sqrt(2.0 * robot.limits.decel_mps2 * d), robot.limits.v_max_mps});
        DOUBLES_EQUAL(expected, v.x(), 1e-3);
        DOUBLES_EQUAL(0.0, v.y(), 1e-3);
    }
    CHECK(commanded({0.2, 0.0}, true).x() < 0.2);   // to the ball: the planner's
    CHECK(commanded({0.4, 0.0}, false).x() < 0.2);  // farther: the planner's
}

// The time an ideal robot (it does what it is told) standing at `from` in a STOP takes to
// leave their defense area's keep-out, heading for `spot`; -1 if not within 2 s. `theirs`
// stand still. `direction` (when given) checks each command after the first few.
double time_to_leave(Eigen::Vector2d p, const Eigen::Vector2d& spot, const std::vector<Eigen::Vector2d>& theirs,
                     const std::function<bool(const Eigen::Vector2d&)>& direction = {}) {
    const RulesConfig rules_config;
    const RobotAbilities robot;
    MotionStage stage;
    Eigen::Vector2d v{0.0, 0.0};
    const double dt = robot.period_s;
    for (int i = 0; i < 125; ++i) {
        Scene scene;
        scene.phase(Phase::Stop).ball(0.0, 0.0).ours(1, p.x(), p.y(), 0.0, v.x(), v.y());
        for (std::size_t k = 0; k < theirs.size(); ++k)
            scene.theirs(static_cast<std::uint8_t>(k), theirs[k].x(), theirs[k].y());
        const Situation s = analyse(scene.get());
        const RobotRules rules = rules_for(s, RoleKind::Other, false, rules_config);
        CHECK(rules.their_defense_margin_m >= 0.2);
        if (!s.field.in_their_defense(p, 0.09 + rules.their_defense_margin_m)) return i * dt;
        Intent in;
        in.target_m = spot;
        RobotDebug debug;
        const auto c = stage.command(s, *s.ours(1), in, rules, robot, rules_config, false, debug);
        v = {c.vx_mps, c.vy_mps};
        if (direction && i > 3) CHECK(direction(v));
        p += v * dt;
    }
    return -1.0;
}

// The game stopped with our robot deep in their defense area's keep-out (it followed its
// shot; 0.34 m in STOP: robot radius and the rules' margin): it leaves by the nearest
// edge, 0.39 m to the side, before it heads for its spot 1.3 m beyond the area's front,
// and is out in well under the stop's 2 s of grace. Planned as if the area were open, the
// way to the spot crossed 1.1 m of it. An ideal robot that does what it is told.
TEST(MotionStage, ARobotInTheirDefenseAreaInStopLeavesByTheNearestEdge) {
    const double t = time_to_leave({4.3, -0.95}, {3.0, -0.9}, {},
                                   [](const Eigen::Vector2d& v) { return v.y() < -std::fabs(v.x()); });
    CHECK(t > 0.0);
    CHECK(t < 0.8);
}

// Seed 108: their team stood in front of its defense area in a STOP, our robot among
// them 8 cm from the area; the nearest point out was taken by one of theirs, so the way
// there went nowhere and the robot stood inside for 2.3 s. It takes the nearest free one.
TEST(MotionStage, ARobotPennedInTheirDefenseAreaLeavesByAFreeWay) {
    const std::vector<Eigen::Vector2d> theirs{{3.266, -0.060}, {3.091, 0.218},  {3.114, 0.044},
                                              {2.922, 0.081},  {3.433, -0.254}, {3.271, 0.189}};
    const double t = time_to_leave({3.416, 0.045}, {2.5, 0.0}, theirs);
    CHECK(t > 0.0);
    CHECK(t < 1.5);
}
