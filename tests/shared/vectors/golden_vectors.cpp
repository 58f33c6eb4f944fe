#include "golden_vectors.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>

#include "flash_vectors.hpp"
#include "rd/codec/bench_frames.hpp"
#include "rd/codec/command_frame.hpp"
#include "rd/codec/crc16.hpp"
#include "rd/codec/futaba_modem.hpp"
#include "rd/codec/telemetry_frame.hpp"
#include "text.hpp"
#include "vector_fields.hpp"

namespace rd::testing {
namespace {

using namespace vectors;

struct NamedModemEncodeError {
    sv name;
    ModemEncodeError error;
};
constexpr NamedModemEncodeError kModemEncodeErrors[] = {
    {"bad-address", ModemEncodeError::BadAddress},
    {"empty-message", ModemEncodeError::EmptyMessage},
    {"message-too-long", ModemEncodeError::MessageTooLong},
    {"buffer-too-small", ModemEncodeError::BufferTooSmall},
};
constexpr sv kModemRxErrorNames[] = {"bad-digit",          "bad-length", "bad-source",
                                     "missing-terminator", "truncated",  "rejected"};
static_assert(std::size(kModemRxErrorNames) == static_cast<std::size_t>(ModemRxError::Count));

constexpr sv kKickKindNames[] = {"none", "straight", "chip"};
constexpr sv kTriggerNames[] = {"now", "sensed"};
constexpr sv kKickerStateNames[] = {"idle",    "charging", "ready",       "armed",
                                    "kicking", "cooldown", "discharging", "fault"};
constexpr sv kBenchModeNames[] = {"speed", "pulse"};
constexpr sv kParamStatusNames[] = {"ok", "unknown-parameter", "read-only", "out-of-range", "storage-error"};

// --- one adapter per frame type: parse fields, encode, decode, digest ---

struct CommandAdapter {
    using Frame = CommandFrame;
    static bool parse(sv body, Frame& f, Fields& frame_fields) {
        // frame keys, then robots separated by '|'
        Tokens tokens(body);
        sv token;
        Fields* current = &frame_fields;
        std::array<Fields, kMaxRobotsPerCommand + 1> robots{};
        std::size_t robot_count = 0;
        while (tokens.next(token)) {
            if (token == "|") {
                if (robot_count == robots.size()) return false;
                current = &robots[robot_count++];
                continue;
            }
            current->add(token);
        }
        f.team_id = static_cast<std::uint8_t>(frame_fields.u("team", 0));
        f.sequence = static_cast<std::uint16_t>(frame_fields.u("seq", 0));
        f.robot_count = static_cast<std::uint8_t>(frame_fields.u("count", static_cast<std::uint32_t>(robot_count)));
        for (std::size_t i = 0; i < robot_count && i < kMaxRobotsPerCommand; ++i) {
            Fields& r = robots[i];
            RobotCommand& c = f.robots[i];
            c.robot_id = static_cast<std::uint8_t>(r.u("id", 0));
            c.vx_mps = r.f("vx", 0.0f);
            c.vy_mps = r.f("vy", 0.0f);
            c.omega_radps = r.f("w", 0.0f);
            c.dribbler_radps = r.f("drib", 0.0f);
            c.kick.kind = r.e("kick", KickKind::None, kKickKindNames);
            c.kick.speed_mps = r.f("ks", 0.0f);
            c.kick.trigger = r.e("trig", KickTrigger::Now, kTriggerNames);
            c.kick.arm_timeout_s = r.f("arm", 0.25f);
            c.charge_enable = r.u("charge", 0) != 0;
            c.discharge = r.u("discharge", 0) != 0;
            if (r.bad) return false;
        }
        return !frame_fields.bad;
    }
    static EncodeResult encode(const Frame& f, std::span<std::uint8_t> out) { return encode_command(f, out); }
    static DecodeError decode(std::span<const std::uint8_t> in, Frame& f) { return decode_command(in, f); }
    static void digest(const Frame& f, Digest& d) {
        d.u(f.team_id);
        d.u(f.sequence);
        d.u(f.robot_count);
        for (const RobotCommand& c : f.active()) {
            d.u(c.robot_id);
            d.f(c.vx_mps);
            d.f(c.vy_mps);
            d.f(c.omega_radps);
            d.f(c.dribbler_radps);
            d.u(static_cast<std::uint32_t>(c.kick.kind));
            d.f(c.kick.speed_mps);
            d.u(static_cast<std::uint32_t>(c.kick.trigger));
            d.f(c.kick.arm_timeout_s);
            d.u(c.charge_enable);
            d.u(c.discharge);
        }
    }
};

struct TelemetryAdapter {
    using Frame = Telemetry;
    static bool parse(sv body, Frame& t, Fields& x) {
        x = fields_of(body);
        read_addressing(x, t);
        t.battery_V = x.f("bat", 0.0f);
        t.capacitor_V = x.f("cap", 0.0f);
        t.ir_pairs_blocked = static_cast<std::uint8_t>(x.u("ir", 0));
        t.ball_detected = x.u("ball", 0) != 0;
        t.kicker_state = x.e("kicker", KickerState::Idle, kKickerStateNames);
        t.wheel_speed_radps = {x.f("w0", 0.0f), x.f("w1", 0.0f), x.f("w2", 0.0f), x.f("w3", 0.0f)};
        t.faults = static_cast<std::uint16_t>(x.u("faults", 0));
        t.last_command_sequence = static_cast<std::uint16_t>(x.u("lastseq", 0));
        t.link_quality = x.f("link", 0.0f);
        return !x.bad;
    }
    static EncodeResult encode(const Frame& f, std::span<std::uint8_t> out) { return encode_telemetry(f, out); }
    static DecodeError decode(std::span<const std::uint8_t> in, Frame& f) { return decode_telemetry(in, f); }
    static void digest(const Frame& t, Digest& d) {
        digest_addressing(t, d);
        d.f(t.battery_V);
        d.f(t.capacitor_V);
        d.u(t.ir_pairs_blocked);
        d.u(t.ball_detected);
        d.u(static_cast<std::uint32_t>(t.kicker_state));
        for (const float w : t.wheel_speed_radps) d.f(w);
        d.u(t.faults);
        d.u(t.last_command_sequence);
        d.f(t.link_quality);
    }
};

struct BenchKickAdapter {
    using Frame = BenchKick;
    static bool parse(sv body, Frame& f, Fields& x) {
        x = fields_of(body);
        read_addressing(x, f);
        f.kind = x.e("kind", KickKind::Straight, kKickKindNames);
        f.mode = x.e("mode", BenchKickMode::BySpeed, kBenchModeNames);
        f.speed_mps = x.f("speed", 0.0f);
        f.pulse_width_s = x.f("pulse", 0.0f);
        return !x.bad;
    }
    static EncodeResult encode(const Frame& f, std::span<std::uint8_t> out) { return encode_bench_kick(f, out); }
    static DecodeError decode(std::span<const std::uint8_t> in, Frame& f) { return decode_bench_kick(in, f); }
    static void digest(const Frame& f, Digest& d) {
        digest_addressing(f, d);
        d.u(static_cast<std::uint32_t>(f.kind));
        d.u(static_cast<std::uint32_t>(f.mode));
        d.f(f.speed_mps);
        d.f(f.pulse_width_s);
    }
};

struct BenchDribbleAdapter {
    using Frame = BenchDribble;
    static bool parse(sv body, Frame& f, Fields& x) {
        x = fields_of(body);
        read_addressing(x, f);
        f.roller_speed_radps = x.f("speed", 0.0f);
        f.duration_s = x.f("duration", 0.0f);
        return !x.bad;
    }
    static EncodeResult encode(const Frame& f, std::span<std::uint8_t> out) { return encode_bench_dribble(f, out); }
    static DecodeError decode(std::span<const std::uint8_t> in, Frame& f) { return decode_bench_dribble(in, f); }
    static void digest(const Frame& f, Digest& d) {
        digest_addressing(f, d);
        d.f(f.roller_speed_radps);
        d.f(f.duration_s);
    }
};

struct ParamReadAdapter {
    using Frame = ParamRead;
    static bool parse(sv body, Frame& f, Fields& x) {
        x = fields_of(body);
        read_addressing(x, f);
        f.parameter_id = static_cast<std::uint16_t>(x.u("param", 0));
        return !x.bad;
    }
    static EncodeResult encode(const Frame& f, std::span<std::uint8_t> out) { return encode_param_read(f, out); }
    static DecodeError decode(std::span<const std::uint8_t> in, Frame& f) { return decode_param_read(in, f); }
    static void digest(const Frame& f, Digest& d) {
        digest_addressing(f, d);
        d.u(f.parameter_id);
    }
};

struct ParamWriteAdapter {
    using Frame = ParamWrite;
    static bool parse(sv body, Frame& f, Fields& x) {
        x = fields_of(body);
        read_addressing(x, f);
        f.parameter_id = static_cast<std::uint16_t>(x.u("param", 0));
        f.value = x.f("value", 0.0f);
        return !x.bad;
    }
    static EncodeResult encode(const Frame& f, std::span<std::uint8_t> out) { return encode_param_write(f, out); }
    static DecodeError decode(std::span<const std::uint8_t> in, Frame& f) { return decode_param_write(in, f); }
    static void digest(const Frame& f, Digest& d) {
        digest_addressing(f, d);
        d.u(f.parameter_id);
        d.f(f.value);
    }
};

struct ParamValueAdapter {
    using Frame = ParamValue;
    static bool parse(sv body, Frame& f, Fields& x) {
        x = fields_of(body);
        read_addressing(x, f);
        f.parameter_id = static_cast<std::uint16_t>(x.u("param", 0));
        f.status = x.e("status", ParamStatus::Ok, kParamStatusNames);
        f.value = x.f("value", 0.0f);
        return !x.bad;
    }
    static EncodeResult encode(const Frame& f, std::span<std::uint8_t> out) { return encode_param_value(f, out); }
    static DecodeError decode(std::span<const std::uint8_t> in, Frame& f) { return decode_param_value(in, f); }
    static void digest(const Frame& f, Digest& d) {
        digest_addressing(f, d);
        d.u(f.parameter_id);
        d.u(static_cast<std::uint32_t>(f.status));
        d.f(f.value);
    }
};

struct BenchWheelAdapter {
    using Frame = BenchWheel;
    static bool parse(sv body, Frame& f, Fields& x) {
        x = fields_of(body);
        read_addressing(x, f);
        f.wheel = static_cast<std::uint8_t>(x.u("wheel", 0));
        f.speed_radps = x.f("speed", 0.0f);
        f.duration_s = x.f("duration", 0.0f);
        return !x.bad;
    }
    static EncodeResult encode(const Frame& f, std::span<std::uint8_t> out) { return encode_bench_wheel(f, out); }
    static DecodeError decode(std::span<const std::uint8_t> in, Frame& f) { return decode_bench_wheel(in, f); }
    static void digest(const Frame& f, Digest& d) {
        digest_addressing(f, d);
        d.u(f.wheel);
        d.f(f.speed_radps);
        d.f(f.duration_s);
    }
};

bool check_decode_error(const Line& line, Text& report) {
    Tokens tokens(line.body);
    sv decoder;
    if (!tokens.next(decoder)) return false;
    Bytes in{};
    std::size_t len = 0;
    sv token;
    while (tokens.next(token)) {
        if (!parse_bytes(token, in, len)) {
            report << " malformed-vector";
            return false;
        }
    }
    const auto bytes = std::span<const std::uint8_t>(in).first(len);
    DecodeError got = DecodeError::Ok;
    if (decoder == "command") {
        CommandFrame f;
        got = decode_command(bytes, f);
    } else if (decoder == "telemetry") {
        Telemetry f;
        got = decode_telemetry(bytes, f);
    } else if (decoder == "bench-kick") {
        BenchKick f;
        got = decode_bench_kick(bytes, f);
    } else if (decoder == "bench-dribble") {
        BenchDribble f;
        got = decode_bench_dribble(bytes, f);
    } else if (decoder == "param-read") {
        ParamRead f;
        got = decode_param_read(bytes, f);
    } else if (decoder == "param-write") {
        ParamWrite f;
        got = decode_param_write(bytes, f);
    } else if (decoder == "param-value") {
        ParamValue f;
        got = decode_param_value(bytes, f);
    } else if (decoder == "bench-wheel") {
        BenchWheel f;
        got = decode_bench_wheel(bytes, f);
    } else if (!decode_with_flash_decoder(decoder, bytes, got)) {
        report << " unknown-decoder";
        return false;
    }
    report << " error=" << to_string(got);
    for (const NamedDecodeError& e : kDecodeErrors) {
        if (e.name == trim(line.expected)) return got == e.error;
    }
    report << " unknown-error-name";
    return false;
}

bool check_modem_tx(const Line& line, Text& report) {
    Tokens tokens(line.body);
    ModemConfig config;
    std::uint32_t destination = 0;
    Bytes message{};
    std::size_t len = 0;
    sv token;
    while (tokens.next(token)) {
        std::uint32_t v = 0;
        if (token.starts_with("dest=") && parse_uint(token.substr(5), v)) {
            destination = v;
            continue;
        }
        if (token.starts_with("max=") && parse_uint(token.substr(4), v)) {
            config.max_message_bytes = static_cast<std::uint16_t>(v);
            continue;
        }
        if (token.starts_with("maxdest=") && parse_uint(token.substr(8), v)) {
            config.max_destination = static_cast<std::uint16_t>(v);
            continue;
        }
        if (!parse_bytes(token, message, len)) {
            report << " malformed-vector";
            return false;
        }
    }
    Bytes out{};
    const ModemEncodeResult r = encode_tbn(config, static_cast<std::uint16_t>(destination),
                                           std::span<const std::uint8_t>(message).first(len), out);
    if (!line.expected.empty() && line.expected.front() == '!') {
        report << " error=" << to_string(r.error);
        for (const NamedModemEncodeError& e : kModemEncodeErrors) {
            if (e.name == line.expected.substr(1)) return r.error == e.error;
        }
        return false;
    }
    Bytes golden{};
    std::size_t golden_len = 0;
    if (!parse_byte_tokens(line.expected, golden, golden_len)) {
        report << " malformed-expected";
        return false;
    }
    report << " bytes=";
    report.hex_bytes(std::span(out).first(r.size));
    return r.error == ModemEncodeError::Ok && r.size == golden_len &&
           std::equal(golden.begin(), golden.begin() + static_cast<std::ptrdiff_t>(golden_len), out.begin());
}

class EventRecorder final : public ModemSink {
   public:
    bool on_packet(std::uint16_t source, std::span<const std::uint8_t> message) override {
        separate();
        events_ << "packet:";
        events_.dec(source) << ':';
        events_.hex_bytes(message);
        return true;
    }
    void on_response(ModemResponse response) override {
        separate();
        events_ << "response:" << (response.accepted ? 'P' : 'N') << static_cast<char>('0' + response.code);
    }
    void on_error(ModemRxError error) override {
        separate();
        events_ << "error:" << kModemRxErrorNames[static_cast<std::size_t>(error)];
    }
    [[nodiscard]] sv events() const { return events_.view(); }

   private:
    void separate() {
        if (!events_.view().empty()) events_ << ' ';
    }
    Text events_;
};

bool check_modem_rx(const Line& line, Text& report) {
    ModemConfig config;
    Tokens settings(line.body);
    sv token;
    std::size_t settings_end = 0;
    while (settings.next(token)) {
        std::uint32_t v = 0;
        if (!token.starts_with("max=") || !parse_uint(token.substr(4), v)) break;
        config.max_message_bytes = static_cast<std::uint16_t>(v);
        settings_end = line.body.find(token) + token.size();
    }
    ModemReceiver receiver(config);
    EventRecorder recorder;
    Bytes chunk{};
    Tokens tokens(line.body.substr(settings_end));
    while (tokens.next(token)) {
        if (token == "idle") {
            receiver.line_idle(recorder);
            continue;
        }
        std::size_t len = 0;
        if (!parse_bytes(token, chunk, len)) {
            report << " malformed-vector";
            return false;
        }
        receiver.push(std::span<const std::uint8_t>(chunk).first(len), recorder);
    }
    report << " events=" << recorder.events() << " garbage=";
    report.dec(receiver.stats().garbage_bytes);
    // Compare event by event so spacing in the file does not matter; an expected
    // "garbage=N" token checks the skipped-byte count too.
    Tokens want(line.expected);
    Tokens got(recorder.events());
    sv a, b;
    while (true) {
        bool has_a = want.next(a);
        if (has_a && a.starts_with("garbage=")) {
            std::uint32_t garbage = 0;
            if (!parse_uint(a.substr(8), garbage) || garbage != receiver.stats().garbage_bytes) return false;
            has_a = want.next(a);
        }
        const bool has_b = got.next(b);
        if (!has_a && !has_b) return true;
        if (has_a != has_b || a != b) return false;
    }
}

bool check_crc(const Line& line, Text& report) {
    Bytes in{};
    std::size_t len = 0;
    if (!parse_byte_tokens(line.body, in, len)) {
        report << " malformed-vector";
        return false;
    }
    const std::uint16_t crc = crc16_ccitt_false(std::span<const std::uint8_t>(in).first(len));
    std::uint32_t expected = 0;
    report << " crc=";
    report.hex(crc, 4);
    return parse_uint(trim(line.expected), expected) && expected == crc;
}

bool split_line(sv text, Line& line) {
    const std::size_t arrow = text.find("=>");
    const sv lhs = trim(arrow == sv::npos ? text : text.substr(0, arrow));
    line.expected = arrow == sv::npos ? sv{} : trim(text.substr(arrow + 2));
    Tokens tokens(lhs);
    if (!tokens.next(line.kind) || !tokens.next(line.name)) return false;
    const std::size_t body_start = lhs.find(line.name) + line.name.size();
    line.body = trim(lhs.substr(body_start));
    return true;
}

bool run_line(const Line& line, Text& report) {
    if (line.kind == "command") return check_frame<CommandAdapter>(line, report);
    if (line.kind == "telemetry") return check_frame<TelemetryAdapter>(line, report);
    if (line.kind == "bench-kick") return check_frame<BenchKickAdapter>(line, report);
    if (line.kind == "bench-dribble") return check_frame<BenchDribbleAdapter>(line, report);
    if (line.kind == "param-read") return check_frame<ParamReadAdapter>(line, report);
    if (line.kind == "param-write") return check_frame<ParamWriteAdapter>(line, report);
    if (line.kind == "param-value") return check_frame<ParamValueAdapter>(line, report);
    if (line.kind == "decode-error") return check_decode_error(line, report);
    if (line.kind == "modem-tx") return check_modem_tx(line, report);
    if (line.kind == "modem-rx") return check_modem_rx(line, report);
    if (line.kind == "bench-wheel") return check_frame<BenchWheelAdapter>(line, report);
    if (line.kind == "crc") return check_crc(line, report);
    bool known = false;
    const bool ok = run_flash_line(line, report, known);
    if (!known) report << " unknown-kind";
    return ok;
}

}  // namespace

VectorSummary run_golden_vectors(std::string_view vectors, Reporter& reporter) {
    VectorSummary summary;
    std::size_t line_number = 0;
    while (!vectors.empty()) {
        const std::size_t end = vectors.find('\n');
        const sv raw = vectors.substr(0, end);
        vectors = end == sv::npos ? sv{} : vectors.substr(end + 1);
        ++line_number;
        const sv text = trim(raw);
        if (text.empty() || text.front() == '#') continue;
        Text report;
        Line line;
        bool ok = split_line(text, line);
        report << (ok ? line.kind : sv("?")) << ' ' << (ok ? line.name : sv("?"));
        ok = ok && run_line(line, report);
        report << (ok ? " PASS" : " FAIL");
        if (!ok) {
            report << " (line ";
            report.dec(static_cast<std::int64_t>(line_number)) << ')';
        }
        if (report.truncated()) ok = false;
        reporter.line(report.view());
        ok ? ++summary.passed : ++summary.failed;
    }
    return summary;
}

}  // namespace rd::testing
