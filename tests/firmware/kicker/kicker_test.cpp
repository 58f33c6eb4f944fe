#include "kicker/kicker.hpp"

#include <CppUTest/TestHarness.h>

#include "rd/codec/robot_faults.hpp"
#include "rd/hal/doubles/fake_analog.hpp"
#include "rd/hal/doubles/fake_kicker_io.hpp"

using rd::codec::fault_bit;
using rd::codec::RobotFault;
using rd::fw::Kicker;
using rd::fw::KickerCommand;
using rd::fw::KickerConfig;
using rd::fw::KickerState;
using rd::fw::KickKind;
using rd::fw::KickTrigger;
using rd::hal::AnalogChannel;

TEST_GROUP(Kicker) {
    rd::hal::doubles::FakeBooster booster;
    rd::hal::doubles::FakeSolenoids solenoids;
    rd::hal::doubles::FakeAnalogInputs analog;
    KickerConfig config{};
    Kicker kicker{{booster, solenoids, analog}};
    rd::hal::Micros now = 0;
    bool ball = false;

    void setup() override {
        CHECK(kicker.configure(config));
        kicker.set_link_ok(true);
    }
    void volts(float v) { analog.set(AnalogChannel::Capacitor_V, v); }
    void run_ms(int ms) {
        for (int i = 0; i < ms; ++i) {
            now += 1000;
            kicker.step(now, ball);
        }
    }
    void send(bool charge, KickKind kind = KickKind::None, float speed = 0.0f, KickTrigger trigger = KickTrigger::Now,
              bool discharge = false) {
        const KickerCommand c{charge, discharge, kind, trigger, speed, 0.5f};
        kicker.command(c, now);
    }
    KickerState state() const { return kicker.status().state; }
    void charge_to_ready() {
        send(true);
        run_ms(2);
        volts(200.0f);
        run_ms(1);
        CHECK(state() == KickerState::Ready);
    }
};

TEST(Kicker, ChargesOnlyWhenEnabled) {
    volts(50.0f);
    run_ms(5);
    CHECK(state() == KickerState::Idle);
    CHECK_FALSE(booster.enabled_);
    send(true);
    run_ms(2);
    CHECK(state() == KickerState::Charging);
    CHECK(booster.enabled_);
    send(false);
    run_ms(1);
    CHECK(state() == KickerState::Idle);
    CHECK_FALSE(booster.enabled_);
}

TEST(Kicker, ReadyHoldsTheTargetWithHysteresis) {
    charge_to_ready();
    CHECK_FALSE(booster.enabled_);
    volts(196.0f);  // 4 V sag: inside the 5 V band
    run_ms(5);
    CHECK(state() == KickerState::Ready);
    volts(194.0f);
    run_ms(2);
    CHECK(state() == KickerState::Charging);
    CHECK(booster.enabled_);
}

TEST(Kicker, TargetVoltageIsClampedToTheBoosterRange) {
    kicker.set_target_voltage(250.0f);
    DOUBLES_EQUAL(200.0, kicker.status().target_V, 0.0);
    kicker.set_target_voltage(100.0f);
    DOUBLES_EQUAL(150.0, kicker.status().target_V, 0.0);
    send(true);
    volts(151.0f);
    run_ms(3);
    CHECK(state() == KickerState::Ready);
    CHECK_FALSE(booster.enabled_);
}

TEST(Kicker, StraightKickUsesTheCalibratedPulseAndCoolsDown) {
    charge_to_ready();
    send(true, KickKind::Straight, 5.0f);
    run_ms(1);
    CHECK(state() == KickerState::Kicking);
    LONGS_EQUAL(1, solenoids.pulses_);
    CHECK(solenoids.last_ == rd::hal::Solenoid::Straight);
    LONGS_EQUAL(2550, solenoids.last_width_us_);  // 0.3 + 0.35·5 + 0.02·25 ms
    run_ms(3);
    CHECK(state() == KickerState::Kicking);
    CHECK_FALSE(booster.enabled_);  // never charging during the pulse
    solenoids.active_ = false;
    volts(120.0f);
    run_ms(1);
    CHECK(state() == KickerState::Cooldown);
    CHECK_FALSE(booster.enabled_);
    run_ms(99);
    CHECK(state() == KickerState::Cooldown);
    run_ms(3);
    CHECK(state() == KickerState::Charging);
    CHECK(booster.enabled_);
    LONGS_EQUAL(1, kicker.status().kicks);
}

TEST(Kicker, ChipKickUsesTheChipSolenoidAndItsCalibration) {
    charge_to_ready();
    send(true, KickKind::Chip, 2.0f);
    run_ms(1);
    CHECK(solenoids.last_ == rd::hal::Solenoid::Chip);
    LONGS_EQUAL(2300, solenoids.last_width_us_);  // 0.5 + 0.8·2 + 0.05·4 ms
}

TEST(Kicker, PulseWidthIsBoundedBySpeedAndPulseLimits) {
    const rd::fw::KickCalibration cal{};
    LONGS_EQUAL(rd::fw::kick_pulse_us(cal, 11.2f, 200, 8000), rd::fw::kick_pulse_us(cal, 50.0f, 200, 8000));
    LONGS_EQUAL(300, rd::fw::kick_pulse_us(cal, 0.0f, 200, 8000));
    LONGS_EQUAL(200, rd::fw::kick_pulse_us({0.0f, 0.0f, 0.0f, 11.2f}, 0.0f, 200, 8000));
    LONGS_EQUAL(8000, rd::fw::kick_pulse_us({10.0f, 0.0f, 0.0f, 11.2f}, 0.0f, 200, 8000));
}

TEST(Kicker, RefusesToKickBelowTheMinimumVoltage) {
    send(true);
    volts(150.0f);  // below 0.8 · 200 V
    run_ms(2);
    send(true, KickKind::Straight, 5.0f);
    run_ms(1);
    CHECK(state() == KickerState::Charging);
    LONGS_EQUAL(0, solenoids.pulses_);
    LONGS_EQUAL(1, kicker.status().refused_kicks);
    volts(165.0f);  // above the minimum, still charging: a kick is allowed
    send(true, KickKind::Straight, 5.0f);
    run_ms(1);
    CHECK(state() == KickerState::Kicking);
}

TEST(Kicker, ArmedKickFiresWhenTheBallArrives) {
    charge_to_ready();
    send(true, KickKind::Straight, 3.0f, KickTrigger::WhenBallSensed);
    run_ms(100);
    CHECK(state() == KickerState::Armed);
    LONGS_EQUAL(0, solenoids.pulses_);
    ball = true;
    run_ms(1);
    CHECK(state() == KickerState::Kicking);
    LONGS_EQUAL(1, solenoids.pulses_);
}

TEST(Kicker, ArmTimesOut) {
    charge_to_ready();
    send(true, KickKind::Straight, 3.0f, KickTrigger::WhenBallSensed);  // 0.5 s
    run_ms(490);
    CHECK(state() == KickerState::Armed);
    run_ms(20);
    CHECK(state() != KickerState::Armed);
    ball = true;
    run_ms(5);
    LONGS_EQUAL(0, solenoids.pulses_);
}

TEST(Kicker, ArmedTopsUpWithHysteresis) {
    charge_to_ready();
    send(true, KickKind::Straight, 3.0f, KickTrigger::WhenBallSensed);
    run_ms(2);
    volts(194.0f);
    run_ms(1);
    CHECK(booster.enabled_);
    volts(200.0f);
    run_ms(1);
    CHECK_FALSE(booster.enabled_);
}

TEST(Kicker, DischargeOnCommandFiresShortPulsesUntilSafe) {
    charge_to_ready();
    send(false, KickKind::None, 0.0f, KickTrigger::Now, true);
    run_ms(1);
    CHECK(state() == KickerState::Discharging);
    CHECK_FALSE(booster.enabled_);
    LONGS_EQUAL(1, solenoids.pulses_);
    LONGS_EQUAL(300, solenoids.last_width_us_);
    solenoids.active_ = false;
    run_ms(25);
    LONGS_EQUAL(2, solenoids.pulses_);  // one per 20 ms
    solenoids.active_ = false;
    volts(20.0f);
    send(false);
    run_ms(30);
    CHECK(state() == KickerState::Idle);
    LONGS_EQUAL(2, solenoids.pulses_);
}

TEST(Kicker, LinkLossDischargesAndDisarms) {
    charge_to_ready();
    send(true, KickKind::Straight, 3.0f, KickTrigger::WhenBallSensed);
    run_ms(2);
    CHECK(state() == KickerState::Armed);
    kicker.set_link_ok(false);
    run_ms(1);
    CHECK(state() == KickerState::Discharging);
    CHECK_FALSE(booster.enabled_);
    ball = true;
    solenoids.active_ = false;
    volts(10.0f);
    run_ms(50);
    CHECK(state() == KickerState::Discharging);  // stays safe until the link returns
    LONGS_EQUAL(1, solenoids.pulses_);           // only the one discharge pulse
    kicker.set_link_ok(true);                    // back within the arm timeout: still disarmed
    send(true);
    run_ms(5);
    CHECK(state() == KickerState::Charging);
    LONGS_EQUAL(1, solenoids.pulses_);
}

TEST(Kicker, ChargeTimeoutIsAFault) {
    send(true);
    for (int i = 0; i < 4100; ++i) {  // rises, but too slowly to reach 200 V in 4 s
        volts(10.0f + static_cast<float>(i) * 0.04f);
        run_ms(1);
    }
    CHECK(state() == KickerState::Fault);
    CHECK(kicker.status().faults & fault_bit(RobotFault::ChargeTimeout));
    CHECK_FALSE(booster.enabled_);
}

TEST(Kicker, NoVoltageRiseIsAFault) {
    volts(100.0f);
    send(true);
    run_ms(900);
    CHECK(state() == KickerState::Charging);
    run_ms(200);
    CHECK(state() == KickerState::Fault);
    CHECK(kicker.status().faults & fault_bit(RobotFault::NoVoltageRise));
    CHECK_FALSE(booster.enabled_);
}

TEST(Kicker, OverVoltageCutsTheBoosterAndDischarges) {
    send(true);
    run_ms(2);
    volts(211.0f);
    run_ms(1);
    CHECK(state() == KickerState::Fault);
    CHECK(kicker.status().faults & fault_bit(RobotFault::OverVoltage));
    CHECK_FALSE(booster.enabled_);
    LONGS_EQUAL(1, solenoids.pulses_);  // discharging in the fault state
}

TEST(Kicker, OverTemperatureIsAFault) {
    send(true);
    run_ms(2);
    analog.set(AnalogChannel::BoosterTemperature_C, 85.0f);
    run_ms(1);
    CHECK(state() == KickerState::Fault);
    CHECK(kicker.status().faults & fault_bit(RobotFault::BoosterOverTemperature));
}

TEST(Kicker, FaultClearsOnlyWithChargingOffAndTheCapacitorSafe) {
    send(true);
    run_ms(2);
    volts(211.0f);
    run_ms(1);
    volts(100.0f);
    run_ms(10);
    CHECK(state() == KickerState::Fault);  // still charged, charging still enabled
    send(false);
    run_ms(10);
    CHECK(state() == KickerState::Fault);  // still above the safe voltage
    volts(10.0f);
    run_ms(1);
    CHECK(state() == KickerState::Idle);
    LONGS_EQUAL(0, kicker.status().faults);
}

TEST(Kicker, BadConfigurationIsRefused) {
    KickerConfig bad{};
    bad.max_target_V = 220.0f;  // above the over-voltage cut-off
    CHECK_FALSE(kicker.configure(bad));
}

TEST(Kicker, ACalibrationWhosePulseShortensWithSpeedIsRefused) {
    KickerConfig bad{};
    bad.straight.c1_ms_per_mps = -0.1f;
    CHECK_FALSE(kicker.configure(bad));
    bad = {};
    bad.chip.c2_ms_per_mps2 = -0.1f;  // 0.8 - 2·0.1·6 < 0
    CHECK_FALSE(kicker.configure(bad));
    bad.chip.c2_ms_per_mps2 = -0.06f;  // 0.8 - 2·0.06·6 = 0.08: still rising
    CHECK(kicker.configure(bad));
}

TEST(Kicker, ReconfigureKeepsStateCountersAndLatchedFaults) {
    charge_to_ready();
    send(true, KickKind::Straight, 5.0f);
    run_ms(2);
    solenoids.active_ = false;
    run_ms(1);
    CHECK(state() == KickerState::Cooldown);
    KickerConfig next = config;
    next.cooldown_ms = 500;
    next.target_V = 170.0f;
    CHECK(kicker.reconfigure(next));
    CHECK(state() == KickerState::Cooldown);
    LONGS_EQUAL(1, kicker.status().kicks);
    DOUBLES_EQUAL(170.0, kicker.status().target_V, 0.0);
    run_ms(200);
    CHECK(state() == KickerState::Cooldown);  // the new, longer cooldown
    volts(212.0f);
    run_ms(1);
    CHECK(state() == KickerState::Fault);
    CHECK(kicker.reconfigure(next));
    volts(100.0f);
    run_ms(1);
    CHECK(state() == KickerState::Fault);
    CHECK(kicker.status().faults & fault_bit(RobotFault::OverVoltage));
}

TEST(Kicker, ReconfigureRefusesATargetOutsideTheBoosterRangeAndKeepsTheOldConfig) {
    KickerConfig next = config;
    next.target_V = 140.0f;
    CHECK_FALSE(kicker.reconfigure(next));
    next.target_V = 180.0f;
    next.hysteresis_V = 0.0f;
    CHECK_FALSE(kicker.reconfigure(next));
    DOUBLES_EQUAL(200.0, kicker.status().target_V, 0.0);
}

TEST(Kicker, BenchKicksFollowTheImmediateKickRules) {
    charge_to_ready();
    kicker.bench_kick_pulse(KickKind::Chip, 50000);
    run_ms(1);
    CHECK(state() == KickerState::Kicking);
    CHECK(solenoids.last_ == rd::hal::Solenoid::Chip);
    LONGS_EQUAL(8000, solenoids.last_width_us_);
    LONGS_EQUAL(1, kicker.status().bench_kicks);
    kicker.bench_kick_speed(KickKind::Straight, 3.0f);  // while kicking
    run_ms(1);
    LONGS_EQUAL(1, solenoids.pulses_);
    LONGS_EQUAL(1, kicker.status().bench_refused);
    kicker.bench_kick_speed(KickKind::None, 3.0f);  // not a kick: ignored, not counted
    run_ms(1);
    LONGS_EQUAL(1, kicker.status().bench_refused);
    solenoids.active_ = false;
    run_ms(102);
    kicker.set_link_ok(false);  // without the link nothing fires
    kicker.bench_kick_speed(KickKind::Straight, 3.0f);
    run_ms(1);
    LONGS_EQUAL(1, kicker.status().bench_kicks);
    LONGS_EQUAL(2, kicker.status().bench_refused);
    CHECK(state() == KickerState::Discharging);
    LONGS_EQUAL(300, solenoids.last_width_us_);  // a discharge pulse, not the 1530 µs kick
}
