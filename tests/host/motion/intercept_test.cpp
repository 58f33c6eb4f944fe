// The paper's intercept (§5) against its formulas worked independently, and Best in every
// case the issue lists.
#include <cmath>
#include <numbers>

#include "rd/motion/ball_roll.hpp"
#include "rd/motion/intercept_paper.hpp"
#include "support/reach_reference.hpp"
#include "support/scenarios.hpp"

// CppUTest last: its leak-detecting new must not reach the standard headers.
#include <CppUTest/TestHarness.h>

using rd::motion::InterceptRequest;
using rd::motion::InterceptResult;
using rd::motion::Method;

namespace {

InterceptRequest base_request() {
    InterceptRequest r;
    r.limits = {2, 3, 3};
    r.ball_decel_mps2 = 0.4;
    r.offset_m = 0.09;
    r.aim = {4.5, 0};
    return r;
}

// The printed Fig. 8 / Fig. 9 distance d(T) minus d_R^(p) for the paper case below, written
// out again by hand: B = (0,0), V_B = (1,0), R = (-1,0.3), V_R = (1.2,0), G = (4.5,0).
double printed_gap(double T) {
    const double s = std::numbers::sqrt2;
    const double a = 3 / s, d = 3 / s, v = 2 / s, vrp = 1.2;
    const double vb = 1 - 0.4 * T;
    const double bx = 0.5 * (1 + vb) * T;
    const double d_p = bx - 0.09 + 1;  // R' = B' - L (1,0): G is ahead on the same line
    const double b = vb + d * T;
    double T1 = (b - vrp) / (d + a);
    const double V1 = a * T1 + vrp;
    if (V1 <= v) return 0.5 * ((vrp + V1) * T1 + (V1 + vb) * (T - T1)) - d_p;
    T1 = (v - vrp) / a;
    const double T2 = (b - v) / d - T1, T3 = T - (T1 + T2);
    return v * T - 0.5 * ((v - vrp) * T1 + (v - vb) * T3) - d_p;
}

InterceptRequest paper_case() {
    InterceptRequest r = base_request();
    r.method = Method::Paper;
    r.ball_vel = {1, 0};
    r.robot = {{-1, 0.3}, {1.2, 0}};
    return r;
}

}  // namespace

TEST_GROUP(InterceptPaper){};

TEST(InterceptPaper, SolvesThePrintedEquationsForT) {
    double lo = 1e-3, hi = 2.5;  // the printed gap changes sign once on (0, stop time]
    for (int i = 0; i < 200; ++i) ((printed_gap(0.5 * (lo + hi)) < 0) ? lo : hi) = 0.5 * (lo + hi);
    const rd::motion::PaperSolution s = rd::motion::solve_paper(paper_case());
    CHECK(s.converged && s.profile_valid && s.q_done_by_T);
    DOUBLES_EQUAL(0.5 * (lo + hi), s.T, 1e-8);
    CHECK(s.newton_steps > 0);
    // The profile reaches |V'_B| after d_R^(p), and q stops after d_R^(q) = -0.3.
    DOUBLES_EQUAL(s.d_p, s.p_profile.at(s.T).pos, 1e-7);
    DOUBLES_EQUAL(1 - 0.4 * s.T, s.p_profile.at(s.T).vel, 1e-9);
    DOUBLES_EQUAL(-0.3, s.d_q, 1e-12);
    DOUBLES_EQUAL(-0.3, s.q_profile.at(s.T).pos, 1e-9);
    // The preconditions hold here: d_p >= d_q and V_R^(p) = 1.2 >= |V_B| = 1.
    CHECK(s.d_p >= s.d_q);
}

TEST(InterceptPaper, SaturatedProfileHoldsVmaxOverSqrt2) {
    InterceptRequest r = paper_case();
    r.robot.pos = {-3, 0.3};  // far behind: the robot must cruise
    const rd::motion::PaperSolution s = rd::motion::solve_paper(r);
    CHECK(s.converged && s.saturated && s.profile_valid);
    const double v = 2 / std::numbers::sqrt2;
    DOUBLES_EQUAL(v, s.p_profile.at(s.T1 + 0.5 * s.T2).vel, 1e-9);
    DOUBLES_EQUAL((v - 1.2) / (3 / std::numbers::sqrt2), s.T1, 1e-12);  // T1 = (V'max - V_R^(p)) / A'_R
    DOUBLES_EQUAL(s.d_p, s.p_profile.at(s.T).pos, 1e-7);
}

TEST(InterceptPaper, CommandIsTheProfilesAfterOnePeriod) {
    const InterceptRequest r = paper_case();
    const InterceptResult res = rd::motion::intercept(r);
    CHECK(res.ok);
    const rd::motion::PaperSolution s = rd::motion::solve_paper(r);
    const Eigen::Vector2d expected = s.p_profile.at(r.period_s).vel * s.p + s.q_profile.at(r.period_s).vel * s.q;
    CHECK((res.command - expected).norm() < 1e-12);
}

TEST(InterceptPaper, BallAtRestHasNoDirection) {
    InterceptRequest r = paper_case();
    r.ball_vel = {0, 0};
    const InterceptResult res = rd::motion::intercept(r);
    CHECK_FALSE(res.ok);
    CHECK(res.reason.find("at rest") != std::string::npos);
}

TEST(InterceptPaper, PastTheStopThePrintedBallRollsBack) {
    // A slow ball (stops after 1.25 s) and a robot far away: the solved T is past the stop,
    // where |V'_B| = |V_B| - D_B T is negative and B' comes back toward where it started.
    InterceptRequest r = paper_case();
    r.ball_vel = {0.5, 0};
    r.robot = {{-4, 2.5}, {0, 0}};
    const rd::motion::PaperSolution s = rd::motion::solve_paper(r);
    CHECK(s.converged);
    const rd::motion::BallRoll ball{r.ball_pos, r.ball_vel, r.ball_decel_mps2};
    CHECK(s.T > ball.stop_time());
    CHECK(s.ball_speed_at_T < 0);
    const Eigen::Vector2d real = rd::motion::meet_point(ball.position(s.T), r.aim, r.offset_m, s.p);
    CHECK((real - s.meet).norm() > 0.05);
}

TEST(InterceptPaper, QDistanceLargerThanPCanLeaveQUnfinished) {
    // d_R^(q) >> d_R^(p): the q profile, planned with A'_R and V'_max, needs longer than T.
    InterceptRequest r = paper_case();
    r.robot = {{-0.5, -2.5}, {1.2, 0}};
    const rd::motion::PaperSolution s = rd::motion::solve_paper(r);
    CHECK(s.converged);
    CHECK(std::abs(s.d_q) > s.d_p);
    CHECK_FALSE(s.q_done_by_T);
    CHECK_FALSE(rd::motion::intercept(r).ok);
    r.method = Method::Best;
    CHECK(rd::motion::testing::check_feasible(r, rd::motion::intercept(r)).empty());
}

TEST_GROUP(InterceptBest){};

TEST(InterceptBest, BallAtRestIsAPlainTrajectory) {
    InterceptRequest r = base_request();
    r.ball_pos = {1, 1};
    r.robot = {{-1, -1}, {0, 0}};
    const InterceptResult res = rd::motion::intercept(r);
    CHECK(rd::motion::testing::check_feasible(r, res).empty());
    const Eigen::Vector2d meet = rd::motion::meet_point(r.ball_pos, r.aim, r.offset_m, {1, 0});
    CHECK((res.meet - meet).norm() < 1e-12);
    // Best plans in the frame of the ball's line to the aim (any frame gives a valid plan).
    const Eigen::Vector2d away = r.ball_pos - r.aim;
    const double frame = std::atan2(away.y(), away.x());
    DOUBLES_EQUAL(rd::motion::Trajectory2D::plan_in_frame(r.robot, meet, {0, 0}, r.limits, frame).duration(), res.T,
                  1e-9);
    CHECK(res.meet_vel.norm() == 0);
}

TEST(InterceptBest, BallStoppingBeforeTIsMetWhereItStops) {
    InterceptRequest r = base_request();
    r.ball_pos = {0, 0};
    r.ball_vel = {0.4, 0};  // stops after 1 s, 0.2 m on
    r.robot = {{-4, 2.5}, {0, 0}};
    const InterceptResult res = rd::motion::intercept(r);
    CHECK(rd::motion::testing::check_feasible(r, res).empty());
    CHECK(res.T > 1);
    DOUBLES_EQUAL(0.2 + 0.09 * (0.2 - 4.5) / std::abs(0.2 - 4.5), res.meet.x(), 1e-9);
    CHECK(res.meet_vel.norm() == 0);
}

TEST(InterceptBest, BallRollingTowardTheRobot) {
    InterceptRequest r = base_request();
    r.ball_pos = {2, 0};
    r.ball_vel = {-1.5, 0};
    r.robot = {{-2, 0.2}, {0, 0}};
    const InterceptResult res = rd::motion::intercept(r);
    CHECK(rd::motion::testing::check_feasible(r, res).empty());
    CHECK((res.meet_vel - rd::motion::BallRoll{r.ball_pos, r.ball_vel, 0.4}.velocity(res.T)).norm() < 1e-9);
    const double t_ref = rd::motion::testing::reference_meet_time(r, 40);
    CHECK(res.T <= 1.2 * t_ref);
}

TEST(InterceptBest, BallFasterThanTheRobotIsMetOnceItHasSlowedToVmax) {
    InterceptRequest r = base_request();
    r.ball_pos = {-3, 0};
    r.ball_vel = {3.2, 0.3};
    r.robot = {{-2, -1}, {0, 0}};
    r.field.length_m = 30;  // room for the ball to slow down
    const InterceptResult res = rd::motion::intercept(r);
    CHECK(rd::motion::testing::check_feasible(r, res).empty());
    CHECK(res.intercepted);
    CHECK(res.meet_vel.norm() <= 2 + 1e-9);
    CHECK(res.T >= (std::hypot(3.2, 0.3) - 2) / 0.4 - 1e-3);
}

TEST(InterceptBest, StartVelocityAboveThePerAxisLimit) {
    InterceptRequest r = base_request();
    r.ball_pos = {0, 0};
    r.ball_vel = {1, 0};
    r.robot = {{-1, 1}, {0.3, -1.9}};  // 1.92 m/s, almost all across the ball's line
    const InterceptResult res = rd::motion::intercept(r);
    CHECK(rd::motion::testing::check_feasible(r, res).empty());
}

TEST(InterceptBest, BallLeavingTheFieldGivesTheBestReachablePoint) {
    InterceptRequest r = base_request();
    r.ball_pos = {3.5, 2.5};
    r.ball_vel = {2, 2};
    r.robot = {{-4, -2.5}, {0, 0}};
    const InterceptResult res = rd::motion::intercept(r);
    CHECK(res.ok);
    CHECK_FALSE(res.intercepted);
    CHECK(r.field.inside_field(rd::motion::BallRoll{r.ball_pos, r.ball_vel, 0.4}.position(res.ball_time_s), 1e-6));
    CHECK(rd::motion::testing::check_feasible(r, res).empty());
}

TEST(InterceptBest, BeatsThePapersFixedSplit) {
    const InterceptRequest paper = paper_case();
    InterceptRequest best = paper;
    best.method = Method::Best;
    const InterceptResult p = rd::motion::intercept(paper), b = rd::motion::intercept(best);
    CHECK(p.ok && b.ok);
    CHECK(b.T < p.T);
}

TEST(InterceptBest, OffsetShrinksAsTheRobotGetsClose) {
    InterceptRequest r = base_request();
    r.ball_pos = {0, 0};
    r.ball_vel = {0.5, 0};
    r.robot = {{-0.25, 0}, {0.5, 0}};
    r.shrink_offset = true;
    const InterceptResult res = rd::motion::intercept(r);
    DOUBLES_EQUAL(0.09 * 0.25 / 0.5, res.offset_used_m, 1e-12);
    r.robot.pos = {-2, 0};
    DOUBLES_EQUAL(0.09, rd::motion::intercept(r).offset_used_m, 1e-12);
}

// The soccer skill asks for no sampled trajectory: the same solve, the same command, for
// both methods, over the benchmark's random scenarios.
TEST(InterceptBest, UnsampledSolveIsTheSameSolve) {
    for (const Method method : {Method::Best, Method::Paper}) {
        rd::motion::testing::Random random(11);
        for (int i = 0; i < 200; ++i) {
            InterceptRequest r = rd::motion::testing::random_scenario(random, method);
            const InterceptResult sampled = rd::motion::intercept(r);
            r.sample_trajectory = false;
            const InterceptResult bare = rd::motion::intercept(r);
            CHECK_EQUAL(sampled.ok, bare.ok);
            CHECK(bare.trajectory.empty());
            if (!sampled.ok) continue;
            CHECK_FALSE(sampled.trajectory.empty());
            CHECK_EQUAL(sampled.T, bare.T);
            CHECK(sampled.meet == bare.meet);
            CHECK(sampled.meet_vel == bare.meet_vel);
            CHECK(sampled.command == bare.command);
            CHECK_EQUAL(sampled.intercepted, bare.intercepted);
        }
    }
}

TEST(InterceptBest, RefusesBadInput) {
    InterceptRequest r = base_request();
    r.limits.v_max_mps = 0;
    CHECK_FALSE(rd::motion::intercept(r).ok);
    r = base_request();
    r.ball_vel.x() = std::nan("");
    CHECK_FALSE(rd::motion::intercept(r).ok);
    r = base_request();
    r.period_s = 0;
    CHECK_FALSE(rd::motion::intercept(r).ok);
}

TEST_GROUP(ReachReference){};

TEST(ReachReference, StraightRestToRestIsTheTrapezoid) {
    rd::motion::testing::ReachProblem p;
    p.p1 = {4, 0};
    const double exact = 4.0 / 2 + 2.0 / 3;
    CHECK(rd::motion::testing::reachable(p, exact * 1.01, 40));
    CHECK_FALSE(rd::motion::testing::reachable(p, exact * 0.99, 40));
}

TEST(ReachReference, TurningAtFullSpeedNeedsTheCircle) {
    // From (0,2) m/s to (2,0) m/s with no net displacement constraint beyond the end point of
    // a quarter turn: the velocity change needs |dv|/A = 2 sqrt2 / 3 s at least.
    rd::motion::testing::ReachProblem p;
    p.v0 = {0, 2};
    p.v1 = {2, 0};
    p.p1 = {1, 1};
    CHECK_FALSE(rd::motion::testing::reachable(p, 2 * std::numbers::sqrt2 / 3 * 0.99, 40));
}
