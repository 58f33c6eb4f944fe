// The bench commands: live status and IR, kicks, charging, the dribbler, the wheels.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "rd/bench/bench.hpp"
#include "rd/codec/param_specs.hpp"
#include "rd/codec/robot_faults.hpp"

namespace rd::bench {
namespace {

using codec::KickerState;

constexpr int kRefreshMs = 100;
constexpr double kChargeLimit_s = 8.0;  // the booster charges 0 -> 200 V in about 2 s
constexpr double kKickSeen_s = 0.6;     // a kick shows in the next telemetry frames
constexpr double kDischargeLimit_s = 8.0;
constexpr float kDischarged_V = 30.0f;  // the kicker's "safe" voltage, where it stops
constexpr float kKickDrop_V = 3.0f;     // less than this: no kick
constexpr std::uint16_t kKickerTarget = 0x0200;
constexpr std::uint16_t kDribblerSpeed = 0x000A;
constexpr double kWheelHeldFraction = 0.5;  // a wheel holding less than half its command does not follow

bool ready(KickerState s) { return s == KickerState::Ready; }

}  // namespace

Exit Bench::status() {
    if (!reached()) return unreached();
    const std::int64_t t0 = station_.now_ns();
    std::uint64_t shown = 0;
    while (config_.for_s <= 0.0 || since_s(t0) < config_.for_s) {
        if (!run(kRefreshMs)) break;
        const auto& seen = station_.telemetry(config_.robot);
        if (age_s() > config_.answer_wait_s) return silent();
        if (seen->count == shown) continue;
        shown = seen->count;
        out_.live(status_line(seen->telemetry, seen->heard.address, age_s()));
    }
    out_.line("");
    return Exit::Ok;
}

Exit Bench::ir() {
    if (!reached()) return unreached();
    const std::int64_t t0 = station_.now_ns();
    while (config_.for_s <= 0.0 || since_s(t0) < config_.for_s) {
        if (!run(kRefreshMs)) break;
        if (age_s() > config_.answer_wait_s) return silent();
        const auto& t = *telemetry();
        std::string pairs;
        for (unsigned p = 0; p < codec::kIrPairCount; ++p)
            pairs += fmt::format("{}pair {} {}", p == 0 ? "" : ", ", p,
                                 (t.ir_pairs_blocked >> p & 1u) ? "BLOCKED" : "clear");
        const auto ir_faults =
            static_cast<std::uint16_t>(t.faults & (codec::fault_bit(codec::RobotFault::IrEmitterDead) |
                                                   codec::fault_bit(codec::RobotFault::IrReceiverDead)));
        out_.live(fmt::format("{}: IR {}; ball {}; IR faults {}", who(), pairs,
                              t.ball_detected ? "DETECTED" : "not seen", fault_names(ir_faults)));
    }
    out_.line("");
    return Exit::Ok;
}

Exit Bench::kick(codec::KickKind kind, float speed_mps) {
    const char* what = kind == codec::KickKind::Chip ? "chip" : "straight kick";
    if (!config_.yes) {
        out_.line(fmt::format("rd bench: a {} fires a solenoid: add --yes once the robot is safe to kick", what));
        return Exit::Usage;
    }
    if (!(speed_mps > 0.0f && speed_mps <= 15.0f)) {
        out_.line("rd bench: the kick speed is 0..15 m/s");
        return Exit::Usage;
    }
    if (!reached()) return unreached();
    const auto target = read_param(kKickerTarget);
    if (!target.answered) return silent();
    // Charge until the kicker says ready.
    keep_ = {true, false};
    out_.line(fmt::format("{}: charging to {:.0f} V (kicker.target) from {:.0f} V", who(), target.value.value,
                          telemetry()->capacitor_V));
    const std::int64_t t_charge = station_.now_ns();
    if (!run(static_cast<int>(kChargeLimit_s * 1000), [&] { return ready(telemetry()->kicker_state); }))
        return Exit::NotDone;
    if (age_s() > config_.answer_wait_s) return silent();
    const auto& charged = *telemetry();
    if (!ready(charged.kicker_state)) {
        out_.line(
            fmt::format("rd bench: {} did not charge: {:.0f} V after {:.1f} s, kicker {}, faults {} (booster, "
                        "battery {:.1f} V?)",
                        who(), charged.capacitor_V, kChargeLimit_s, codec::to_string(charged.kicker_state),
                        fault_names(charged.faults), charged.battery_V));
        return Exit::NotDone;
    }
    const float before_V = charged.capacitor_V;
    out_.line(fmt::format("{}: charged: {:.0f} V after {:.2f} s", who(), before_V, since_s(t_charge)));
    // Fire, and watch the capacitor drop.
    std::array<std::uint8_t, codec::kBenchKickFrameBytes> frame{};
    codec::BenchKick k{
        station_.team(), station_.next_sequence(), config_.robot, kind, codec::BenchKickMode::BySpeed, speed_mps, 0.0f};
    const auto e = codec::encode_bench_kick(k, frame);
    if (!send_frame(std::span<const std::uint8_t>(frame).first(e.size))) return Exit::Transport;
    out_.line(fmt::format("{}: {} at {:.2f} m/s", who(), what, speed_mps));
    float lowest_V = before_V;
    const std::int64_t t_fire = station_.now_ns();
    (void)run(static_cast<int>(kKickSeen_s * 1000), [&] {
        lowest_V = std::min(lowest_V, telemetry()->capacitor_V);
        return before_V - lowest_V >= kKickDrop_V && telemetry()->kicker_state != KickerState::Kicking;
    });
    if (before_V - lowest_V < kKickDrop_V) {
        const auto& t = *telemetry();
        out_.line(fmt::format("rd bench: {} did not kick: the capacitor stayed at {:.0f} V (kicker {}, faults {})",
                              who(), t.capacitor_V, codec::to_string(t.kicker_state), fault_names(t.faults)));
        return Exit::NotDone;
    }
    out_.line(fmt::format("{}: fired: capacitor {:.0f} V -> {:.0f} V within {:.2f} s", who(), before_V, lowest_V,
                          since_s(t_fire)));
    const std::int64_t t_recharge = station_.now_ns();
    if (!run(static_cast<int>(kChargeLimit_s * 1000), [&] { return ready(telemetry()->kicker_state); }))
        return Exit::NotDone;
    const auto& after = *telemetry();
    if (!ready(after.kicker_state)) {
        out_.line(fmt::format("rd bench: {} did not recharge: {:.0f} V after {:.1f} s", who(), after.capacitor_V,
                              kChargeLimit_s));
        return Exit::NotDone;
    }
    out_.line(fmt::format("{}: recharged to {:.0f} V in {:.2f} s", who(), after.capacitor_V, since_s(t_recharge)));
    return Exit::Ok;
}

Exit Bench::charge(float volts, double hold_s) {
    const codec::ParamSpec* spec = codec::find_param_spec(kKickerTarget);
    if (!(volts >= 0.0f && volts <= spec->max)) {
        out_.line(fmt::format("rd bench: charge to 0..{:.0f} V", spec->max));
        return Exit::Usage;
    }
    if (!reached()) return unreached();
    const auto target = read_param(kKickerTarget);
    if (!target.answered) return silent();
    if (volts > target.value.value + 1.0f) {
        out_.line(
            fmt::format("rd bench: {} charges to its kicker.target, {:.0f} V; raise it first (param set "
                        "kicker.target {:.0f})",
                        who(), target.value.value, volts));
        return Exit::Usage;
    }
    keep_ = {true, false};
    const std::int64_t t0 = station_.now_ns();
    out_.line(fmt::format("{}: charging from {:.0f} V to {:.0f} V", who(), telemetry()->capacitor_V, volts));
    const auto at_voltage = [&] {
        const auto& t = *telemetry();
        return t.capacitor_V >= volts || ready(t.kicker_state);
    };
    if (!run(static_cast<int>(kChargeLimit_s * 1000), at_voltage)) return Exit::NotDone;
    const auto& t = *telemetry();
    if (!at_voltage()) {
        out_.line(fmt::format("rd bench: {} reached only {:.0f} V in {:.1f} s (kicker {}, faults {})", who(),
                              t.capacitor_V, kChargeLimit_s, codec::to_string(t.kicker_state), fault_names(t.faults)));
        return Exit::NotDone;
    }
    keep_ = {false, false};  // stop charging at the voltage asked; the capacitor holds it
    out_.line(fmt::format("{}: {:.0f} V after {:.2f} s (kicker {})", who(), t.capacitor_V, since_s(t0),
                          codec::to_string(t.kicker_state)));
    if (hold_s > 0.0) {
        (void)run(static_cast<int>(hold_s * 1000));
        out_.line(fmt::format("{}: {:.0f} V after holding {:.1f} s", who(), telemetry()->capacitor_V, hold_s));
    }
    out_.line(fmt::format("{}: it discharges itself once the bench stops talking to it (link failsafe)", who()));
    return Exit::Ok;
}

Exit Bench::discharge() {
    if (!config_.yes) {
        out_.line("rd bench: discharging fires the solenoid in short pulses: add --yes once the robot is safe");
        return Exit::Usage;
    }
    if (!reached()) return unreached();
    keep_ = {false, true};
    const float from_V = telemetry()->capacitor_V;
    const std::int64_t t0 = station_.now_ns();
    if (!run(static_cast<int>(kDischargeLimit_s * 1000), [&] { return telemetry()->capacitor_V <= kDischarged_V; }))
        return Exit::NotDone;
    const auto& t = *telemetry();
    if (t.capacitor_V > kDischarged_V) {
        out_.line(fmt::format("rd bench: {} still holds {:.0f} V after {:.1f} s (kicker {}, faults {})", who(),
                              t.capacitor_V, kDischargeLimit_s, codec::to_string(t.kicker_state),
                              fault_names(t.faults)));
        return Exit::NotDone;
    }
    out_.line(
        fmt::format("{}: discharged from {:.0f} V to {:.0f} V in {:.2f} s", who(), from_V, t.capacitor_V, since_s(t0)));
    return Exit::Ok;
}

Exit Bench::dribble(float speed_radps, double seconds) {
    if (!(seconds > 0.0 && seconds <= 10.0) || !(std::fabs(speed_radps) <= 775.0f)) {
        out_.line("rd bench: dribble at -775..775 rad/s for 0..10 s");
        return Exit::Usage;
    }
    if (!reached()) return unreached();
    std::array<std::uint8_t, codec::kBenchDribbleFrameBytes> frame{};
    const codec::BenchDribble d{station_.team(), station_.next_sequence(), config_.robot, speed_radps,
                                static_cast<float>(seconds)};
    const auto e = codec::encode_bench_dribble(d, frame);
    const float battery_before = telemetry()->battery_V;
    if (!send_frame(std::span<const std::uint8_t>(frame).first(e.size))) return Exit::Transport;
    out_.line(fmt::format("{}: dribbler at {:.0f} rad/s for {:.1f} s", who(), speed_radps, seconds));
    const std::int64_t t0 = station_.now_ns();
    double reached_s = -1.0;
    float peak = 0.0f;
    float last = 0.0f;
    double sum = 0.0;
    int samples = 0;
    while (since_s(t0) < seconds + 0.3) {
        const auto v = read_param(kDribblerSpeed);
        if (!v.answered) return silent();
        const double t = since_s(t0);
        last = v.value.value;
        if (t <= seconds) {
            peak = std::max(peak, std::fabs(last));
            if (reached_s < 0.0 && std::fabs(last) >= 0.9f * std::fabs(speed_radps)) reached_s = t;
            if (t >= seconds / 2) {
                sum += last;
                ++samples;
            }
        }
        if (!run(50)) return Exit::NotDone;
    }
    const double held = samples > 0 ? sum / samples : 0.0;
    const auto& t = *telemetry();
    if (reached_s < 0.0) {
        out_.line(fmt::format("rd bench: {}'s roller reached only {:.0f} rad/s of {:.0f} (faults {})", who(), peak,
                              speed_radps, fault_names(t.faults)));
        return Exit::NotDone;
    }
    out_.line(
        fmt::format("{}: roller at 90% after {:.2f} s, {:.0f} rad/s held (mean of the second half), {:.0f} rad/s "
                    "after the end; battery {:.1f} V -> {:.1f} V",
                    who(), reached_s, held, last, battery_before, t.battery_V));
    return Exit::Ok;
}

Exit Bench::wheels(float speed_radps, double seconds) {
    if (!(seconds >= 0.3 && seconds <= 10.0) || !(std::fabs(speed_radps) > 0.5f && std::fabs(speed_radps) <= 300.0f)) {
        out_.line("rd bench: wheels at 0.5..300 rad/s for 0.3..10 s each");
        return Exit::Usage;
    }
    if (!reached()) return unreached();
    out_.line(
        fmt::format("{}: each wheel in turn at {:.1f} rad/s for {:.1f} s (the robot may move: put it on its "
                    "stand)",
                    who(), speed_radps, seconds));
    // The wheels turn only while the robot takes our command frames; right after another
    // host (the last rd bench) it takes ours only once that one's have timed out.
    if (!run(static_cast<int>(config_.answer_wait_s * 1000.0),
             [&] { return station_.takes_our_commands(config_.robot); })) {
        return Exit::NotDone;
    }
    if (!station_.takes_our_commands(config_.robot)) {
        out_.line(fmt::format("rd bench: {} does not take our commands after {:.1f} s (another host commanding it?)",
                              who(), config_.answer_wait_s));
        return Exit::NotDone;
    }
    bool all_good = true;
    for (std::uint8_t wheel = 0; wheel < codec::kBenchWheelCount; ++wheel) {
        std::array<std::uint8_t, codec::kBenchWheelFrameBytes> frame{};
        const codec::BenchWheel w{station_.team(), station_.next_sequence(),   config_.robot, wheel,
                                  speed_radps,     static_cast<float>(seconds)};
        const auto e = codec::encode_bench_wheel(w, frame);
        if (!send_frame(std::span<const std::uint8_t>(frame).first(e.size))) return Exit::Transport;
        const std::int64_t t0 = station_.now_ns();
        std::uint64_t last_seen = station_.telemetry(config_.robot)->count;
        double reached_s = -1.0;
        double sum = 0.0;
        int samples = 0;
        float others = 0.0f;
        while (since_s(t0) < seconds) {
            if (!run(10)) return Exit::NotDone;
            const auto& seen = *station_.telemetry(config_.robot);
            if (seen.count == last_seen) continue;
            last_seen = seen.count;
            const double t = since_s(t0);
            const float v = seen.telemetry.wheel_speed_radps[wheel];
            if (reached_s < 0.0 && v * speed_radps >= 0.9f * speed_radps * speed_radps) reached_s = t;
            if (t >= seconds / 2) {
                sum += v;
                ++samples;
            }
            for (std::uint8_t o = 0; o < codec::kBenchWheelCount; ++o)
                if (o != wheel) others = std::max(others, std::fabs(seen.telemetry.wheel_speed_radps[o]));
        }
        (void)run(300);  // the wheel stops before the next one starts
        if (age_s() > config_.answer_wait_s) return silent();
        const double held = samples > 0 ? sum / samples : 0.0;
        const bool good = held / speed_radps >= kWheelHeldFraction;
        all_good = all_good && good;
        out_.line(fmt::format(
            "{}: wheel {}: asked {:+.1f} rad/s, {:+.1f} rad/s held ({:.0f}%), {}; the others up "
            "to {:.1f} rad/s",
            who(), wheel, speed_radps, held, 100.0 * held / speed_radps,
            reached_s >= 0.0 ? fmt::format("90% after {:.2f} s", reached_s) : std::string("never reached 90%"),
            others));
    }
    if (!all_good) out_.line(fmt::format("rd bench: {}: a wheel did not follow (motor, gear, encoder?)", who()));
    return all_good ? Exit::Ok : Exit::NotDone;
}

}  // namespace rd::bench
