// Flashing and the wheel bench test through the whole robot: frames in at the UART,
// the image area and the wheels' duties out, FlashStatus bytes back; and the start-up
// policy every board uses (app/start.hpp).
#include <CppUTest/TestHarness.h>

#include <algorithm>

#include "app/start.hpp"
#include "boot/image_fixture.hpp"
#include "rd/codec/flash_frames.hpp"
#include "rd/codec/robot_faults.hpp"
#include "support/robot_rig.hpp"

using rd::codec::FlashFault;
using rd::codec::FlashState;
using rd::codec::FrameType;
using rd::codec::RobotFault;
using rd::fw::RobotConfig;
namespace t = rd::fw::test;

namespace {

template <typename Frame, typename Encode>
std::vector<std::uint8_t> encoded(const Frame& f, Encode encode) {
    std::vector<std::uint8_t> out(rd::codec::kMaxFlashDataFrameBytes);
    const auto r = encode(f, out);
    out.resize(r.error == rd::codec::EncodeError::Ok ? r.size : 0);
    return out;
}

}  // namespace

TEST_GROUP(RobotFlash) {
    t::RobotRig rig;
    RobotConfig config{};
    std::uint16_t seq = 0;
    t::TestImage image = t::make_image(3000, 0x010100);

    void setup() override {
        config.link.team_id = 2;
        config.link.robot_id = 5;
        CHECK(rig.robot.configure(config, rig.clock.now_us()));
    }
    void ticks(int n) {
        for (int i = 0; i < n; ++i) (void)rig.tick();
    }
    void begin(std::uint16_t robots) {
        rig.send_frame(
            encoded(rd::codec::FlashBegin{2, ++seq, robots, 7, 200, image.header}, rd::codec::encode_flash_begin));
    }
    void control(FrameType type) {
        rig.send_frame(encoded(rd::codec::FlashControl{type, 2, ++seq, 1u << 5, 7}, rd::codec::encode_flash_control));
    }
    // The robot's answer to a FlashQuery, from its TBN bytes.
    rd::codec::FlashStatus query() {
        rig.uart.clear_transmitted();
        control(FrameType::FlashQuery);
        rd::codec::FlashStatus s{};
        // The answer may wait behind telemetry for the modem's final reply.
        for (int i = 0; i < 5; ++i) {
            ticks(1);
            for (const auto& m : t::tbn_messages(rig.uart.transmitted()))
                if (rd::codec::decode_flash_status(m, s) == rd::codec::DecodeError::Ok) return s;
            rig.modem_ack();
        }
        FAIL("no FlashStatus answer");
        return s;
    }
};

TEST(RobotFlash, AnImageGoesIntoTheInactiveAreaAndTheRobotRestartsIntoItsBootloader) {
    begin(1u << 5);
    ticks(60);
    auto s = query();
    CHECK(s.state == FlashState::Receiving);
    LONGS_EQUAL(5, s.robot_id);
    LONGS_EQUAL(0x010000, s.running_version);  // the rig's image
    LONGS_EQUAL(3, s.board);
    for (std::uint32_t at = 0; at < image.payload.size(); at += 200) {
        const auto n = std::min<std::size_t>(200, image.payload.size() - at);
        rig.send_frame(encoded(rd::codec::FlashData{2, ++seq, 7, at, std::span(image.payload).subspan(at, n)},
                               rd::codec::encode_flash_data));
        ticks(20);
    }
    s = query();
    LONGS_EQUAL(image.payload.size(), s.received);
    control(FrameType::FlashCommit);
    ticks(100);
    s = query();
    LONGS_EQUAL(static_cast<int>(FlashState::Committed), static_cast<int>(s.state));
    LONGS_EQUAL(0, static_cast<int>(s.fault));
    LONGS_EQUAL(0x010100, s.staged_version);
    control(FrameType::FlashRestart);
    ticks(40);
    LONGS_EQUAL(0, rig.reset.restarts);
    ticks(20);
    LONGS_EQUAL(1, rig.reset.restarts);
    LONGS_EQUAL(0, rig.robot.link().status().counters.decode_errors);
}

TEST(RobotFlash, OtherRobotsAndDrivenRobotsDoNotStart) {
    begin(1u << 4);  // another robot
    ticks(60);
    CHECK(rig.robot.updater().status().state == FlashState::Idle);
    rd::codec::RobotCommand c{};
    c.robot_id = 5;
    rig.send(c, 2);  // command frames: the robot is being driven
    ticks(2);
    begin(1u << 5);
    ticks(60);
    const auto s = query();
    CHECK(s.state == FlashState::Failed);
    CHECK(s.fault == FlashFault::Busy);
    LONGS_EQUAL(0, rig.image_flash.erases());
}

TEST(RobotFlash, TheWheelBenchTestTurnsOneWheelOnly) {
    rd::codec::RobotCommand still{};
    still.robot_id = 5;
    rig.send(still, 2);
    ticks(2);
    rig.send_frame(t::frame_bytes(rd::codec::BenchWheel{2, ++seq, 5, 2, 40.0f, 0.5f}, rd::codec::encode_bench_wheel));
    for (int ms = 0; ms < 400; ++ms) {
        if (ms % 16 == 0) rig.send(still, 2);  // zero-velocity commands keep it going
        ticks(1);
    }
    CHECK(rig.robot.bench_wheel_testing());
    const auto& m = rig.robot.motion().status();
    DOUBLES_EQUAL(40.0, m.wheel_setpoint_radps[2], 1e-3);
    DOUBLES_EQUAL(0.0, m.wheel_setpoint_radps[0], 0.0);
    DOUBLES_EQUAL(0.0, m.wheel_setpoint_radps[1], 0.0);
    DOUBLES_EQUAL(0.0, m.wheel_setpoint_radps[3], 0.0);
    CHECK(m.wheel_speed_radps[2] > 30.0f);
    for (int ms = 0; ms < 200; ++ms) {
        if (ms % 16 == 0) rig.send(still, 2);
        ticks(1);
    }
    CHECK_FALSE(rig.robot.bench_wheel_testing());  // 0.5 s are over
    DOUBLES_EQUAL(0.0, rig.robot.motion().status().wheel_setpoint_radps[2], 0.0);
    LONGS_EQUAL(1, rig.robot.link().status().counters.bench_wheels);
}

TEST_GROUP(RobotStart) {
    rd::hal::doubles::FakeWheelMotors wheels;
    rd::hal::doubles::FakeDribblerMotor dribbler;
    rd::hal::doubles::FakeIrPairs ir;
    rd::hal::doubles::FakeAnalogInputs analog;
    rd::hal::doubles::FakeBooster booster;
    rd::hal::doubles::FakeSolenoids solenoids;
    rd::hal::doubles::FakeUart uart;
    rd::hal::doubles::FakeClock clock;
    rd::hal::doubles::FakeWatchdog watchdog;
    rd::hal::doubles::FakeParamFlash flash;
    rd::hal::doubles::FakeImageFlash image_flash{{4096, 4096}, 64};
    rd::hal::doubles::FakeSystemReset reset;
    rd::fw::Robot robot{{wheels, dribbler, ir, analog, booster, solenoids, uart, flash, image_flash, reset}};

    static bool has(std::uint16_t faults, RobotFault f) { return (faults & rd::codec::fault_bit(f)) != 0; }
};

TEST(RobotStart, ANewRobotStartsOnItsDefaults) {
    RobotConfig defaults{};
    defaults.link.robot_id = 9;
    const auto r = rd::fw::start_robot(robot, defaults, {true, false, {3, 0x010203}}, clock, watchdog);
    CHECK(r.configured);
    CHECK(r.params == rd::fw::ParamBoot::Defaults);
    LONGS_EQUAL(0, r.faults);
    LONGS_EQUAL(9, robot.config().link.robot_id);
    LONGS_EQUAL(0x010203, robot.read_param(0x0008).value);  // firmware.version
    CHECK(watchdog.feeds_ >= 2);                            // around the journal scan
}

TEST(RobotStart, AnUnreadableStoreOrAWatchdogResetIsReported) {
    watchdog.watchdog_reset_ = true;
    const auto r = rd::fw::start_robot(robot, RobotConfig{}, {false, false, {}}, clock, watchdog);
    CHECK(r.configured);
    CHECK(r.params == rd::fw::ParamBoot::FlashError);
    CHECK(has(r.faults, RobotFault::ParameterStoreCorrupt));
    CHECK(has(r.faults, RobotFault::WatchdogReset));
    CHECK(has(robot.faults(), RobotFault::WatchdogReset));
    const auto lost = rd::fw::start_robot(robot, RobotConfig{}, {true, true, {}}, clock, watchdog);
    CHECK(has(lost.faults, RobotFault::ParameterStoreCorrupt));
}

TEST(RobotStart, DefaultsTheModulesRefuseLeaveTheRobotInert) {
    RobotConfig bad{};
    bad.tick_us = 0;
    const auto r = rd::fw::start_robot(robot, bad, {}, clock, watchdog);
    CHECK_FALSE(r.configured);
    CHECK(has(r.faults, RobotFault::ParameterStoreCorrupt));
    CHECK_FALSE(robot.tick(1000));
}
