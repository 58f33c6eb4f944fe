// Every rd bench command round trip against a simulated robot (the real firmware on the
// physical model behind simulated modems): what the bench reports is what the robot did.
#include <cmath>
#include <cstdio>

#include "rd/codec/param_specs.hpp"
#include "sim_rig.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using rd::bench::Bench;
using rd::bench::BenchConfig;
using rd::bench::Exit;
using rd::codec::KickKind;
namespace t = rd::test;

TEST_GROUP(BenchOnSim) {
    std::unique_ptr<t::SimRig> rig;
    std::unique_ptr<Bench> bench;
    BenchConfig config;

    void setup() override { make(3, true); }
    void make(int robot, bool yes) {
        rig = std::make_unique<t::SimRig>(t::desk({3}));
        config.robot = static_cast<std::uint8_t>(robot);
        config.yes = yes;
        config.for_s = 1.0;
        bench = std::make_unique<Bench>(*rig->station, rig->out, config, rig->stop);
    }
    const rd::fw::Robot& firmware() { return rig->robot(3).firmware(); }
};

TEST(BenchOnSim, StatusShowsTheRobotsTelemetry) {
    LONGS_EQUAL(static_cast<int>(Exit::Ok), static_cast<int>(bench->status()));
    CHECK(rig->out.lives.size() >= 8);  // 10 Hz for a second
    STRCMP_CONTAINS("robot 3 (modem 004): battery 15.", rig->out.lives.back().c_str());
    STRCMP_CONTAINS("faults none", rig->out.lives.back().c_str());
}

TEST(BenchOnSim, AKickReportsTheVoltageBeforeAndAfterAndTheRecharge) {
    LONGS_EQUAL(static_cast<int>(Exit::Ok), static_cast<int>(bench->kick(KickKind::Straight, 3.0f)));
    LONGS_EQUAL(1, firmware().kicker().status().bench_kicks);
    // The model's own record of the pulse: the bench's voltages are the telemetry's (1 V steps).
    const auto kicks = rig->robot(3).kicks();
    CHECK(!kicks.empty());
    const auto& k = kicks.back();
    CHECK(rig->out.said("charged:"));
    CHECK(rig->out.said("recharged to"));
    float before = 0.0f;
    float after = 0.0f;
    bool found = false;
    for (const auto& l : rig->out.lines)
        found = found || std::sscanf(l.c_str(), "robot 3: fired: capacitor %f V -> %f V", &before, &after) == 2;
    CHECK(found);
    DOUBLES_EQUAL(k.before_V, before, 1.5);
    DOUBLES_EQUAL(k.after_V, after, 1.5);
    CHECK(before - after > 10.0f);
}

TEST(BenchOnSim, SolenoidsNeedYes) {
    make(3, false);
    LONGS_EQUAL(static_cast<int>(Exit::Usage), static_cast<int>(bench->kick(KickKind::Chip, 2.0f)));
    LONGS_EQUAL(static_cast<int>(Exit::Usage), static_cast<int>(bench->discharge()));
    CHECK(rig->out.said("add --yes"));
    LONGS_EQUAL(0, rig->station->radio_stats().sent);  // nothing went out
}

TEST(BenchOnSim, AChipFiresTheChipSolenoid) {
    LONGS_EQUAL(static_cast<int>(Exit::Ok), static_cast<int>(bench->kick(KickKind::Chip, 2.0f)));
    CHECK(rig->robot(3).kicks().back().solenoid == rd::hal::Solenoid::Chip);
}

TEST(BenchOnSim, ChargeToAVoltageThenDischarge) {
    LONGS_EQUAL(static_cast<int>(Exit::Ok), static_cast<int>(bench->charge(160.0f, 0.0)));
    CHECK(rig->robot(3).kicker().capacitor_V() >= 158.0f);
    CHECK(rig->out.said("charging from 0 V to 160 V"));
    LONGS_EQUAL(static_cast<int>(Exit::Ok), static_cast<int>(bench->discharge()));
    CHECK(rig->robot(3).kicker().capacitor_V() < 31.0f);
    CHECK(rig->out.said("discharged from"));
    LONGS_EQUAL(static_cast<int>(Exit::Usage), static_cast<int>(bench->charge(210.0f, 0.0)));
}

TEST(BenchOnSim, TheDribblerReachesItsSpeed) {
    LONGS_EQUAL(static_cast<int>(Exit::Ok), static_cast<int>(bench->dribble(400.0f, 1.0)));
    CHECK(rig->out.said("400 rad/s held"));
    DOUBLES_EQUAL(0.0, rig->robot(3).dribbler().roller_speed_radps, 5.0);  // stopped after the second
}

TEST(BenchOnSim, AJammedWheelIsReported) {
    auto options = t::desk({3});
    options.faults.push_back({rd::simboard::FaultKind::MotorStalled, 2.0f, false, std::nullopt});
    rig = std::make_unique<t::SimRig>(options);
    bench = std::make_unique<Bench>(*rig->station, rig->out, config, rig->stop);
    LONGS_EQUAL(static_cast<int>(Exit::NotDone), static_cast<int>(bench->wheels(20.0f, 1.0)));
    CHECK(rig->out.said("wheel 1: asked +20.0 rad/s"));
    CHECK(rig->out.said("wheel 2: asked +20.0 rad/s, +0.0 rad/s held (0%), never reached 90%"));
    CHECK(rig->out.said("a wheel did not follow"));
    CHECK_FALSE(rig->out.said("after -"));  // no time for a speed never reached
}

TEST(BenchOnSim, EachWheelFollows) {
    LONGS_EQUAL(static_cast<int>(Exit::Ok), static_cast<int>(bench->wheels(20.0f, 1.0)));
    for (int w = 0; w < 4; ++w) CHECK(rig->out.said("wheel " + std::to_string(w) + ": asked +20.0 rad/s"));
    LONGS_EQUAL(4, firmware().link().status().counters.bench_wheels);
}

// The last rd bench stopped a moment ago, its command sequence ahead of ours: the robot
// takes our commands only once its have timed out, and a wheel test begun before that
// would be braked by the failsafe mid-way.
TEST(BenchOnSim, AWheelTestRightAfterAnotherHostWaitsForTheRobotToTakeOurCommands) {
    for (int i = 0; i < 1000; ++i) (void)rig->station->next_sequence();
    // A failsafe timeout longer than the bench's start-up, so the race is certain.
    LONGS_EQUAL(static_cast<int>(Exit::Ok), static_cast<int>(bench->param_set("link.failsafe_timeout", "600")));
    LONGS_EQUAL(static_cast<int>(Exit::Ok), static_cast<int>(bench->dribble(100.0f, 0.5)));
    auto station =
        std::make_unique<rd::radio::Station>(*rig->radio, std::uint8_t{0}, [this] { return rig->port->now_ns(); });
    CHECK_FALSE(station->takes_our_commands(3));
    Bench next(*station, rig->out, config, rig->stop);
    rig->out.lines.clear();
    LONGS_EQUAL(static_cast<int>(Exit::Ok), static_cast<int>(next.wheels(20.0f, 1.0)));
    CHECK(station->takes_our_commands(3));
    for (int w = 0; w < 4; ++w) CHECK(rig->out.said("wheel " + std::to_string(w) + ": asked +20.0 rad/s"));
}

TEST(BenchOnSim, IrSeesABallInTheMouth) {
    rig->robot(3).place_ball(rd::simboard::ball_in_mouth());
    LONGS_EQUAL(static_cast<int>(Exit::Ok), static_cast<int>(bench->ir()));
    STRCMP_CONTAINS("ball DETECTED", rig->out.lives.back().c_str());
    STRCMP_CONTAINS("BLOCKED", rig->out.lives.back().c_str());
}

TEST(BenchOnSim, ParametersListGetSet) {
    LONGS_EQUAL(static_cast<int>(Exit::Ok), static_cast<int>(bench->param_get("kicker.target")));
    CHECK(rig->out.said("kicker.target = 200 V"));
    LONGS_EQUAL(static_cast<int>(Exit::Ok), static_cast<int>(bench->param_set("0x0200", "175")));
    CHECK(rig->out.said("kicker.target = 175 V (was 200 V), stored"));
    DOUBLES_EQUAL(175.0, firmware().config().kicker.target_V, 0.0);
    LONGS_EQUAL(static_cast<int>(Exit::Usage), static_cast<int>(bench->param_set("kicker.target", "250")));
    LONGS_EQUAL(static_cast<int>(Exit::Usage), static_cast<int>(bench->param_set("uptime", "1")));
    LONGS_EQUAL(static_cast<int>(Exit::Usage), static_cast<int>(bench->param_get("no.such")));
    rig->out.lines.clear();
    LONGS_EQUAL(static_cast<int>(Exit::Ok), static_cast<int>(bench->param_list()));
    LONGS_EQUAL(rd::codec::kParamSpecCount + 1, rig->out.lines.size());
    CHECK(rig->out.said("firmware.version"));
}

TEST(BenchOnSim, ARobotThatIsNotThereIsExplained) {
    make(7, true);
    LONGS_EQUAL(static_cast<int>(Exit::NoRobot), static_cast<int>(bench->status()));
    CHECK(rig->out.said("robot 7 does not answer"));
    CHECK(rig->out.said("heard robots 3 of team 0"));
}
