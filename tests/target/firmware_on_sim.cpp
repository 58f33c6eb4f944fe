// Target test: the whole firmware on the SH2A simulator against the scripted board.
// Drives, charges, dribbles, kicks on ball contact, tunes a parameter and bench-kicks
// over the radio, then loses the link; checks the physics and the failsafe as it
// goes, records a trace through write(1, ...), and exits 0 only if every check passed.
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>

#include "app/wire_types.hpp"
#include "rd/codec/bench_frames.hpp"
#include "scenario.hpp"

namespace {

int failures = 0;

// The ParamValue frame in the last packet the robot sent ("@TBN" ddd lll <frame> CR LF).
bool last_param_value(const rd::sim::Scenario& s, rd::codec::ParamValue& out) {
    constexpr std::size_t kHead = 10;
    if (s.uart.last_packet_size != kHead + rd::codec::kParamValueFrameBytes + 2) return false;
    const auto frame =
        std::span<const std::uint8_t>(s.uart.last_packet).subspan(kHead, rd::codec::kParamValueFrameBytes);
    return rd::codec::decode_param_value(frame, out) == rd::codec::DecodeError::Ok;
}

void check(bool ok, const char* what) {
    if (ok) return;
    ++failures;
    char line[160];
    std::snprintf(line, sizeof line, "FAIL: %s\n", what);
    rd::sim::record(line);
}

void trace(const rd::sim::Scenario& s) {
    const auto& m = s.robot.motion().status();
    char line[160];
    std::snprintf(line, sizeof line, "t=%lums vx_set=%dmm/s vx_meas=%dmm/s cap=%dV kicker=%s link=%s\n",
                  static_cast<unsigned long>(s.clock.now_us_const() / 1000u),
                  static_cast<int>(m.setpoint.vx_mps * 1000.0f), static_cast<int>(m.measured.vx_mps * 1000.0f),
                  static_cast<int>(s.kicker_hw.capacitor_V),
                  rd::codec::to_string(rd::fw::to_wire(s.robot.kicker().status().state)),
                  rd::fw::to_string(s.robot.link().status().state));
    rd::sim::record(line);
}

}  // namespace

int main() {
    // A local, not a global: newlib's SH crt0 calls main without running constructors.
    rd::sim::SimParamFlash flash;
    rd::sim::Scenario s(flash);
    s.uart.capture = true;
    check(s.configure(), "robot configures");
    rd::codec::RobotCommand drive{};
    drive.vx_mps = 1.0f;
    drive.dribbler_radps = 300.0f;
    drive.charge_enable = true;

    unsigned ticks = 0;
    for (int ms = 0; ms < 3000; ++ms, ++ticks) {
        if (ms % 16 == 0) s.send(drive);
        check(s.tick(), "every tick on time");
        if (ms % 500 == 0) trace(s);
    }
    const auto& motion = s.robot.motion().status();
    check(std::fabs(motion.measured.vx_mps - 1.0f) < 0.03f, "drives at 1 m/s");
    check(std::fabs(motion.measured.vy_mps) < 0.03f, "no sideways drift");
    check(std::fabs(s.robot.dribbler().status().speed_radps - 300.0f) < 10.0f, "dribbler at 300 rad/s");
    check(s.kicker_hw.capacitor_V > 195.0f && s.kicker_hw.capacitor_V <= 200.5f, "capacitor charged to 200 V");
    check(s.robot.kicker().status().state == rd::fw::KickerState::Ready, "kicker ready");

    rd::codec::RobotCommand arm = drive;
    arm.kick = {rd::codec::KickKind::Straight, 6.0f, rd::codec::KickTrigger::WhenBallSensed, 1.0f};
    s.send(arm);
    for (int ms = 0; ms < 300; ++ms, ++ticks) {
        if (ms > 0 && ms % 16 == 0) s.send(drive);
        if (ms == 100) s.ir.ball_in_mouth = true;
        check(s.tick(), "every tick on time");
    }
    check(s.kicker_hw.kicks == 1, "one kick when the ball arrived");
    check(s.kicker_hw.last_width_us == 3120, "pulse from the calibration (0.3 + 0.35·6 + 0.02·36 ms)");
    trace(s);

    // Parameters over the radio: a write (big-endian IEEE 754 on the SH2A too) and its reply.
    s.ir.ball_in_mouth = false;
    std::array<std::uint8_t, 32> frame{};
    std::uint16_t bench_sequence = 0;
    const rd::codec::ParamWrite write{1, ++bench_sequence, 4, 0x0200, 180.0f};  // kicker.target
    auto encoded = rd::codec::encode_param_write(write, frame);
    s.send_frame(std::span<const std::uint8_t>(frame).first(encoded.size));
    check(s.tick(), "every tick on time");
    ++ticks;
    rd::codec::ParamValue reply{};
    check(last_param_value(s, reply), "a ParamValue reply went out");
    check(reply.robot_id == 4 && reply.parameter_id == 0x0200 && reply.status == rd::codec::ParamStatus::Ok &&
              reply.value == 180.0f && reply.sequence == bench_sequence,
          "the reply says kicker.target = 180 V, ok");
    check(s.robot.kicker().status().target_V == 180.0f, "the kicker's target is 180 V");
    check(s.boot == rd::fw::ParamBoot::Defaults, "a new robot starts on the built-in parameters");
    check(s.robot.persisted_changes() == 1, "one persisted change for the store");
    const rd::codec::ParamRead read{1, ++bench_sequence, 4, 0x0211};  // kick.straight.c1
    encoded = rd::codec::encode_param_read(read, frame);
    s.send_frame(std::span<const std::uint8_t>(frame).first(encoded.size));
    check(s.tick(), "every tick on time");
    ++ticks;
    check(last_param_value(s, reply) && std::bit_cast<std::uint32_t>(reply.value) == 0x3EB33333u,
          "kick.straight.c1 reads back as 0.35f, bit for bit");

    // A bench kick by pulse width once the capacitor is back at (the new) 180 V.
    for (int ms = 0; ms < 2500; ++ms, ++ticks) {
        if (ms % 16 == 0) s.send(drive);
        check(s.tick(), "every tick on time");
    }
    check(s.kicker_hw.capacitor_V > 175.0f && s.kicker_hw.capacitor_V <= 180.5f, "recharged to 180 V");
    rd::codec::BenchKick kick{};
    kick.team_id = 1;
    kick.sequence = ++bench_sequence;
    kick.robot_id = 4;
    kick.mode = rd::codec::BenchKickMode::ByPulseWidth;
    kick.pulse_width_s = 0.0015f;
    encoded = rd::codec::encode_bench_kick(kick, frame);
    s.send_frame(std::span<const std::uint8_t>(frame).first(encoded.size));
    s.send_frame(std::span<const std::uint8_t>(frame).first(encoded.size));  // and its resend
    for (int ms = 0; ms < 200; ++ms, ++ticks) {
        if (ms > 0 && ms % 16 == 0) s.send(drive);
        check(s.tick(), "every tick on time");
    }
    check(s.kicker_hw.kicks == 2, "the bench kick fired once");
    check(s.kicker_hw.last_width_us == 1500, "with exactly the asked 1500 us");
    check(s.robot.link().status().counters.duplicates == 1, "the resend was recognised");
    trace(s);

    // The host goes silent: the failsafe must stop the robot.
    const auto last_command_us = s.clock.now_us_const() + 1000u;
    s.send(drive);
    rd::hal::Micros lost_us = 0;
    rd::hal::Micros zero_us = 0;
    for (int ms = 0; ms < 1500; ++ms, ++ticks) {
        check(s.tick(), "every tick on time");
        const auto now = s.clock.now_us_const();
        if (lost_us == 0 && !s.robot.link().ok()) lost_us = now;
        bool zero = true;
        for (float w : motion.wheel_setpoint_radps) zero = zero && w == 0.0f;
        if (zero_us == 0 && zero) zero_us = now;
    }
    const auto lost_ms = (lost_us - last_command_us) / 1000u;
    const auto zero_ms = (zero_us - last_command_us) / 1000u;
    check(lost_ms == 250, "link lost 250 ms after the last command");
    check(zero_ms >= 499 && zero_ms <= 501, "wheels commanded to zero 250 ms later (1 m/s at 4 m/s^2)");
    check(s.robot.kicker().status().state == rd::fw::KickerState::Discharging, "kicker discharging");
    check(s.kicker_hw.capacitor_V < 30.0f, "capacitor discharged");
    check(s.kicker_hw.charge_during_pulse == 0, "never charging during a pulse");
    check(s.watchdog.feeds == ticks + 2, "watchdog fed every tick (and around the start-up's parameter load)");
    trace(s);

    // The write was stored in the parameter flash: a restarted robot comes up with it.
    const auto& journal = s.robot.param_keeper().journal();
    check(journal.counters.stores_committed == 1 && !s.robot.params_dirty(), "the change was stored once");
    check(flash.erases() == 1 && flash.programs() == 26, "one erase, one 26-unit record (10 + 192 bytes)");
    rd::sim::Scenario restarted(flash);
    check(restarted.configure(), "the restarted robot configures");
    check(restarted.boot == rd::fw::ParamBoot::Loaded, "it loads the stored parameters");
    check(restarted.robot.config().kicker.target_V == 180.0f, "with kicker.target = 180 V");
    check(restarted.robot.config().link.robot_id == 4, "and its own robot id");

    char line[200];
    std::snprintf(line, sizeof line,
                  "failsafe: link lost %lu ms, wheels commanded to zero %lu ms after the last command; "
                  "%u ticks, %lu telemetry packets, %u failures\n",
                  static_cast<unsigned long>(lost_ms), static_cast<unsigned long>(zero_ms), ticks,
                  static_cast<unsigned long>(s.uart.packets_sent), static_cast<unsigned>(failures));
    rd::sim::record(line);
    return failures == 0 ? 0 : 1;
}
