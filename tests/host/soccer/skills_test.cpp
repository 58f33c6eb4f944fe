#include "rd/soccer/skill.hpp"

#include <cmath>

#include "rd/soccer/geometry.hpp"
#include "scene.hpp"

#include <CppUTest/TestHarness.h>

using namespace rd::soccer;
using rd::referee::Phase;
using rd::soccer::test::Scene;

namespace {

const SkillConfig kConfig{};
const RobotAbilities kRobot{};

struct Frame {
    Situation situation;
    std::vector<std::uint8_t> threats;
    std::vector<Eigen::Vector2d> spots;
    std::vector<TeamMate> team;
    explicit Frame(const Scene& scene) : situation(analyse(scene.get())) {
        threats = rank_threats(situation);
        spots = rank_open_spots(situation, 8);
    }
    SkillContext context() const { return {situation, kConfig, kRobot, team, threats, spots}; }
    Intent run(SkillId skill, const SkillParams& p, std::uint8_t me_id) const {
        const rd::world::Robot* me = situation.ours(me_id);
        CHECK(me != nullptr);
        return run_skill(skill, p, context(), *me);
    }
};

SkillParams params(SkillId skill) { return default_params(skill_spec(skill)); }

SkillParams with(SkillId skill, std::size_t index, double value) {
    SkillParams p = params(skill);
    p.values[index] = value;
    return p;
}

}  // namespace

TEST_GROUP(Skills){};

TEST(Skills, TheGoalkeeperStandsOnTheBallsBisectorInsideTheDefenseArea) {
    Scene scene;
    scene.ball(-2.5, 1.5).ours(0, -4.3, 0.0).keeper(0);
    const Frame f(scene);
    const Intent in = f.run(SkillId::Goalkeeper, {}, 0);
    CHECK(f.situation.field.in_our_defense(in.target_m));
    // On the line from the goal centre toward the ball.
    const Eigen::Vector2d to_ball = (Eigen::Vector2d(-2.5, 1.5) - f.situation.field.our_goal()).normalized();
    const Eigen::Vector2d to_target = (in.target_m - f.situation.field.our_goal()).normalized();
    DOUBLES_EQUAL(1.0, to_ball.dot(to_target), 1e-9);
}

TEST(Skills, TheGoalkeeperMovesToWhereARollingBallCrossesItsLine) {
    Scene scene;
    // From (-2, 1) toward (-4.5, 0): crosses x = -4.38 at y = 1 - 2.38 / 2.5 = 0.048.
    scene.ball(-2.0, 1.0, -2.5, -1.0).ours(0, -4.3, 0.3).keeper(0);
    const Frame f(scene);
    const Intent in = f.run(SkillId::Goalkeeper, {}, 0);
    DOUBLES_EQUAL(-4.5 + 0.12, in.target_m.x(), 1e-9);
    DOUBLES_EQUAL(1.0 - 2.38 / 2.5, in.target_m.y(), 1e-9);
}

TEST(Skills, TheGoalkeeperStaysOnTheGoalLineAtTheirPenalty) {
    Scene scene;
    scene.phase(Phase::PreparePenalty, false).ball(-2.5, 0.0).ours(0, -4.0, 0.0).keeper(0).theirs(3, -2.8, 0.0);
    const Intent in = Frame(scene).run(SkillId::Goalkeeper, {}, 0);
    DOUBLES_EQUAL(-4.5 + kRobotRadius_m, in.target_m.x(), 1e-9);
}

TEST(Skills, ThreatsAreRankedByDistanceToOurGoalWithoutTheKickerOrTheirGoalkeeper) {
    Scene scene;
    scene.ball(0.0, 0.0)
        .theirs(1, 0.1, 0.0)  // at the ball: the kicker
        .theirs(2, -1.0, 1.0)
        .theirs(3, -3.0, -1.0)
        .theirs(4, 4.3, 0.0);  // in their defense area: their goalkeeper
    const Frame f(scene);
    CHECK_EQUAL(2u, f.threats.size());
    CHECK_EQUAL(3, f.threats[0]);
    CHECK_EQUAL(2, f.threats[1]);
}

TEST(Skills, ShootCutStandsOnTheShootersLineToOurGoal) {
    Scene scene;
    scene.ball(0.0, 0.0).theirs(1, 0.1, 0.0).theirs(2, -2.0, 1.5).ours(5, -3.0, -1.0);
    const Frame f(scene);
    const Intent in = f.run(SkillId::ShootCut, with(SkillId::ShootCut, param::kThreatRank, 1), 5);
    CHECK(in.mark.has_value());
    CHECK(in.mark->kind == MarkDebug::Kind::ShootCut);
    const Eigen::Vector2d g = f.situation.field.our_goal();
    const Eigen::Vector2d sh(-2.0, 1.5);
    // On the segment G-S (eq. (1) then the clamp), between them.
    DOUBLES_EQUAL(0.0, distance_to_segment(in.target_m, g, sh), 1e-6);
    CHECK((in.target_m - g).norm() < (sh - g).norm());
}

TEST(Skills, PassCutStandsOnTheLineFromTheBallToTheReceiver) {
    Scene scene;
    scene.ball(1.0, 0.0).theirs(1, 1.1, 0.0).theirs(2, -1.0, 2.0).ours(5, 0.0, -1.0);
    const Frame f(scene);
    const Intent in = f.run(SkillId::PassCut, params(SkillId::PassCut), 5);
    CHECK(in.mark.has_value());
    DOUBLES_EQUAL(0.0, distance_to_segment(in.target_m, {1.0, 0.0}, {-1.0, 2.0}), 1e-6);
}

TEST(Skills, DefendersGuardTheFrontOfOurDefenseAreaOnTheBallsLine) {
    Scene scene;
    scene.ball(-1.0, 0.0).ours(5, 0.0, 0.0).ours(6, 0.0, 1.0);
    const Frame f(scene);
    const Intent a = f.run(SkillId::Defender, with(SkillId::Defender, param::kSlot, 1), 5);
    const Intent b = f.run(SkillId::Defender, with(SkillId::Defender, param::kSlot, 2), 6);
    DOUBLES_EQUAL(-4.5 + 1.0 + kRobotRadius_m + 0.08, a.target_m.x(), 1e-9);
    DOUBLES_EQUAL(0.0, a.target_m.y(), 1e-9);
    CHECK(std::abs(b.target_m.y()) >= 2.0 * kRobotRadius_m);  // beside, not on top of, slot 1
    CHECK_FALSE(f.situation.field.in_our_defense(b.target_m, kRobotRadius_m));
}

TEST(Skills, TheWallStandsBetweenBallAndGoalAtTheAllowedDistance) {
    Scene scene;
    scene.phase(Phase::FreeKick, false).ball(-2.0, 1.0).ours(5, 0.0, 0.0);
    const Frame f(scene);
    const Intent in = f.run(SkillId::Wall, params(SkillId::Wall), 5);
    DOUBLES_EQUAL(0.72, (in.target_m - Eigen::Vector2d(-2.0, 1.0)).norm(), 1e-9);
    DOUBLES_EQUAL(0.0, distance_to_segment(in.target_m, {-2.0, 1.0}, f.situation.field.our_goal()), 1e-9);
}

TEST(Skills, TheAttackerShootsAtAnOpenGoalFromBehindTheBall) {
    Scene scene;
    scene.ball(2.0, 0.0).ours(7, 1.6, 0.0, 0.0);  // behind the ball, facing the goal, 0.4 m away
    const Frame f(scene);
    const Intent in = f.run(SkillId::Attacker, params(SkillId::Attacker), 7);
    CHECK(in.wants_ball);
    CHECK(in.kick.kind == rd::codec::KickKind::Straight);
    DOUBLES_EQUAL(6.0, in.kick.speed_mps, 1e-6);
    CHECK(in.kick.trigger == rd::codec::KickTrigger::WhenBallSensed);
    DOUBLES_EQUAL(0.0, in.heading_rad, 1e-9);  // the goal centre is straight ahead
    CHECK(in.target_m.x() < 2.0);              // to the kick spot behind the ball first
}

TEST(Skills, TheAttackerWalksAroundABallItIsInFrontOf) {
    Scene scene;
    scene.ball(2.0, 0.0).ours(7, 2.5, 0.05, M_PI);  // between ball and goal, a little to the left
    const Intent in = Frame(scene).run(SkillId::Attacker, params(SkillId::Attacker), 7);
    // A step round the ball on a circle clear of it, on the shorter (left) side, on toward
    // the staging point behind it.
    const Eigen::Vector2d rel = in.target_m - Eigen::Vector2d(2.0, 0.0);
    CHECK(rel.norm() > kRobotRadius_m + kBallRadius_m + 0.1);
    CHECK(rel.norm() < 0.4);
    CHECK(in.target_m.y() > 0.1);
    CHECK(angle_of(rel) > std::atan2(0.05, 0.5) + 0.3);
    CHECK(in.ball_clearance_m > kRobotRadius_m);
    CHECK(in.kick.kind == rd::codec::KickKind::None);
}

TEST(Skills, ByATouchLineTheAttackerWalksRoundTheBallOnTheFieldSide) {
    Scene scene;
    // The ball 0.1 m from the touch line (y = -3), the robot in front of it just on the
    // line's side: the shorter way round passes outside the field.
    scene.ball(2.0, -2.9).ours(7, 2.5, -2.95, M_PI);
    const Intent in = Frame(scene).run(SkillId::Attacker, params(SkillId::Attacker), 7);
    CHECK(in.target_m.y() > -2.9 + 0.1);
    CHECK(in.target_m.x() > 2.0);
    CHECK((in.target_m - Eigen::Vector2d(2.0, -2.9)).norm() < 0.4);
}

TEST(Skills, TheAttackerPassesWhenTheGoalIsBlocked) {
    Scene scene;
    // The attacker behind the ball as seen from the receiver at (1, 2).
    scene.ball(2.0, 0.0)
        .ours(7, 2.0 + 0.2 / std::sqrt(5.0), -0.4 / std::sqrt(5.0), std::atan2(2.0, -1.0))
        .ours(8, 1.0, 2.0);
    for (int i = 0; i < 5; ++i) scene.theirs(static_cast<std::uint8_t>(i), 2.4, -0.4 + 0.2 * i);  // a wall
    Frame f(scene);
    f.team = {{7, SkillId::Attacker, {2.1, -0.2}}, {8, SkillId::Receiver, {1.0, 2.0}}};
    // Not over the wall: chipping is off.
    const Intent in = f.run(SkillId::Attacker, with(SkillId::Attacker, param::kAttackerChipWhenBlocked, 0.0), 7);
    CHECK(in.kick.kind == rd::codec::KickKind::Straight);
    // Toward the receiver, paced to arrive at 2.5 m/s: v0 = sqrt(2.5^2 + 2 * 0.4 * d).
    const double d = (Eigen::Vector2d(1.0, 2.0) - Eigen::Vector2d(2.0, 0.0)).norm();
    DOUBLES_EQUAL(std::sqrt(2.5 * 2.5 + 0.8 * d), in.kick.speed_mps, 1e-5);
    DOUBLES_EQUAL(std::atan2(2.0, -1.0), in.heading_rad, 1e-9);
}

TEST(Skills, TheAttackerChipsOverAWallAtTheBallWhenTheGoalBehindItIsOpen) {
    Scene scene;
    scene.ball(2.0, 0.0).ours(7, 1.6, 0.0, 0.0).ours(8, 1.0, 2.0);
    for (int i = 0; i < 5; ++i) scene.theirs(static_cast<std::uint8_t>(i), 2.4, -0.4 + 0.2 * i);  // a wall
    Frame f(scene);
    f.team = {{7, SkillId::Attacker, {1.6, 0.0}}, {8, SkillId::Receiver, {1.0, 2.0}}};
    const Intent chip = f.run(SkillId::Attacker, params(SkillId::Attacker), 7);
    CHECK(chip.kick.kind == rd::codec::KickKind::Chip);
    DOUBLES_EQUAL(kRobot.max_chip_speed_mps, chip.kick.speed_mps, 1e-6);  // as far as it flies
    DOUBLES_EQUAL(0.0, chip.heading_rad, 0.05);                           // at the goal
    // A goalkeeper's wall on the goal line as well: no chip shot, the pass.
    for (int i = 0; i < 6; ++i) scene.theirs(static_cast<std::uint8_t>(10 + i), 4.3, -0.5 + 0.2 * i);
    Frame g(scene);
    g.team = f.team;
    const Intent pass = g.run(SkillId::Attacker, params(SkillId::Attacker), 7);
    CHECK(pass.kick.kind != rd::codec::KickKind::Chip);
    DOUBLES_EQUAL(std::atan2(2.0, -1.0), pass.heading_rad, 1e-9);  // turning to the receiver
}

TEST(Skills, InOurHalfNoPassGoesBackTowardOurGoal) {
    Scene scene;
    // A wall before the ball; the only free teammate stands behind it, nearer our goal.
    scene.ball(-2.0, 0.0).ours(7, -2.4, 0.0, 0.0).ours(8, -3.3, 1.5);
    for (int i = 0; i < 5; ++i) scene.theirs(static_cast<std::uint8_t>(i), -1.6, -0.4 + 0.2 * i);
    Frame f(scene);
    f.team = {{7, SkillId::Attacker, {-2.4, 0.0}}, {8, SkillId::Receiver, {-3.3, 1.5}}};
    const Intent in = f.run(SkillId::Attacker, params(SkillId::Attacker), 7);
    CHECK(in.kick.kind == rd::codec::KickKind::Chip);  // forward, over the wall
    CHECK(std::abs(in.heading_rad) < M_PI / 2.0);
}

TEST(Skills, ARollingBallIsInterceptedByThePaperMethodsPlan) {
    Scene scene;
    scene.ball(0.0, 1.0, 0.0, -2.0).ours(7, 1.0, 0.0);
    const Intent in = Frame(scene).run(SkillId::Attacker, params(SkillId::Attacker), 7);
    CHECK(in.intercept.has_value());
    CHECK(in.velocity_mps.has_value());
    CHECK(in.intercept->t_s > 0.0);
    CHECK(in.kick.trigger == rd::codec::KickTrigger::WhenBallSensed);
}

// A chip pass over a robot of theirs to our receiver: the receiver goes to where the ball
// comes down (a robot's depth beyond it), not to a meet on the floor line under the flight;
// on the floor, the same ball is met by the rolling intercept.
TEST(Skills, AChipPassIsMetWhereItLandsNotUnderItsFlight) {
    Scene scene;
    scene.ball(-1.0, 0.0, 4.0, 0.0).flying(0.6, 1.0, 0.0, 0.5).ours(8, 1.6, 0.3).theirs(3, 0.0, 0.0);
    Frame f(scene);
    f.team = {{8, SkillId::Receiver, {1.6, 0.3}}};
    const Intent in = f.run(SkillId::Receiver, with(SkillId::Receiver, param::kReceiverSlot, 1), 8);
    CHECK(in.wants_ball);
    DOUBLES_EQUAL(1.0 + 0.09 + 0.0215 + 0.03, in.target_m.x(), 1e-9);
    DOUBLES_EQUAL(0.0, in.target_m.y(), 1e-9);
    CHECK_FALSE(in.velocity_mps.has_value());  // the planner's way there, not an intercept command
    CHECK(in.intercept.has_value());
    DOUBLES_EQUAL(0.5, in.intercept->t_s, 1e-12);
    CHECK(in.kick.trigger == rd::codec::KickTrigger::WhenBallSensed);
    Scene floor;
    floor.ball(-1.0, 0.0, 4.0, 0.0).ours(8, 1.6, 0.3).theirs(3, 0.0, 0.0);
    Frame g(floor);
    g.team = f.team;
    const Intent rolling = g.run(SkillId::Receiver, with(SkillId::Receiver, param::kReceiverSlot, 1), 8);
    CHECK(rolling.velocity_mps.has_value());
    CHECK((rolling.target_m - in.target_m).norm() > 0.05);
}

TEST(Skills, ReceiversTakeDistinctOpenSpotsAndFaceTheBall) {
    Scene scene;
    scene.ball(0.0, 0.0).ours(1, 1.0, 1.0).ours(2, 1.0, -1.0).theirs(3, 2.0, 0.0);
    Frame f(scene);
    f.team = {{1, SkillId::Receiver, {1, 1}}, {2, SkillId::Receiver, {1, -1}}};
    const Intent a = f.run(SkillId::Receiver, with(SkillId::Receiver, param::kReceiverSlot, 1), 1);
    const Intent b = f.run(SkillId::Receiver, with(SkillId::Receiver, param::kReceiverSlot, 2), 2);
    CHECK((a.target_m - b.target_m).norm() >= 1.0);
    CHECK((a.target_m - f.situation.ball_m).norm() >= 1.0);
    DOUBLES_EQUAL(std::atan2(-a.target_m.y(), -a.target_m.x()), a.heading_rad, 1e-9);
}

TEST(Skills, TheKickoffKickerWaitsBehindTheBallUntilTheStartThenKicks) {
    Scene scene;
    scene.phase(Phase::PrepareKickoff, true).ball(0.0, 0.0).ours(4, -0.5, 0.0);
    Intent in = Frame(scene).run(SkillId::KickoffKicker, params(SkillId::KickoffKicker), 4);
    CHECK(in.kick.kind == rd::codec::KickKind::None);
    CHECK(in.target_m.x() < 0.0);
    DOUBLES_EQUAL(0.25, in.target_m.norm(), 1e-9);
    scene.phase(Phase::Kickoff, true);
    in = Frame(scene).run(SkillId::KickoffKicker, params(SkillId::KickoffKicker), 4);
    CHECK(in.wants_ball);
}

TEST(Skills, AnIndirectFreeKickIsNeverAShotAtGoal) {
    Scene scene;
    scene.phase(Phase::FreeKick, true, true).ball(2.5, 0.0).ours(4, 2.2, 0.0).ours(5, 1.0, -2.0);
    Frame f(scene);
    f.team = {{4, SkillId::FreeKickTaker, {2.2, 0}}, {5, SkillId::Support, {1.0, -2.0}}};
    const Intent in =
        f.run(SkillId::FreeKickTaker, with(SkillId::FreeKickTaker, param::kSetPlayKick, 1 /* shoot */), 4);
    // Aimed at the teammate, not the goal.
    DOUBLES_EQUAL(std::atan2(-2.0, -1.5), in.heading_rad, 1e-9);
}

TEST(Skills, ThePenaltyKickerAimsAtTheCornerAwayFromTheirGoalkeeper) {
    Scene scene;
    scene.phase(Phase::Penalty, true).ball(2.5, 0.0).ours(4, 2.3, 0.0).theirs(0, 4.4, 0.2);
    const Intent in = Frame(scene).run(SkillId::PenaltyKicker, params(SkillId::PenaltyKicker), 4);
    CHECK(std::sin(in.heading_rad) < 0.0);  // toward -y, away from their keeper at +0.2
}

TEST(Skills, ThePlacerCarriesTheBallToTheTargetAndLetsGo) {
    Scene scene;
    // The ball on its dribbler (front at 0.08 m): walk so the ball, not the robot, ends on the target.
    scene.phase(Phase::BallPlacement, true).ball(0.0, 0.0).designated(1.0, 0.0).ours(4, -0.1015, 0.0, 0.0);
    Intent in = Frame(scene).run(SkillId::Placer, params(SkillId::Placer), 4);
    CHECK(in.dribbler_radps > 0.0f);
    CHECK(in.kick.kind == rd::codec::KickKind::None);
    DOUBLES_EQUAL(1.0 - (0.08 + kBallRadius_m), in.target_m.x(), 1e-9);
    DOUBLES_EQUAL(0.8, in.speed_limit_mps, 1e-9);
    // On the target and still: it lets go and backs away.
    scene.ball(1.0, 0.03).ours(4, 0.9, 0.03, 0.0);
    in = Frame(scene).run(SkillId::Placer, params(SkillId::Placer), 4);
    CHECK((in.target_m - Eigen::Vector2d(1.0, 0.03)).norm() > 0.25);
    CHECK_EQUAL(0.0f, in.dribbler_radps);
    // On the target but still rolling: it keeps hold.
    scene.ball(1.0, 0.03, 0.3, 0.0).ours(4, 0.9, 0.03, 0.0, 0.3, 0.0);
    in = Frame(scene).run(SkillId::Placer, params(SkillId::Placer), 4);
    CHECK(in.dribbler_radps > 0.0f);
}
