#include "rd/soccer/engine.hpp"

#include <array>
#include <cmath>
#include <random>

#include "kinematic_world.hpp"
#include "rd/codec/command_frame.hpp"
#include "shipped_playbook.hpp"

#include <CppUTest/TestHarness.h>

using namespace rd::soccer;
using rd::referee::Phase;
using rd::soccer::test::KinematicWorld;
using rd::soccer::test::Scene;

namespace {

const Playbook& shipped_book() { return rd::soccer::test::shipped_playbook(); }

// Six a side, Division B: our goalkeeper 0 in goal, robots scattered with a seeded rng.
Scene six_a_side(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> x(-4.0, 4.0), y(-2.8, 2.8), th(-M_PI, M_PI);
    Scene scene;
    scene.keeper(0).ours(0, -4.2, 0.0);
    for (std::uint8_t id = 1; id < 6; ++id) scene.ours(id, x(rng), y(rng), th(rng));
    for (std::uint8_t id = 0; id < 6; ++id) scene.theirs(id, x(rng), y(rng), th(rng));
    return scene;
}

struct Violation {
    int frames = 0;
    std::string first;
};

// Runs the engine on the world for `seconds`; from `settle_s` on, every robot of ours must
// keep the rules of the moment (check()) and, in stop, its commanded speed limit.
Violation run(KinematicWorld& w, Engine& engine, double seconds, double settle_s, double tolerance_m = 0.03) {
    Violation v;
    const double end = w.t() + seconds;
    const double settled = w.t() + settle_s;
    while (w.t() < end) {
        const Decision d = engine.tick(w.snapshot());
        const Situation s = analyse(w.snapshot());
        if (w.t() >= settled) {
            for (const auto& r : w.snapshot().ours) {
                const RoleKind kind =
                    r.id == 0 ? RoleKind::Goalkeeper
                    : std::any_of(d.debug.robots.begin(), d.debug.robots.end(),
                                  [&](const auto& x) {
                                      return x.id == r.id &&
                                             (x.skill == "kickoff_kicker" || x.skill == "free_kick_taker" ||
                                              x.skill == "penalty_kicker" || x.skill == "placer");
                                  })
                        ? RoleKind::KickTaker
                        : RoleKind::Other;
                const RobotRules rules = rules_for(s, kind, false, engine.config().rules);
                std::string broken = check(r.pos_m, rules, s, engine.config().rules, tolerance_m);
                if (broken.empty() && r.vel_mps.norm() > rules.speed_limit_mps + 0.05) broken = "too fast";
                if (!broken.empty()) {
                    if (v.frames++ == 0) {
                        v.first = "robot " + std::to_string(r.id) + " at t=" + std::to_string(w.t()) + ": " + broken;
                    }
                }
            }
        }
        w.step(d.commands);
    }
    return v;
}

void expect_legal(unsigned seed, Phase phase, std::optional<bool> ours, double bx, double by,
                  std::optional<Eigen::Vector2d> designated = std::nullopt) {
    Scene scene = six_a_side(seed);
    scene.phase(phase, ours).ball(bx, by);
    if (designated) scene.designated(designated->x(), designated->y());
    KinematicWorld w(scene);
    Engine engine(shipped_book(), {});
    const Violation v = run(w, engine, 6.0, 4.0);
    if (v.frames != 0) {
        FAIL(("phase " + std::string(rd::referee::name(phase)) + " seed " + std::to_string(seed) + ": " +
              std::to_string(v.frames) + " robot-frames broke a rule, first " + v.first)
                 .c_str());
    }
}

}  // namespace

TEST_GROUP(Engine){};

TEST(Engine, EveryShippedPlayLoads) {
    CHECK_EQUAL(0u, shipped_book().errors.size());
    CHECK(shipped_book().plays.size() >= 12);
}

TEST(Engine, HaltCommandsEveryRobotToStandStill) {
    Scene scene = six_a_side(1);
    scene.phase(Phase::Halt).ball(0.0, 0.0);
    Engine engine(shipped_book(), {});
    const Decision d = engine.tick(scene.get());
    CHECK_EQUAL(6u, d.commands.size());
    for (const auto& c : d.commands) {
        CHECK_EQUAL(0.0f, c.vx_mps);
        CHECK_EQUAL(0.0f, c.vy_mps);
        CHECK_EQUAL(0.0f, c.omega_radps);
        CHECK(c.kick.kind == rd::codec::KickKind::None);
        CHECK_EQUAL(0.0f, c.dribbler_radps);
    }
}

TEST(Engine, OneCommandPerRobotInIdOrderWithADebugRecord) {
    Scene scene = six_a_side(2);
    scene.ball(1.0, 0.5);
    Engine engine(shipped_book(), {});
    const Decision d = engine.tick(scene.get());
    CHECK_EQUAL(6u, d.commands.size());
    for (std::size_t i = 0; i < d.commands.size(); ++i) CHECK_EQUAL(i, d.commands[i].robot_id);
    STRCMP_EQUAL("attack", d.debug.play.c_str());
    CHECK_EQUAL(6u, d.debug.robots.size());
    STRCMP_EQUAL("goalkeeper", d.debug.robots[0].role.c_str());
    for (const auto& r : d.debug.robots) {
        CHECK_FALSE(r.role.empty());
        CHECK(r.target_m.has_value());
        CHECK_FALSE(r.route_m.empty());
    }
}

TEST(Engine, TheNumberOfRobotsWePlayWithIsKept) {
    Scene scene = six_a_side(3);
    scene.ball(1.0, 0.5);
    SoccerConfig config;
    config.max_robots = 4;
    Engine engine(shipped_book(), config);
    CHECK_EQUAL(4u, engine.tick(scene.get()).commands.size());
}

TEST(Engine, StopKeepsTheDistanceAndTheSpeedLimit) {
    for (unsigned seed = 10; seed < 14; ++seed) expect_legal(seed, Phase::Stop, std::nullopt, 0.5, -0.7);
    expect_legal(14, Phase::Stop, std::nullopt, -3.2, 1.2);  // near our defense area
    expect_legal(15, Phase::Stop, std::nullopt, 4.1, -2.8);  // in a corner
}

TEST(Engine, KickoffsKeepOurHalfAndTheCentreCircle) {
    for (unsigned seed = 20; seed < 23; ++seed) {
        expect_legal(seed, Phase::PrepareKickoff, false, 0.0, 0.0);
        expect_legal(seed, Phase::PrepareKickoff, true, 0.0, 0.0);
    }
}

TEST(Engine, TheirFreeKickKeepsTheDistanceAndOurDefenseAreaFree) {
    for (unsigned seed = 30; seed < 33; ++seed) expect_legal(seed, Phase::FreeKick, false, -2.0, 1.0);
    expect_legal(33, Phase::FreeKick, false, -3.2, -1.3);  // beside our defense area
    expect_legal(34, Phase::FreeKick, false, 3.0, 2.7);
}

TEST(Engine, PenaltiesPutEveryoneBehindTheLine) {
    for (unsigned seed = 40; seed < 43; ++seed) {
        expect_legal(seed, Phase::PreparePenalty, true, 2.5, 0.0);
        expect_legal(seed, Phase::PreparePenalty, false, -2.5, 0.0);
    }
}

TEST(Engine, BallPlacementKeepsUsOutOfTheCorridor) {
    for (unsigned seed = 50; seed < 53; ++seed) {
        expect_legal(seed, Phase::BallPlacement, false, -1.0, 1.0, Eigen::Vector2d(1.5, -1.0));
        expect_legal(seed, Phase::BallPlacement, true, -1.0, 1.0, Eigen::Vector2d(1.5, -1.0));
    }
}

TEST(Engine, RunningPlayKeepsTheDefenseAreasAndTheField) {
    for (unsigned seed = 60; seed < 64; ++seed) expect_legal(seed, Phase::Running, std::nullopt, -1.0, 0.3);
}

TEST(Engine, WeScoreOnAnEmptyField) {
    Scene scene;
    scene.keeper(0).ours(0, -4.2, 0.0).ours(1, -1.0, 1.0, 0.3).ours(2, -2.0, -1.0).ball(0.5, -0.5);
    KinematicWorld w(scene);
    Engine engine(shipped_book(), {});
    bool scored = false;
    for (int frame = 0; frame < 60 * 12 && !scored; ++frame) {
        w.step(engine.tick(w.snapshot()).commands);
        const auto& b = w.snapshot().ball->pos_m;
        scored = b.x() > 4.5 && std::abs(b.y()) < 0.5;
    }
    CHECK_TEXT(scored, "no goal in 12 s against nobody");
    CHECK(w.kicks >= 1);
}

TEST(Engine, OurKickoffIsTakenAndTheKickerDoesNotTouchTheBallAgain) {
    Scene scene = six_a_side(70);
    scene.phase(Phase::PrepareKickoff, true).ball(0.0, 0.0);
    KinematicWorld w(scene);
    Engine engine(shipped_book(), {});
    for (int i = 0; i < 60 * 3; ++i) w.step(engine.tick(w.snapshot()).commands);
    CHECK_EQUAL(0, w.kicks);  // nothing before NORMAL_START
    w.scene().phase(Phase::Kickoff, true);
    std::uint8_t kicker = 255;
    bool other_touched = false;
    bool double_touch = false;
    for (int i = 0; i < 60 * 4; ++i) {
        w.step(engine.tick(w.snapshot()).commands);
        const auto& s = w.snapshot();
        if (s.referee.game.phase == Phase::Kickoff && s.ball->pos_m.norm() > rd::referee::kBallMovedDistance_m) {
            w.scene().phase(Phase::Running);  // what the game state does once the ball moved
            kicker = w.last_kicker;
        }
        if (kicker == 255) continue;
        for (const auto& r : s.ours) {
            const bool touching = (r.pos_m - s.ball->pos_m).norm() <= kRobotRadius_m + kBallRadius_m + 0.005;
            if (!touching) continue;
            if (r.id == kicker && !other_touched) double_touch = true;
            if (r.id != kicker) other_touched = true;
        }
    }
    CHECK_TEXT(kicker != 255, "the kickoff was never taken");
    CHECK_FALSE_TEXT(double_touch, "the kicker touched the ball again first");
}

TEST(Engine, TheSameSnapshotsGiveTheSameCommandBytes) {
    std::array<std::vector<std::uint8_t>, 2> bytes;
    for (auto& out : bytes) {
        Scene scene = six_a_side(80);
        scene.ball(-0.5, 0.5, 1.0, -0.3);
        KinematicWorld w(scene);
        Engine engine(shipped_book(), {});
        for (int i = 0; i < 300; ++i) {
            const Decision d = engine.tick(w.snapshot());
            rd::codec::CommandFrame frame;
            frame.robot_count = static_cast<std::uint8_t>(d.commands.size());
            std::copy(d.commands.begin(), d.commands.end(), frame.robots.begin());
            std::array<std::uint8_t, rd::codec::kMaxCommandFrameBytes> buf{};
            const auto r = rd::codec::encode_command(frame, buf);
            out.insert(out.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(r.size));
            w.step(d.commands);
        }
    }
    CHECK(bytes[0].size() > 300u * 40u);
    CHECK(bytes[0] == bytes[1]);
}

TEST(Engine, OurPlacerPutsTheBallOnTheDesignatedPosition) {
    for (unsigned seed = 90; seed < 93; ++seed) {
        Scene scene = six_a_side(seed);
        scene.phase(Phase::BallPlacement, true).ball(-1.0, 1.0).designated(1.5, -1.0);
        KinematicWorld w(scene);
        Engine engine(shipped_book(), {});
        double placed_at = -1.0;
        for (int i = 0; i < 60 * 15 && placed_at < 0.0; ++i) {
            w.step(engine.tick(w.snapshot()).commands);
            const auto& s = w.snapshot();
            const bool on_target = (s.ball->pos_m - Eigen::Vector2d(1.5, -1.0)).norm() < 0.15;
            const bool free = std::all_of(s.ours.begin(), s.ours.end(), [&](const auto& r) {
                return (r.pos_m - s.ball->pos_m).norm() > kRobotRadius_m + kBallRadius_m + 0.05;
            });
            if (on_target && free && s.ball->vel_mps.norm() < 0.05) placed_at = w.t();
        }
        CHECK_TEXT(placed_at > 0.0, ("seed " + std::to_string(seed) + ": not placed within 15 s").c_str());
    }
}

TEST(Engine, OurPenaltyIsShotAtTheirGoal) {
    Scene scene = six_a_side(95);
    scene.phase(Phase::PreparePenalty, true).ball(2.5, 0.0);
    KinematicWorld w(scene);
    Engine engine(shipped_book(), {});
    for (int i = 0; i < 60 * 4; ++i) w.step(engine.tick(w.snapshot()).commands);
    CHECK_EQUAL(0, w.kicks);
    w.scene().phase(Phase::Penalty, true);
    bool toward_goal = false;
    for (int i = 0; i < 60 * 4 && !toward_goal; ++i) {
        w.step(engine.tick(w.snapshot()).commands);
        const auto& b = *w.snapshot().ball;
        if (b.vel_mps.x() > 2.0) {
            const double t = (4.5 - b.pos_m.x()) / b.vel_mps.x();
            toward_goal = std::abs(b.pos_m.y() + b.vel_mps.y() * t) < 0.5;
        }
    }
    CHECK_TEXT(toward_goal, "no shot on goal within 4 s of the penalty start");
}

TEST(Engine, CommandsKeepWithinTheRobotsAbilities) {
    Scene scene;
    scene.keeper(0).ours(0, -4.2, 0.0).ours(1, -1.0, 1.0, 0.3).ours(2, -2.0, -1.0).ball(0.5, -0.5);
    KinematicWorld w(scene);
    SoccerConfig config;
    config.robot.max_kick_speed_mps = 2.5;
    config.robot.max_chip_speed_mps = 1.5;
    config.robot.max_dribbler_radps = 120.0;
    config.robot.limits.v_max_mps = 1.2;
    Engine engine(shipped_book(), config);
    int kicks = 0;
    float fastest_mps = 0.0f;
    for (int frame = 0; frame < 60 * 12; ++frame) {
        const Decision d = engine.tick(w.snapshot());
        for (const auto& c : d.commands) {
            if (c.kick.kind == rd::codec::KickKind::Straight) CHECK(c.kick.speed_mps <= 2.5f);
            if (c.kick.kind == rd::codec::KickKind::Chip) CHECK(c.kick.speed_mps <= 1.5f);
            if (c.kick.kind != rd::codec::KickKind::None) ++kicks;
            CHECK(c.dribbler_radps <= 120.0f);
            fastest_mps = std::max(fastest_mps, std::hypot(c.vx_mps, c.vy_mps));
        }
        w.step(d.commands);
    }
    CHECK_TEXT(kicks > 0, "the attack never asked for a kick");
    CHECK(fastest_mps <= 1.2f + 1e-4f);
    CHECK(fastest_mps > 0.9f);
}

namespace {

// Seconds from our free kick's start until it is taken (-1: not in 4 s), after a stop of
// 3 s in which the referee did or did not say that our free kick comes next.
double free_kick_taken_after(unsigned seed, bool announced) {
    Scene scene = six_a_side(seed);
    scene.phase(Phase::Stop).ball(1.0, -1.5);
    if (announced) {
        rd::referee::RefereeMessage next;
        next.next_command = rd::referee::Command::DirectFreeBlue;  // the scene's team is blue
        scene.edit().referee.last_message = next;
    }
    KinematicWorld w(scene);
    Engine engine(shipped_book(), {});
    const Violation stop = run(w, engine, 3.0, 2.0);
    CHECK_EQUAL_TEXT(0, stop.frames, stop.first.c_str());
    STRCMP_EQUAL(announced ? "our_free_kick_prepare" : "stop_formation", engine.tick(w.snapshot()).debug.play.c_str());
    CHECK_EQUAL(0, w.kicks);
    w.scene().phase(Phase::FreeKick, true);
    const double start = w.t();
    while (w.t() < start + 4.0) {
        w.step(engine.tick(w.snapshot()).commands);
        if (w.kicks > 0) return w.t() - start;
    }
    return -1.0;
}

}  // namespace

// Told in the stop that our free kick comes next, the taker waits behind the ball on its
// kick line (keeping the stop's distance) and takes the kick within 1.5 s of the start;
// not told, it walks there when the kick is allowed.
TEST(Engine, AnAnnouncedFreeKickIsPreparedInTheStop) {
    for (unsigned seed = 80; seed < 83; ++seed) {
        const double prepared = free_kick_taken_after(seed, true);
        const double unprepared = free_kick_taken_after(seed, false);
        CHECK(prepared > 0.0);
        CHECK(prepared <= 1.5);
        CHECK(unprepared < 0.0 || unprepared > prepared);  // -1: not taken within 4 s at all
    }
}
