// What every bench command shares: reaching the robot, keeping it alive, parameter
// exchanges, and saying clearly why a robot does not answer.
#include <fmt/format.h>

#include "rd/bench/bench.hpp"
#include "rd/codec/robot_faults.hpp"

namespace rd::bench {
namespace {

constexpr int kKeepAliveMs = 20;
constexpr int kAnswerMs = 300;  // a parameter reply, before the frame is sent again
constexpr int kTries = 3;

}  // namespace

std::string fault_names(std::uint16_t faults) {
    if (faults == 0) return "none";
    std::string s;
    for (unsigned bit = 0; bit < static_cast<unsigned>(codec::RobotFault::Count); ++bit)
        if ((faults & (1u << bit)) != 0)
            s += (s.empty() ? "" : ", ") + std::string(codec::to_string(static_cast<codec::RobotFault>(bit)));
    return s;
}

std::string status_line(const codec::Telemetry& t, std::uint16_t modem_address, double age_s) {
    std::string ir;
    for (unsigned pair = 0; pair < codec::kIrPairCount; ++pair) ir += (t.ir_pairs_blocked >> pair & 1u) ? '#' : '-';
    return fmt::format(
        "robot {} (modem {:03}): battery {:.1f} V, capacitor {:.0f} V {}, ball {} (IR {}), wheels {:+.1f} {:+.1f} "
        "{:+.1f} {:+.1f} rad/s, link {:.2f}, faults {} ({:.1f} s ago)",
        t.robot_id, modem_address, t.battery_V, t.capacitor_V, codec::to_string(t.kicker_state),
        t.ball_detected ? "held" : "no", ir, t.wheel_speed_radps[0], t.wheel_speed_radps[1], t.wheel_speed_radps[2],
        t.wheel_speed_radps[3], t.link_quality, fault_names(t.faults), age_s);
}

Bench::Bench(radio::Station& station, Output& out, const BenchConfig& config, const std::atomic<bool>& stop)
    : station_(station), out_(out), config_(config), stop_(stop) {}

std::string Bench::who() const { return fmt::format("robot {}", config_.robot); }

double Bench::since_s(std::int64_t t0_ns) const { return static_cast<double>(station_.now_ns() - t0_ns) * 1e-9; }

const codec::Telemetry* Bench::telemetry() const {
    const auto& seen = station_.telemetry(config_.robot);
    return seen ? &seen->telemetry : nullptr;
}

double Bench::age_s() const {
    const auto& seen = station_.telemetry(config_.robot);
    return seen ? since_s(seen->heard.at_ns) : 1e9;
}

void Bench::keep_alive() {
    const std::int64_t now = station_.now_ns();
    if (now - last_command_ns_ < std::int64_t{kKeepAliveMs} * 1'000'000) return;
    last_command_ns_ = now;
    codec::RobotCommand c{};
    c.robot_id = config_.robot;
    c.charge_enable = keep_.charge;
    c.discharge = keep_.discharge;
    (void)station_.command(std::span(&c, 1));
}

bool Bench::run(int ms, const std::function<bool()>& done) {
    keep_alive();
    (void)station_.pump(
        ms, [&] { return stop_.load() || (done && done()); }, [this] { keep_alive(); });
    for (const auto& notice : station_.take_notices()) out_.line("rd bench: " + notice);
    return !stop_.load();
}

bool Bench::reached() {
    const std::int64_t t0 = station_.now_ns();
    const auto seen_before = station_.telemetry(config_.robot) ? station_.telemetry(config_.robot)->count : 0;
    (void)run(static_cast<int>(config_.answer_wait_s * 1000.0), [&] {
        const auto& seen = station_.telemetry(config_.robot);
        return seen && seen->count > seen_before && seen->heard.at_ns >= t0;
    });
    if (telemetry() != nullptr && age_s() < config_.answer_wait_s) return true;
    if (!stop_.load()) out_.line("rd bench: " + explain_silence());
    return false;
}

Exit Bench::unreached() const {
    if (stop_.load()) return Exit::NotDone;
    const auto& r = station_.radio_stats();
    return r.sent > 0 && r.replies_accepted == 0 ? Exit::NoModem : Exit::NoRobot;
}

std::string Bench::explain_silence() const {
    return radio::explain_no_answer(station_, config_.robot, config_.answer_wait_s);
}

Exit Bench::silent() {
    out_.line(fmt::format("rd bench: {} stopped answering (no telemetry for {:.1f} s): {}", who(), age_s(),
                          explain_silence()));
    return Exit::NoRobot;
}

bool Bench::send_frame(std::span<const std::uint8_t> frame) {
    auto sent = station_.send(config_.robot, frame);
    if (!sent) out_.line("rd bench: " + sent.message());
    return sent.ok();
}

Bench::ParamAnswer Bench::param_exchange(std::span<const std::uint8_t> frame, std::uint16_t sequence) {
    for (int attempt = 0; attempt < kTries; ++attempt) {
        if (!send_frame(frame)) return {};
        std::optional<codec::ParamValue> answer;
        if (!run(kAnswerMs, [&] { return (answer = station_.param_value(sequence)).has_value(); })) return {};
        if (answer) return {true, *answer};
    }
    return {};
}

Bench::ParamAnswer Bench::read_param(std::uint16_t id) {
    const std::uint16_t seq = station_.next_sequence();
    std::array<std::uint8_t, codec::kParamReadFrameBytes> frame{};
    const auto e = codec::encode_param_read({station_.team(), seq, config_.robot, id}, frame);
    return param_exchange(std::span<const std::uint8_t>(frame).first(e.size), seq);
}

Bench::ParamAnswer Bench::write_param(std::uint16_t id, float value) {
    const std::uint16_t seq = station_.next_sequence();
    std::array<std::uint8_t, codec::kParamWriteFrameBytes> frame{};
    const auto e = codec::encode_param_write({station_.team(), seq, config_.robot, id, value}, frame);
    return param_exchange(std::span<const std::uint8_t>(frame).first(e.size), seq);
}

}  // namespace rd::bench
