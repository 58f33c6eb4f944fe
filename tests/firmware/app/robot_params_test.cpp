// Parameter reads and writes on the whole robot: table checks, module checks, what
// a write changes in the running modules, and the persisted-change counter.
#include <CppUTest/TestHarness.h>

#include <limits>
#include <vector>

#include "params/param_block.hpp"
#include "rd/codec/robot_faults.hpp"
#include "support/robot_rig.hpp"

using rd::codec::ParamStatus;
using rd::fw::RobotConfig;
namespace t = rd::fw::test;

namespace {

std::vector<std::uint8_t> block_of(const RobotConfig& c) {
    std::vector<std::uint8_t> b(rd::fw::kMaxParamBlockBytes);
    b.resize(rd::fw::encode_param_block(c, b));
    return b;
}

}  // namespace

TEST_GROUP(RobotParams) {
    t::RobotRig rig;
    RobotConfig config{};

    void setup() override {
        config.link.team_id = 2;
        config.link.robot_id = 1;
        CHECK(rig.robot.configure(config, rig.clock.now_us()));
    }
    void expect_refused(std::uint16_t id, float value, ParamStatus status) {
        const auto before = block_of(rig.robot.config());
        const auto changes = rig.robot.persisted_changes();
        const auto a = rig.robot.write_param(id, value);
        LONGS_EQUAL(static_cast<int>(status), static_cast<int>(a.status));
        CHECK(block_of(rig.robot.config()) == before);
        LONGS_EQUAL(changes, rig.robot.persisted_changes());
    }
};

TEST(RobotParams, AWriteChangesTheConfigAndTheRunningModule) {
    const auto a = rig.robot.write_param(0x0200, 180.0f);
    CHECK(a.status == ParamStatus::Ok);
    DOUBLES_EQUAL(180.0, a.value, 0.0);
    DOUBLES_EQUAL(180.0, rig.robot.config().kicker.target_V, 0.0);
    DOUBLES_EQUAL(180.0, rig.robot.kicker().status().target_V, 0.0);
    const auto r = rig.robot.read_param(0x0200);
    CHECK(r.status == ParamStatus::Ok);
    DOUBLES_EQUAL(180.0, r.value, 0.0);
}

TEST(RobotParams, OutOfRangeNotFiniteReadOnlyAndUnknownAreRefusedWithoutChange) {
    expect_refused(0x0200, 200.5f, ParamStatus::OutOfRange);
    expect_refused(0x0200, 100.0f, ParamStatus::OutOfRange);
    expect_refused(0x0200, std::numeric_limits<float>::quiet_NaN(), ParamStatus::OutOfRange);
    expect_refused(0x0211, std::numeric_limits<float>::infinity(), ParamStatus::OutOfRange);
    expect_refused(0x0101, 16.0f, ParamStatus::OutOfRange);
    expect_refused(0x0101, 3.5f, ParamStatus::OutOfRange);
    expect_refused(0x0001, 3.0f, ParamStatus::ReadOnly);
    expect_refused(0x0003, 0.0f, ParamStatus::ReadOnly);
    expect_refused(0x7777, 1.0f, ParamStatus::UnknownParameter);
    DOUBLES_EQUAL(200.0, rig.robot.kicker().status().target_V, 0.0);
    const auto ro = rig.robot.write_param(0x0001, 3.0f);
    DOUBLES_EQUAL(2.0, ro.value, 0.0);  // a refusal answers with the value in effect (table version 2)
    const auto unknown = rig.robot.read_param(0x7777);
    CHECK(unknown.status == ParamStatus::UnknownParameter);
    DOUBLES_EQUAL(0.0, unknown.value, 0.0);
}

TEST(RobotParams, AModuleRefusalKeepsTheOldValue) {
    // c2 = -0.5 is inside the table's range, but with c1 = 0.35 and 11.2 m/s the pulse
    // would shorten as the speed rises: the kicker refuses the calibration.
    expect_refused(0x0212, -0.5f, ParamStatus::OutOfRange);
    DOUBLES_EQUAL(0.02, rig.robot.config().kicker.straight.c2_ms_per_mps2, 1e-7);
    DOUBLES_EQUAL(0.02, rig.robot.read_param(0x0212).value, 1e-7);
    // With a lower maximum speed first, the same c2 is monotonic and accepted.
    CHECK(rig.robot.write_param(0x0213, 0.5f).status == ParamStatus::Ok);
    CHECK(rig.robot.write_param(0x0212, -0.3f).status == ParamStatus::Ok);  // 0.35 - 2·0.3·0.5 >= 0
}

TEST(RobotParams, PersistedChangesAreCountedForTheStore) {
    CHECK_FALSE(rig.robot.params_dirty());
    CHECK(rig.robot.write_param(0x0300, 5.0f).status == ParamStatus::Ok);
    CHECK(rig.robot.write_param(0x0211, 0.4f).status == ParamStatus::Ok);
    LONGS_EQUAL(2, rig.robot.persisted_changes());
    CHECK(rig.robot.params_dirty());
    (void)rig.robot.write_param(0x0211, 0.4f);  // the same value: nothing to store
    LONGS_EQUAL(2, rig.robot.persisted_changes());
    for (int i = 0; i < 400 && rig.robot.params_dirty(); ++i) CHECK(rig.tick());  // the keeper stores them
    CHECK_FALSE(rig.robot.params_dirty());
    // What the store would write holds the new values.
    RobotConfig loaded{};
    CHECK(rd::fw::decode_param_block(block_of(rig.robot.config()), loaded) == rd::fw::ParamLoad::Ok);
    DOUBLES_EQUAL(5.0, loaded.motion.max_linear_accel_mps2, 0.0);
    DOUBLES_EQUAL(0.4, loaded.kicker.straight.c1_ms_per_mps, 1e-7);
}

TEST(RobotParams, AKickerWriteNeverClearsALatchedFault) {
    rig.analog.set(rd::hal::AnalogChannel::Capacitor_V, 215.0f);  // over-voltage
    for (int i = 0; i < 3; ++i) CHECK(rig.tick());
    CHECK(rig.robot.kicker().status().state == rd::fw::KickerState::Fault);
    CHECK(rig.robot.write_param(0x0201, 300.0f).status == ParamStatus::Ok);
    CHECK(rig.robot.write_param(0x0200, 150.0f).status == ParamStatus::Ok);
    CHECK(rig.tick());
    CHECK(rig.robot.kicker().status().state == rd::fw::KickerState::Fault);
    CHECK(rig.robot.kicker().status().faults & rd::codec::fault_bit(rd::codec::RobotFault::OverVoltage));
    CHECK_FALSE(rig.booster.enabled_);
}

TEST(RobotParams, TelemetryPeriodTakesEffectAtOnce) {
    CHECK(rig.robot.write_param(0x0103, 50.0f).status == ParamStatus::Ok);
    for (int i = 0; i < 1000; ++i) {
        rig.modem_ack();
        CHECK(rig.tick());  // and the watchdog keeps being fed
    }
    LONGS_EQUAL(20, rig.robot.link().status().counters.telemetry_sent);
}

TEST(RobotParams, ReadOnlyValuesAreLive) {
    for (int i = 0; i < 1500; ++i) CHECK(rig.tick());
    DOUBLES_EQUAL(1.5, rig.robot.read_param(0x0003).value, 1e-6);  // uptime, s
    rd::codec::RobotCommand c{};
    c.robot_id = 1;
    rig.send(c, 2);
    CHECK(rig.tick());
    DOUBLES_EQUAL(1.0, rig.robot.read_param(0x0004).value, 0.0);  // frames accepted
}

TEST(RobotParams, MotionLimitsApplyToTheRunningController) {
    CHECK(rig.robot.write_param(0x0304, 1.0f).status == ParamStatus::Ok);  // max speed 1 m/s
    rd::codec::RobotCommand c{};
    c.robot_id = 1;
    c.vx_mps = 3.0f;
    rig.send(c, 2);
    for (int i = 0; i < 5; ++i) CHECK(rig.tick());
    DOUBLES_EQUAL(1.0, rig.robot.motion().status().target.vx_mps, 0.0);
}
