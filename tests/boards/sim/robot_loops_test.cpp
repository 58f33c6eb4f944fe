// The firmware's own loops closing on the model: robots on the desk, reached through
// a host modem over the simulated radio, as rd robot runs them.
#include <CppUTest/TestHarness.h>

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "faults.hpp"
#include "host_radio.hpp"
#include "rd/codec/robot_faults.hpp"
#include "sim_fleet.hpp"

using namespace rd::simboard;
using rd::codec::fault_bit;
using rd::codec::RobotCommand;
using rd::codec::RobotFault;

namespace {

constexpr std::uint8_t kTeam = 1;
constexpr std::uint8_t kRobotId = 3;

SimRobotConfig robot_config(std::uint8_t id = kRobotId, std::string flash = "") {
    SimRobotConfig c{};
    c.team_id = kTeam;
    c.robot_id = id;
    c.modem.address = static_cast<std::uint16_t>(1 + id);
    c.flash_path = std::move(flash);
    c.seed = 100 + id;
    return c;
}

RobotCommand drive(float vx, bool charge = false) {
    RobotCommand c{};
    c.robot_id = kRobotId;
    c.vx_mps = vx;
    c.charge_enable = charge;
    return c;
}

}  // namespace

TEST_GROUP(SimRobotLoops) {
    SimFleet fleet;
    SimRobot* robot = nullptr;
    FutabaModemModel* host_modem = nullptr;
    test::HostRadio* host = nullptr;
    std::uint16_t param_sequence = 0;

    void setup() override {
        robot = &fleet.add_robot(robot_config());
        host_modem = &fleet.add_host_modem({});
        host = new test::HostRadio(*host_modem);
        fleet.power_on();
    }
    void teardown() override { delete host; }
    // Runs `ms`, sending `command` every 16 ms (60 Hz) when given.
    void run_ms(int ms, const RobotCommand* command = nullptr) {
        for (int i = 0; i < ms; ++i) {
            if (command != nullptr && fleet.now() % 16'000'000 == 0) host->send_command(kTeam, *command);
            host->service(fleet.now());
            fleet.step_ms(1);
        }
    }
    void write_param(std::uint16_t id, float value) {
        rd::codec::ParamWrite w{kTeam, ++param_sequence, kRobotId, id, value};
        std::vector<std::uint8_t> frame(rd::codec::kParamWriteFrameBytes);
        (void)rd::codec::encode_param_write(w, frame);
        host->send(frame, 1 + kRobotId);
    }
    struct StepResponse {
        float overshoot = 0.0f;  // of the worst wheel, as a fraction of its setpoint
        int settled_5_ms = -1;   // after the setpoint stopped changing, for good
        int settled_2_ms = -1;
    };
    // Sends `command` for 1.5 s and watches every wheel against the firmware's setpoint.
    StepResponse step_response(const RobotCommand& command) {
        StepResponse r{};
        int ramp_end = -1;
        for (int ms = 0; ms < 1500; ++ms) {
            run_ms(1, &command);
            const auto& m = robot->firmware().motion().status();
            if (ramp_end < 0 && m.setpoint.vx_mps == m.target.vx_mps && ms > 20) ramp_end = ms;
            if (ramp_end < 0) continue;
            const float e = wheel_error_fraction();
            for (std::size_t w = 0; w < 4; ++w) {
                const float want = m.wheel_setpoint_radps[w];
                r.overshoot = std::fmax(r.overshoot, robot->drive().wheel_speed_radps(w) / want - 1.0f);
            }
            if (e > 0.05f) r.settled_5_ms = -1;
            if (e <= 0.05f && r.settled_5_ms < 0) r.settled_5_ms = ms - ramp_end;
            if (e > 0.02f) r.settled_2_ms = -1;
            if (e <= 0.02f && r.settled_2_ms < 0) r.settled_2_ms = ms - ramp_end;
        }
        return r;
    }
    float wheel_error_fraction() const {
        const auto& m = robot->firmware().motion().status();
        float worst = 0.0f;
        for (std::size_t w = 0; w < 4; ++w) {
            const float want = m.wheel_setpoint_radps[w];
            worst = std::fmax(worst, std::fabs(robot->drive().wheel_speed_radps(w) - want) / std::fabs(want));
        }
        return worst;
    }
};

TEST(SimRobotLoops, BootsOnTheBoardDefaultsAndAnswersOverTheRadio) {
    CHECK(robot->boot().configured);
    CHECK(robot->boot().params == rd::fw::ParamBoot::Defaults);
    const RobotCommand idle = drive(0.0f);
    run_ms(500, &idle);
    CHECK(robot->firmware().link().ok());
    CHECK(host->telemetry.size() >= 4);  // every 100 ms
    LONGS_EQUAL(kRobotId, host->telemetry.back().robot_id);
    LONGS_EQUAL(kTeam, host->telemetry.back().team_id);
    LONGS_EQUAL(1 + kRobotId, host->telemetry_sources.back());  // RBN carries the robot modem's address
    LONGS_EQUAL(0, host->undecoded);
    // The broadcast command frames were each answered P1 then P0.
    CHECK(host->replies.size() >= 2);
    CHECK(host->replies[0].accepted && host->replies[0].code == 1);
    CHECK(host->replies[1].accepted && host->replies[1].code == 0);
    LONGS_EQUAL(0, robot->firmware().link().status().counters.modem_refused);
    LONGS_EQUAL(0, robot->modem().stats().ignored_busy);  // the firmware waits for P0
}

TEST(SimRobotLoops, WheelSpeedsFollowTheFirmwaresSetpointsWithItsDefaultGains) {
    // 1.2 m/s forward (a robot's pace in STOP, whose limit is 1.5 m/s): the firmware ramps
    // its setpoint at 3 m/s^2 (400 ms) and its wheel PI loops (kp 0.015, ki 0.4 per motor
    // rad/s) drive the loaded motors (R J / k^2 with the body's share of inertia: about
    // 0.13 s). They follow the ramp closely enough that the speed overshoots by a few
    // percent and settles within 2 % in under 0.1 s.
    const StepResponse r = step_response(drive(1.2f));
    std::printf("\n  wheel step, default gains: overshoot %.1f %%, within 5 %% %d ms and 2 %% %d ms after the ramp\n",
                100.0 * r.overshoot, r.settled_5_ms, r.settled_2_ms);
    CHECK(r.settled_5_ms >= 0 && r.settled_5_ms <= 30);
    CHECK(r.settled_2_ms >= 0 && r.settled_2_ms <= 100);
    CHECK(r.overshoot < 0.05f);
    DOUBLES_EQUAL(1.2, robot->body_velocity().vx_mps, 0.02);
    DOUBLES_EQUAL(0.0, robot->body_velocity().vy_mps, 0.02);
}

TEST(SimRobotLoops, RetunedWheelGainsWrittenOverTheRadioShowInTheMotion) {
    // A PID change shows up in the robot's motion: wheel.kp 0.0008 and wheel.ki 0.02 (ids
    // 0x0310, 0x0311; gains tuned on a light 20 ms plant) let the wheels lag the ramp, the
    // integral winds up, and the robot runs about 20 % over its 1.2 m/s for 0.4 s.
    write_param(0x0310, 0.0008f);
    write_param(0x0311, 0.02f);
    run_ms(100);
    LONGS_EQUAL(2, host->values.size());
    const StepResponse r = step_response(drive(1.2f));
    std::printf(
        "\n  wheel step, kp 0.0008 ki 0.02: overshoot %.1f %%, within 5 %% %d ms and 2 %% %d ms after the ramp\n",
        100.0 * r.overshoot, r.settled_5_ms, r.settled_2_ms);
    CHECK(r.overshoot > 0.15f);
    CHECK(r.settled_5_ms > 250);
    DOUBLES_EQUAL(1.2, robot->body_velocity().vx_mps, 0.02);
}

TEST(SimRobotLoops, FailsafeStopsTheRobotAfterLinkLossInModelTime) {
    // From 2 m/s the host goes silent: the link is lost 250 ms after the last command the
    // robot accepted (failsafe timeout) and the firmware brakes at 4 m/s^2, so the wheels'
    // setpoint reaches zero 0.25 + 2 / 4 = 0.75 s after it; the body, whose wheels' loops
    // follow the braking ramp within a few percent, stands still within 25 ms of that.
    const RobotCommand go = drive(2.0f);
    Nanos accepted_at = 0;
    std::uint32_t accepted = 0;
    Nanos sent_at = 0;
    for (int ms = 0; ms < 1500; ++ms) {
        if (fleet.now() % 16'000'000 == 0) sent_at = fleet.now();
        run_ms(1, &go);
        if (robot->firmware().link().status().counters.accepted != accepted) {
            accepted = robot->firmware().link().status().counters.accepted;
            accepted_at = fleet.now();
        }
    }
    DOUBLES_EQUAL(2.0, robot->body_velocity().vx_mps, 0.05);
    int lost_ms = -1;
    int zero_setpoint_ms = -1;
    int stopped_ms = -1;
    for (int ms = 0; ms < 1500 && (stopped_ms < 0 || zero_setpoint_ms < 0); ++ms) {
        run_ms(1);
        const int since = static_cast<int>((fleet.now() - accepted_at) / 1'000'000);
        if (lost_ms < 0 && !robot->firmware().link().ok()) lost_ms = since;
        if (zero_setpoint_ms < 0 && robot->firmware().motion().status().setpoint.vx_mps == 0.0f)
            zero_setpoint_ms = since;
        if (stopped_ms < 0 && std::fabs(robot->body_velocity().vx_mps) < 0.01f) stopped_ms = since;
    }
    std::printf(
        "\n  failsafe: link lost %d ms, setpoint zero %d ms, robot stopped %d ms after the last command accepted"
        " (hand: 250, 750); host to robot %d ms\n",
        lost_ms, zero_setpoint_ms, stopped_ms, static_cast<int>((accepted_at - sent_at) / 1'000'000));
    LONGS_EQUAL(250, lost_ms);
    CHECK(zero_setpoint_ms >= 749 && zero_setpoint_ms <= 751);
    CHECK(std::abs(stopped_ms - 750) <= 25);
    CHECK((host->telemetry.back().faults & fault_bit(RobotFault::LinkLost)) != 0);
}

TEST(SimRobotLoops, CapacitorVoltageRisesInTelemetryWhenCharging) {
    const RobotCommand charge = drive(0.0f, true);
    run_ms(2500, &charge);
    float previous = -1.0f;
    std::size_t rising = 0;
    for (const auto& t : host->telemetry)
        if (t.capacitor_V > previous + 0.5f) {
            ++rising;
            previous = t.capacitor_V;
        }
    CHECK(rising >= 15);  // 2.1 s of charging at 10 telemetry frames a second
    DOUBLES_EQUAL(200.0, host->telemetry.back().capacitor_V, 2.0);
    CHECK(host->telemetry.back().kicker_state == rd::codec::KickerState::Ready);
}

TEST(SimRobotLoops, ABenchKickThroughTheFirmwaresCalibrationKicksTheBallAt3mps) {
    robot->place_ball(ball_in_mouth());
    const RobotCommand charge = drive(0.0f, true);
    run_ms(2500, &charge);
    rd::codec::BenchKick k{};
    k.team_id = kTeam;
    k.sequence = 9;
    k.robot_id = kRobotId;
    k.speed_mps = 3.0f;
    std::vector<std::uint8_t> frame(rd::codec::kBenchKickFrameBytes);
    (void)rd::codec::encode_bench_kick(k, frame);
    host->send(frame, static_cast<std::uint16_t>(1 + kRobotId));
    run_ms(50, &charge);
    LONGS_EQUAL(1, robot->kicks().size());
    const KickEvent& e = robot->kicks()[0];
    CHECK(e.ball);
    // The firmware's calibration (0.3 + 0.35 v + 0.02 v^2 ms: 1.53 ms) against the model's.
    DOUBLES_EQUAL(3.0, e.speed_mps, 0.3);
    DOUBLES_EQUAL(1.53e-3, e.pulse_s, 1e-5);
    CHECK_FALSE(robot->ball().present);  // stand-alone: the ball has flown
}

TEST(SimRobotLoops, AnArmedKickFiresWhenTheIrSeesTheBall) {
    RobotCommand armed = drive(0.0f, true);
    armed.kick = {rd::codec::KickKind::Straight, 4.0f, rd::codec::KickTrigger::WhenBallSensed, 2.0f};
    run_ms(2300, &armed);
    CHECK(robot->kicks().empty());
    robot->place_ball(ball_in_mouth());
    run_ms(30, &armed);
    LONGS_EQUAL(1, robot->kicks().size());
    CHECK(robot->kicks()[0].ball);
}

TEST(SimRobotLoops, ABoosterThatDoesNotChargeIsSeenByTheFirmware) {
    CHECK(apply_fault(*parse_fault("booster-not-charging").fault, *robot));
    const RobotCommand charge = drive(0.0f, true);
    run_ms(1200, &charge);  // the firmware's no-rise window is 1 s
    CHECK((host->telemetry.back().faults & fault_bit(RobotFault::NoVoltageRise)) != 0);
    CHECK(host->telemetry.back().capacitor_V < 1.0f);
}

TEST(SimRobotLoops, AStalledMotorIsSeenByTheFirmware) {
    CHECK(apply_fault(*parse_fault("motor-stalled=1").fault, *robot));
    const RobotCommand go = drive(1.0f);
    run_ms(800, &go);  // the firmware's stall timeout is 500 ms
    CHECK((host->telemetry.back().faults & fault_bit(RobotFault::WheelMotorFault)) != 0);
    LONGS_EQUAL(0x2, robot->firmware().motion().status().stalled_wheels);
}

TEST(SimRobotLoops, LinkNoiseShowsInTheLinkCounters) {
    apply_fault(*parse_fault("link-noise=0.3").fault, fleet.air());
    const RobotCommand idle = drive(0.0f);
    run_ms(3000, &idle);
    const auto& link = robot->firmware().link().status();
    CHECK(link.counters.bad_crc + link.counters.modem_errors > 0);
    CHECK(link.quality < 0.95f);
    CHECK(fleet.air().stats().copies_lost > 0);
    CHECK(robot->firmware().link().ok());  // enough gets through
}

TEST(SimRobotLoops, TheSameSeedAndInputsGiveTheSameRunBitForBit) {
    // Two fleets, the same robots, seeds and commands: every sensor's noise, the channel
    // and so every telemetry frame and the pose come out the same.
    const auto run = [](std::uint64_t seed) {
        SimFleet f;
        SimRobotConfig c = robot_config();
        c.seed = seed;
        SimRobot& r = f.add_robot(c);
        test::HostRadio h(f.add_host_modem({}));
        f.power_on();
        RobotCommand go = drive(1.5f, true);
        go.omega_radps = 1.0f;
        std::vector<float> signal;  // the IR receiver's, noisy
        for (int ms = 0; ms < 2000; ++ms) {
            if (f.now() % 16'000'000 == 0) h.send_command(kTeam, go);
            h.service(f.now());
            f.step_ms(1);
            signal.push_back(r.firmware().ball_sense().status().signal_counts[0]);
        }
        struct Outcome {
            Pose pose;
            std::vector<float> capacitor;
            std::vector<float> signal;
        } out{r.pose(), {}, signal};
        for (const auto& t : h.telemetry) out.capacitor.push_back(t.capacitor_V);
        return out;
    };
    const auto a = run(7);
    const auto b = run(7);
    const auto c = run(8);
    CHECK(a.pose.x_m == b.pose.x_m && a.pose.y_m == b.pose.y_m && a.pose.theta_rad == b.pose.theta_rad);
    CHECK(a.capacitor == b.capacitor && a.signal == b.signal);
    CHECK(a.capacitor.size() > 15);
    // The seed does reach the noise: the IR receivers' (the wheel loops reject the ADC's
    // half-count noise, so the pose need not differ).
    CHECK(a.signal != c.signal);
}

TEST_GROUP(SimRobotFlash) {
    std::string path;
    void setup() override {
        path =
            (std::filesystem::temp_directory_path() / ("rd-sim-flash-" + std::to_string(::getpid()) + ".bin")).string();
        std::filesystem::remove(path);
    }
    void teardown() override { std::filesystem::remove(path); }
};

TEST(SimRobotFlash, ARestartedRobotRemembersAParameterWrite) {
    {
        SimFleet fleet;
        SimRobot& robot = fleet.add_robot(robot_config(kRobotId, path));
        test::HostRadio host(fleet.add_host_modem({}));
        fleet.power_on();
        LONGS_EQUAL(static_cast<int>(FlashFile::Created), static_cast<int>(robot.boot().flash));
        rd::codec::ParamWrite w{kTeam, 5, kRobotId, 0x0200, 170.0f};  // kicker.target
        std::vector<std::uint8_t> frame(rd::codec::kParamWriteFrameBytes);
        (void)rd::codec::encode_param_write(w, frame);
        host.send(frame, 1 + kRobotId);
        for (int ms = 0; ms < 600; ++ms) {
            host.service(fleet.now());
            fleet.step_ms(1);
        }
        LONGS_EQUAL(1, host.values.size());
        CHECK(host.values[0].status == rd::codec::ParamStatus::Ok);
        CHECK_FALSE(robot.firmware().params_dirty());  // stored
    }
    SimFleet fleet;
    SimRobot& again = fleet.add_robot(robot_config(kRobotId, path));
    fleet.power_on();
    LONGS_EQUAL(static_cast<int>(FlashFile::Loaded), static_cast<int>(again.boot().flash));
    CHECK(again.boot().params == rd::fw::ParamBoot::Loaded);
    DOUBLES_EQUAL(170.0, again.firmware().config().kicker.target_V, 0.0);
}

TEST(SimRobotFlash, AnUnreadableFileStartsOnDefaultsAndSaysSo) {
    {
        std::FILE* f = std::fopen(path.c_str(), "wb");
        std::fputs("not a flash image", f);
        std::fclose(f);
    }
    SimFleet fleet;
    SimRobot& robot = fleet.add_robot(robot_config(kRobotId, path));
    fleet.power_on();
    LONGS_EQUAL(static_cast<int>(FlashFile::Unreadable), static_cast<int>(robot.boot().flash));
    CHECK(robot.flash().problem().find("RDSIMFL1") != std::string::npos);
    CHECK((robot.boot().faults & fault_bit(RobotFault::ParameterStoreCorrupt)) != 0);
    CHECK(robot.boot().configured);
}
