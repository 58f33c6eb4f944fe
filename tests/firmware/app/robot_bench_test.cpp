// Bench kicks, bench dribbling and parameter writes over the radio, end to end: bytes
// in at the UART, solenoid pulses, roller targets and ParamValue bytes out.
#include <CppUTest/TestHarness.h>

#include "rd/codec/robot_faults.hpp"
#include "support/robot_rig.hpp"

using rd::codec::KickKind;
using rd::codec::ParamStatus;
using rd::fw::KickerState;
using rd::fw::RobotConfig;
using rd::hal::AnalogChannel;
namespace t = rd::fw::test;

TEST_GROUP(RobotBench) {
    t::RobotRig rig;
    RobotConfig config{};
    std::uint16_t seq = 0;

    void setup() override {
        config.link.team_id = 2;
        config.link.robot_id = 1;
        CHECK(rig.robot.configure(config, rig.clock.now_us()));
    }
    void ticks(int n) {
        for (int i = 0; i < n; ++i) CHECK(rig.tick());
    }
    rd::codec::RobotCommand charge(float vx = 0.0f, float dribbler = 0.0f) {
        rd::codec::RobotCommand c{};
        c.robot_id = 1;
        c.vx_mps = vx;
        c.dribbler_radps = dribbler;
        c.charge_enable = true;
        return c;
    }
    // Charges with a command frame and holds the capacitor at `volts`.
    void charged(float volts) {
        rig.analog.set(AnalogChannel::Capacitor_V, volts);
        rig.send(charge(), 2);
        ticks(3);
    }
    void bench_kick_speed(KickKind kind, float speed_mps) {
        rd::codec::BenchKick k{};
        k.team_id = 2;
        k.sequence = ++seq;
        k.robot_id = 1;
        k.kind = kind;
        k.speed_mps = speed_mps;
        rig.send_frame(t::bench_kick_bytes(k));
    }
    std::vector<std::uint8_t> pulse_frame(float width_s) {
        rd::codec::BenchKick k{};
        k.team_id = 2;
        k.sequence = ++seq;
        k.robot_id = 1;
        k.kind = KickKind::Straight;
        k.mode = rd::codec::BenchKickMode::ByPulseWidth;
        k.pulse_width_s = width_s;
        return t::bench_kick_bytes(k);
    }
    void bench_dribble(float speed, float duration_s) {
        rig.send_frame(t::bench_dribble_bytes({2, ++seq, 1, speed, duration_s}));
    }
    void param_write(std::uint16_t id, float value) { rig.send_frame(t::param_write_bytes({2, ++seq, 1, id, value})); }
    // One tick with the solenoid pulse seen active, then its end: the kicker cools down.
    void pulse_ends() {
        ticks(1);
        rig.solenoids.active_ = false;
        ticks(1);
    }
    const rd::fw::KickerStatus& kicker() const { return rig.robot.kicker().status(); }
};

TEST(RobotBench, KickBySpeedFiresTheCalibratedPulse) {
    charged(200.0f);
    CHECK(kicker().state == KickerState::Ready);
    bench_kick_speed(KickKind::Straight, 5.0f);
    ticks(1);  // decoded and fired in the same tick
    LONGS_EQUAL(1, rig.solenoids.pulses_);
    CHECK(rig.solenoids.last_ == rd::hal::Solenoid::Straight);
    LONGS_EQUAL(2550, rig.solenoids.last_width_us_);  // 0.3 + 0.35·5 + 0.02·25 ms
    CHECK_FALSE(rig.booster.enabled_);                // never charging during the pulse
    LONGS_EQUAL(1, kicker().bench_kicks);
    LONGS_EQUAL(1, rig.robot.link().status().counters.bench_kicks);
}

TEST(RobotBench, KickBySpeedUsesThisRobotsCalibration) {
    param_write(0x0221, 1.0f);  // chip c1: 0.8 -> 1.0 ms/(m/s)
    ticks(1);
    charged(200.0f);
    bench_kick_speed(KickKind::Chip, 2.0f);
    ticks(1);
    CHECK(rig.solenoids.last_ == rd::hal::Solenoid::Chip);
    LONGS_EQUAL(2700, rig.solenoids.last_width_us_);  // 0.5 + 1.0·2 + 0.05·4 ms
}

TEST(RobotBench, KickByPulseWidthFiresExactlyThatWidthClamped) {
    charged(200.0f);
    rig.send_frame(pulse_frame(0.001234f));
    ticks(1);
    LONGS_EQUAL(1, rig.solenoids.pulses_);
    LONGS_EQUAL(1234, rig.solenoids.last_width_us_);
    pulse_ends();
    ticks(101);                           // cooldown, then charging again at 200 V
    rig.send_frame(pulse_frame(0.015f));  // above the 8 ms bound
    ticks(1);
    LONGS_EQUAL(2, rig.solenoids.pulses_);
    LONGS_EQUAL(8000, rig.solenoids.last_width_us_);
    pulse_ends();
    ticks(101);
    rig.send_frame(pulse_frame(0.00005f));  // below the 200 µs bound
    ticks(1);
    LONGS_EQUAL(3, rig.solenoids.pulses_);
    LONGS_EQUAL(200, rig.solenoids.last_width_us_);
}

TEST(RobotBench, KickIsRefusedBelowTheMinimumVoltage) {
    charged(150.0f);  // below 0.8 · 200 V
    bench_kick_speed(KickKind::Straight, 3.0f);
    ticks(2);
    LONGS_EQUAL(0, rig.solenoids.pulses_);
    LONGS_EQUAL(1, kicker().bench_refused);
    LONGS_EQUAL(0, kicker().bench_kicks);
    rig.analog.set(AnalogChannel::Capacitor_V, 161.0f);
    bench_kick_speed(KickKind::Straight, 3.0f);
    ticks(1);
    LONGS_EQUAL(1, rig.solenoids.pulses_);
}

TEST(RobotBench, KickIsRefusedDuringCooldownAndAResendDoesNotFireTwice) {
    charged(200.0f);
    const auto frame = pulse_frame(0.002f);
    rig.send_frame(frame);
    ticks(1);
    LONGS_EQUAL(1, rig.solenoids.pulses_);
    pulse_ends();
    CHECK(kicker().state == KickerState::Cooldown);
    rig.send_frame(frame);  // the host's resend of the same frame: not a new kick
    ticks(1);
    LONGS_EQUAL(1, rig.robot.link().status().counters.duplicates);
    rig.send_frame(pulse_frame(0.002f));  // a new kick, during the 100 ms cooldown
    ticks(1);
    LONGS_EQUAL(1, rig.solenoids.pulses_);
    LONGS_EQUAL(1, kicker().bench_refused);
    ticks(100);
    rig.send_frame(pulse_frame(0.002f));
    ticks(1);
    LONGS_EQUAL(2, rig.solenoids.pulses_);
}

TEST(RobotBench, KickIsRefusedWithALatchedFault) {
    charged(200.0f);
    rig.analog.set(AnalogChannel::Capacitor_V, 212.0f);  // over-voltage: fault, discharge
    ticks(1);
    CHECK(kicker().state == KickerState::Fault);
    const unsigned discharge_pulses = rig.solenoids.pulses_;
    rig.solenoids.active_ = false;
    rig.send_frame(pulse_frame(0.005f));
    ticks(1);
    LONGS_EQUAL(1, kicker().bench_refused);
    CHECK(rig.solenoids.last_width_us_ != 5000);  // at most a discharge pulse went out
    CHECK(rig.solenoids.pulses_ <= discharge_pulses + 1);
}

TEST(RobotBench, ABenchSessionKeepsTheChargeButNotTheWheels) {
    rig.analog.set(AnalogChannel::Capacitor_V, 200.0f);
    for (int ms = 0; ms < 300; ++ms) {
        if (ms % 16 == 0) rig.send(charge(1.0f), 2);
        CHECK(rig.tick());
    }
    CHECK(kicker().state == KickerState::Ready);
    // The host switches to bench frames only: a parameter read every 100 ms for 1.5 s.
    for (int ms = 0; ms < 1500; ++ms) {
        if (ms % 100 == 0) rig.send_frame(t::param_read_bytes({2, ++seq, 1, 0x0001}));
        rig.modem_ack();
        CHECK(rig.tick());
    }
    CHECK(rig.robot.link().ok());
    CHECK(kicker().state == KickerState::Ready);  // not discharged
    for (float w : rig.robot.motion().status().wheel_setpoint_radps) DOUBLES_EQUAL(0.0, w, 0.0);
    bench_kick_speed(KickKind::Straight, 2.0f);
    ticks(1);
    LONGS_EQUAL(1, rig.solenoids.pulses_);
}

TEST(RobotBench, AKickArmedByACommandIsDroppedWhenOnlyBenchFramesFollow) {
    rig.analog.set(AnalogChannel::Capacitor_V, 200.0f);
    auto c = charge();
    c.kick = {KickKind::Straight, 6.0f, rd::codec::KickTrigger::WhenBallSensed, 5.0f};  // armed for 5 s
    rig.send(c, 2);
    ticks(10);
    CHECK(kicker().state == KickerState::Armed);
    for (int ms = 0; ms < 400; ++ms) {  // parameter reads only: the link stays up, commands stop
        if (ms % 100 == 0) rig.send_frame(t::param_read_bytes({2, ++seq, 1, 0x0001}));
        rig.modem_ack();
        CHECK(rig.tick());
    }
    CHECK(rig.robot.link().ok());
    CHECK(kicker().state != KickerState::Armed);
    rig.ir.blocked_[1] = true;  // the ball arrives: no kick any more
    ticks(20);
    LONGS_EQUAL(0, rig.solenoids.pulses_);
    CHECK(kicker().state == KickerState::Ready);  // still charged
}

TEST(RobotBench, DribbleRunsForItsDurationThenStops) {
    bench_dribble(300.0f, 0.5f);
    ticks(1);
    const auto start = rig.clock.now_us();
    CHECK(rig.robot.bench_dribbling());
    DOUBLES_EQUAL(300.0, rig.robot.dribbler().status().target_radps, 0.0);
    rd::hal::Micros stopped = 0;
    for (int ms = 0; ms < 700 && stopped == 0; ++ms) {
        // Keep the link up with reads (no command frames at all).
        if (ms % 100 == 50) rig.send_frame(t::param_read_bytes({2, ++seq, 1, 0x0001}));
        rig.modem_ack();
        CHECK(rig.tick());
        if (rig.robot.dribbler().status().target_radps == 0.0f) stopped = rig.clock.now_us();
    }
    LONGS_EQUAL(500, (stopped - start) / 1000u);
    CHECK_FALSE(rig.robot.bench_dribbling());
}

TEST(RobotBench, DribbleDurationIsCappedAndSpeedClamped) {
    bench_dribble(2000.0f, 60.0f);  // far above 775 rad/s, 60 s asked
    ticks(1);
    DOUBLES_EQUAL(775.0, rig.robot.dribbler().status().target_radps, 0.0);
    for (int ms = 0; ms < 10000; ++ms) {
        if (ms % 100 == 0) rig.send_frame(t::param_read_bytes({2, ++seq, 1, 0x0001}));
        rig.modem_ack();
        CHECK(rig.tick());
        if (ms == 9990) CHECK(rig.robot.bench_dribbling());
    }
    CHECK_FALSE(rig.robot.bench_dribbling());
    DOUBLES_EQUAL(0.0, rig.robot.dribbler().status().target_radps, 0.0);
}

TEST(RobotBench, ACommandsDribblerSpeedOverridesTheBenchDribble) {
    bench_dribble(300.0f, 5.0f);
    ticks(1);
    rig.send(charge(0.0f, 0.0f), 2);  // dribbler field zero: the bench dribble goes on
    ticks(1);
    DOUBLES_EQUAL(300.0, rig.robot.dribbler().status().target_radps, 0.0);
    rig.send(charge(0.0f, 100.0f), 2);
    ticks(1);
    CHECK_FALSE(rig.robot.bench_dribbling());
    DOUBLES_EQUAL(100.0, rig.robot.dribbler().status().target_radps, 1.0);
}

TEST(RobotBench, LinkLossStopsTheBenchDribble) {
    bench_dribble(300.0f, 5.0f);
    ticks(250);  // the frame's tick and 249 ms after it
    DOUBLES_EQUAL(300.0, rig.robot.dribbler().status().target_radps, 0.0);
    ticks(1);  // 250 ms without a frame
    CHECK_FALSE(rig.robot.link().ok());
    CHECK_FALSE(rig.robot.bench_dribbling());
    DOUBLES_EQUAL(0.0, rig.robot.dribbler().status().target_radps, 0.0);
}

TEST(RobotBench, AParamWriteOverTheRadioChangesTheKickerTargetAndRepliesOk) {
    param_write(0x0200, 180.0f);
    ticks(1);
    DOUBLES_EQUAL(180.0, rig.robot.kicker().status().target_V, 0.0);
    DOUBLES_EQUAL(180.0, rig.robot.config().kicker.target_V, 0.0);
    LONGS_EQUAL(1, rig.robot.persisted_changes());
    const auto replies = t::param_values(rig.uart.transmitted());
    LONGS_EQUAL(1, replies.size());
    LONGS_EQUAL(2, replies[0].team_id);
    LONGS_EQUAL(1, replies[0].robot_id);
    LONGS_EQUAL(seq, replies[0].sequence);
    LONGS_EQUAL(0x0200, replies[0].parameter_id);
    CHECK(replies[0].status == ParamStatus::Ok);
    DOUBLES_EQUAL(180.0, replies[0].value, 0.0);
    // The kicker now charges to 180 V.
    rig.analog.set(AnalogChannel::Capacitor_V, 181.0f);
    rig.send(charge(), 2);
    ticks(3);
    CHECK(kicker().state == KickerState::Ready);
}

TEST(RobotBench, RefusedWritesAndReadsAreAnsweredWithTheirStatus) {
    param_write(0x0200, 250.0f);
    ticks(1);
    rig.modem_ack();
    rig.send_frame(t::param_write_bytes({2, ++seq, 1, 0x0004, 0.0f}));
    ticks(1);
    rig.modem_ack();
    rig.send_frame(t::param_read_bytes({2, ++seq, 1, 0x4242}));
    ticks(1);
    rig.modem_ack();
    rig.send_frame(t::param_read_bytes({2, ++seq, 1, 0x0213}));
    ticks(1);
    const auto replies = t::param_values(rig.uart.transmitted());
    LONGS_EQUAL(4, replies.size());
    CHECK(replies[0].status == ParamStatus::OutOfRange);
    DOUBLES_EQUAL(200.0, replies[0].value, 0.0);
    CHECK(replies[1].status == ParamStatus::ReadOnly);
    CHECK(replies[2].status == ParamStatus::UnknownParameter);
    CHECK(replies[3].status == ParamStatus::Ok);
    DOUBLES_EQUAL(11.2, replies[3].value, 1e-6);
    DOUBLES_EQUAL(200.0, rig.robot.kicker().status().target_V, 0.0);
    LONGS_EQUAL(0, rig.robot.persisted_changes());
}

TEST(RobotBench, ANewRobotIdIsAnsweredFromTheOldOneThenTakesEffect) {
    param_write(0x0101, 6.0f);
    ticks(1);
    const auto replies = t::param_values(rig.uart.transmitted());
    LONGS_EQUAL(1, replies.size());
    LONGS_EQUAL(1, replies[0].robot_id);  // the identity the host wrote to
    DOUBLES_EQUAL(6.0, replies[0].value, 0.0);
    LONGS_EQUAL(6, rig.robot.config().link.robot_id);
    // Commands for robot 1 no longer move it; commands for robot 6 do.
    rig.send(charge(1.0f), 2);
    ticks(2);
    DOUBLES_EQUAL(0.0, rig.robot.motion().status().target.vx_mps, 0.0);
    auto six = charge(1.0f);
    six.robot_id = 6;
    rig.send(six, 2);
    ticks(2);
    DOUBLES_EQUAL(1.0, rig.robot.motion().status().target.vx_mps, 0.01);
    // Telemetry carries the new id.
    rig.modem_ack();
    ticks(200);
    rd::codec::Telemetry tm{};
    bool found = false;
    for (const auto& m : t::tbn_messages(rig.uart.transmitted()))
        if (rd::codec::decode_telemetry(m, tm) == rd::codec::DecodeError::Ok) found = true;
    CHECK(found);
    LONGS_EQUAL(6, tm.robot_id);
}
