#include "app/robot.hpp"

#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdio>

#include "rd/codec/robot_faults.hpp"
#include "support/robot_rig.hpp"

using rd::codec::fault_bit;
using rd::codec::RobotFault;
using rd::fw::RobotConfig;

TEST_GROUP(Robot) {
    rd::fw::test::RobotRig rig;
    RobotConfig config{};

    void setup() override {
        config.link.team_id = 2;
        config.link.robot_id = 1;
        CHECK(rig.robot.configure(config, rig.clock.now_us()));
    }
    rd::codec::RobotCommand drive(float vx) {
        rd::codec::RobotCommand c{};
        c.robot_id = 1;
        c.vx_mps = vx;
        c.dribbler_radps = 300.0f;
        c.charge_enable = true;
        return c;
    }
    bool wheels_commanded_zero() const {
        for (float w : rig.robot.motion().status().wheel_setpoint_radps)
            if (w != 0.0f) return false;
        return true;
    }
};

TEST(Robot, FailsafeStopsWheelsDribblerAndKickerAfterTheTimeout) {
    // 60 Hz commands at 2 m/s for 1.5 s, then silence.
    rig.analog.set(rd::hal::AnalogChannel::Capacitor_V, 200.0f);
    rd::hal::Micros last_command_us = 0;
    for (int ms = 0; ms < 1500; ++ms) {
        if (ms % 16 == 0) {
            rig.send(drive(2.0f), 2);
            last_command_us = rig.clock.now_us() + 1000;  // read on the next tick
        }
        CHECK(rig.tick());
    }
    CHECK(rig.robot.link().ok());
    DOUBLES_EQUAL(2.0, rig.robot.motion().status().setpoint.vx_mps, 1e-4);
    CHECK(rig.robot.kicker().status().state == rd::fw::KickerState::Ready);

    rd::hal::Micros lost_us = 0;
    rd::hal::Micros zero_us = 0;
    float last_vx = 2.0f;
    for (int ms = 0; ms < 1500 && zero_us == 0; ++ms) {
        CHECK(rig.tick());
        const auto now = rig.clock.now_us();
        const float vx = rig.robot.motion().status().setpoint.vx_mps;
        // Deceleration bounded by the brake limit (4 m/s²: 4 mm/s per tick).
        CHECK(last_vx - vx <= 0.004f + 1e-5f);
        last_vx = vx;
        if (lost_us == 0 && !rig.robot.link().ok()) {
            lost_us = now;
            DOUBLES_EQUAL(0.0, rig.robot.dribbler().status().target_radps, 0.0);
        }
        if (wheels_commanded_zero()) zero_us = now;
    }
    const auto to_lost_ms = rd::hal::elapsed_us(lost_us, last_command_us) / 1000u;
    const auto to_zero_ms = rd::hal::elapsed_us(zero_us, last_command_us) / 1000u;
    std::printf("\nFailsafe: link lost %u ms after the last valid command, wheels commanded to zero after %u ms\n",
                static_cast<unsigned>(to_lost_ms), static_cast<unsigned>(to_zero_ms));
    LONGS_EQUAL(250, to_lost_ms);
    CHECK(to_zero_ms >= 749 && to_zero_ms <= 751);  // 250 ms + 2 m/s at 4 m/s²
    CHECK(rig.robot.kicker().status().state == rd::fw::KickerState::Discharging);
    CHECK(rig.robot.faults() & fault_bit(RobotFault::LinkLost));
    CHECK_FALSE(rig.booster.enabled_);
}

TEST(Robot, OtherTeamsCommandsDoNotMoveTheRobot) {
    for (int ms = 0; ms < 200; ++ms) {
        if (ms % 16 == 0) rig.send(drive(2.0f), 3);
        CHECK(rig.tick());
    }
    CHECK_FALSE(rig.robot.link().ok());
    DOUBLES_EQUAL(0.0, rig.robot.motion().status().setpoint.vx_mps, 0.0);
    CHECK(rig.robot.link().status().counters.wrong_team > 10);
}

TEST(Robot, WatchdogIsFedOnlyWhenEveryModuleRanOnTime) {
    for (int i = 0; i < 200; ++i) CHECK(rig.tick());
    LONGS_EQUAL(200, rig.watchdog.feeds_);
    rig.clock.now_ += 2500;  // a long stall: the next tick comes 3.5 ms late
    CHECK_FALSE(rig.tick());
    LONGS_EQUAL(200, rig.watchdog.feeds_);
    CHECK(rig.tick());
    LONGS_EQUAL(201, rig.watchdog.feeds_);
}

TEST(Robot, UnconfiguredRobotNeverFeedsTheWatchdog) {
    rd::fw::test::RobotRig fresh;
    for (int i = 0; i < 10; ++i) CHECK_FALSE(fresh.tick());
    LONGS_EQUAL(0, fresh.watchdog.feeds_);
}

TEST(Robot, TelemetryGoesOutAtItsPeriodWithFaults) {
    rig.analog.set(rd::hal::AnalogChannel::Battery_V, 12.0f);  // low
    for (int i = 0; i < 1000; ++i) {
        const char ok[] = "P0\r\n";
        (void)rig.uart.receive({reinterpret_cast<const std::uint8_t*>(ok), 4});
        CHECK(rig.tick());
    }
    LONGS_EQUAL(10, rig.robot.link().status().counters.telemetry_sent);
    const auto tx = rig.uart.transmitted();
    rd::codec::Telemetry t{};
    CHECK(rd::codec::decode_telemetry(tx.subspan(10, rd::codec::kTelemetryFrameBytes), t) ==
          rd::codec::DecodeError::Ok);
    CHECK(t.faults & fault_bit(RobotFault::LinkLost));
    CHECK(t.faults & fault_bit(RobotFault::BatteryLow));
    LONGS_EQUAL(1, t.robot_id);
}

TEST(Robot, KickWhenBallSensedEndToEnd) {
    rig.analog.set(rd::hal::AnalogChannel::Capacitor_V, 200.0f);
    auto c = drive(0.0f);
    c.kick = {rd::codec::KickKind::Straight, 6.0f, rd::codec::KickTrigger::WhenBallSensed, 1.0f};
    rig.send(c, 2);
    for (int i = 0; i < 50; ++i) CHECK(rig.tick());
    CHECK(rig.robot.kicker().status().state == rd::fw::KickerState::Armed);
    rig.ir.blocked_[1] = true;
    for (int i = 0; i < 10; ++i) CHECK(rig.tick());
    LONGS_EQUAL(1, rig.solenoids.pulses_);
    CHECK(rig.robot.kicker().status().state == rd::fw::KickerState::Kicking);
}

TEST(Robot, BadModuleConfigurationLeavesTheRobotInert) {
    config.kicker.hysteresis_V = 0.0f;
    CHECK_FALSE(rig.robot.configure(config, 0));
    CHECK_FALSE(rig.tick());
}

TEST(Robot, TelemetryWaitsOneTickWhenAFrameWasDecoded) {
    const char ok[] = "P0\r\n";
    for (int i = 0; i < 99; ++i) {
        (void)rig.uart.receive({reinterpret_cast<const std::uint8_t*>(ok), 4});
        CHECK(rig.tick());
    }
    const auto sent = rig.robot.link().status().counters.telemetry_sent;
    rig.send(drive(0.0f), 2);  // decoded in tick 100, when telemetry is due
    CHECK(rig.tick());
    LONGS_EQUAL(sent, rig.robot.link().status().counters.telemetry_sent);
    CHECK(rig.tick());  // the next tick sends it, and the watchdog is still fed
    LONGS_EQUAL(sent + 1, rig.robot.link().status().counters.telemetry_sent);
    LONGS_EQUAL(101, rig.watchdog.feeds_);
}
