#include "link_demo.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <vector>

#include "rd/codec/command_frame.hpp"
#include "rd/codec/futaba_modem.hpp"
#include "rd/codec/telemetry_frame.hpp"
#include "rd/radio/simulated_modem.hpp"

namespace rd::app {
namespace {

using namespace rd::codec;

constexpr std::uint16_t kHostAddress = 0;
constexpr std::uint16_t kRobotAddress = 1;

CommandFrame make_commands(std::uint8_t team_id, int frame, int robots, double t) {
    CommandFrame f;
    f.team_id = team_id;
    f.sequence = static_cast<std::uint16_t>(frame);
    f.robot_count = static_cast<std::uint8_t>(robots);
    for (int i = 0; i < robots; ++i) {
        RobotCommand& c = f.robots[static_cast<std::size_t>(i)];
        const double phase = t + i;
        c.robot_id = static_cast<std::uint8_t>(i);
        c.vx_mps = static_cast<float>(2.0 * std::cos(phase));
        c.vy_mps = static_cast<float>(2.0 * std::sin(phase));
        c.omega_radps = static_cast<float>(3.0 * std::sin(0.5 * phase));
        c.dribbler_radps = i == 0 ? 400.0f : 0.0f;
        c.kick = {i == 0 ? KickKind::Straight : KickKind::None, 6.5f, KickTrigger::WhenBallSensed, 0.5f};
        c.charge_enable = true;
    }
    return f;
}

// What robot 0's firmware link layer does with the bytes from its modem.
class RobotLink final : public ModemSink {
   public:
    RobotLink(std::uint8_t team_id, const CommandFrame* const* expected) : team_id_(team_id), expected_(expected) {}

    // A message that fails to decode goes back to the modem parser, which rescans it.
    bool on_packet(std::uint16_t, std::span<const std::uint8_t> message) override {
        CommandFrame f;
        const DecodeError e = decode_command(message, f);
        if (e != DecodeError::Ok) {
            ++rejected[static_cast<std::size_t>(e)];
            return false;
        }
        if (f.team_id != team_id_) {
            ++other_team;
            return true;
        }
        if (have_sequence && !sequence_newer(f.sequence, last_sequence)) {
            ++stale;
            return true;
        }
        have_sequence = true;
        last_sequence = f.sequence;
        ++accepted;
        if (!matches(f, **expected_)) ++undetected;
        return true;
    }
    void on_response(ModemResponse) override {}

    std::array<std::uint64_t, 16> rejected{};
    std::uint64_t accepted = 0, other_team = 0, stale = 0, undetected = 0;
    bool have_sequence = false;
    std::uint16_t last_sequence = 0;

   private:
    static bool matches(const CommandFrame& got, const CommandFrame& sent) {
        if (got.sequence != sent.sequence || got.robot_count != sent.robot_count) return false;
        for (std::size_t i = 0; i < got.robot_count; ++i) {
            if (std::abs(got.robots[i].vx_mps - sent.robots[i].vx_mps) > 0.0011f) return false;
            if (std::abs(got.robots[i].omega_radps - sent.robots[i].omega_radps) > 0.0051f) return false;
        }
        return true;
    }
    std::uint8_t team_id_;
    const CommandFrame* const* expected_;
};

class HostTelemetry final : public ModemSink {
   public:
    bool on_packet(std::uint16_t, std::span<const std::uint8_t> message) override {
        Telemetry t;
        if (decode_telemetry(message, t) != DecodeError::Ok) {
            ++rejected;
            return false;
        }
        ++received;
        last = t;
        return true;
    }
    void on_response(ModemResponse r) override { r.accepted ? ++modem_accepted : ++modem_refused; }

    std::uint64_t received = 0, rejected = 0, modem_accepted = 0, modem_refused = 0;
    Telemetry last{};
};

}  // namespace

int run_link_demo(const LinkDemoOptions& o) {
    ModemConfig host_modem;
    host_modem.own_address = kHostAddress;
    host_modem.baud_rate = o.baud_rate;
    ModemConfig robot_modem = host_modem;
    robot_modem.own_address = kRobotAddress;
    radio::ChannelModel air{o.byte_error_probability, o.packet_loss_probability, o.seed};
    radio::SimulatedModemPair downlink(host_modem, robot_modem, air);
    air.seed = o.seed + 1;
    radio::SimulatedModemPair uplink(robot_modem, host_modem, air);

    const CommandFrame* current = nullptr;
    RobotLink robot(static_cast<std::uint8_t>(o.team), &current);
    HostTelemetry host;
    ModemReceiver robot_uart(robot_modem);
    ModemReceiver host_uart(host_modem);

    std::array<std::uint8_t, kMaxCommandFrameBytes> frame{};
    std::array<std::uint8_t, kTbnOverheadBytes + kModemMaxMessageBytes> tbn{};
    std::size_t on_air_bytes = 0;
    for (int n = 0; n < o.frames; ++n) {
        const CommandFrame commands = make_commands(static_cast<std::uint8_t>(o.team), n, o.robots, n / o.rate_hz);
        current = &commands;
        const EncodeResult r = encode_command(commands, frame);
        if (r.error != EncodeError::Ok) {
            fmt::print(stderr, "rd: cannot encode frame {}: {}\n", n, to_string(r.error));
            return 2;
        }
        const ModemEncodeResult m =
            encode_tbn(host_modem, host_modem.broadcast_address, std::span(frame).first(r.size), tbn);
        on_air_bytes = m.size;
        const auto down = downlink.transmit(std::span(tbn).first(m.size));
        host_uart.push(down.to_sender, host);
        robot_uart.push(down.to_receiver, robot);
        robot_uart.line_idle(robot);  // the frame period is far longer than the idle gap

        Telemetry t;
        t.team_id = static_cast<std::uint8_t>(o.team);
        t.sequence = static_cast<std::uint16_t>(n);
        t.robot_id = 0;
        t.battery_V = 15.8f - 0.0005f * static_cast<float>(n);
        t.capacitor_V = std::min(200.0f, 20.0f + 3.0f * static_cast<float>(n));
        t.kicker_state = t.capacitor_V >= 200.0f ? KickerState::Ready : KickerState::Charging;
        t.last_command_sequence = robot.last_sequence;
        t.link_quality = static_cast<float>(robot.accepted) / static_cast<float>(n + 1);
        std::array<std::uint8_t, kTelemetryFrameBytes> tel{};
        const EncodeResult tr = encode_telemetry(t, tel);
        const ModemEncodeResult tm = encode_tbn(robot_modem, kHostAddress, std::span(tel).first(tr.size), tbn);
        const auto up = uplink.transmit(std::span(tbn).first(tm.size));
        host_uart.push(up.to_receiver, host);
        host_uart.line_idle(host);
    }

    std::uint64_t rejected = 0;
    for (const auto c : robot.rejected) rejected += c;
    const double airtime_ms = 1000.0 * static_cast<double>(on_air_bytes) * 10.0 / o.baud_rate;
    fmt::print("radio link: {} command frames for {} robots at {:.0f} Hz, Futaba packet mode, {} baud\n", o.frames,
               o.robots, o.rate_hz, o.baud_rate);
    fmt::print("  on air per command frame : {} bytes ({:.2f} ms at 8N1)\n", on_air_bytes, airtime_ms);
    fmt::print("  channel                  : {} bytes corrupted, {} packets lost\n", downlink.stats().bytes_corrupted,
               downlink.stats().packets_lost);
    fmt::print("  robot accepted           : {} frames; rejected {} (bad CRC {}), stale {}\n", robot.accepted, rejected,
               robot.rejected[static_cast<std::size_t>(DecodeError::BadCrc)], robot.stale);
    fmt::print(
        "  robot modem parser       : {} packets, {} framing errors, {} garbage bytes\n", robot_uart.stats().packets,
        [&] {
            std::uint64_t s = 0;
            for (auto e : robot_uart.stats().errors) s += e;
            return s;
        }(),
        robot_uart.stats().garbage_bytes);
    fmt::print(
        "  host telemetry           : {} received, {} rejected; last: battery {:.1f} V, capacitor {:.0f} V, "
        "kicker {}, link quality {:.3f}\n",
        host.received, host.rejected, host.last.battery_V, host.last.capacitor_V, to_string(host.last.kicker_state),
        host.last.link_quality);
    fmt::print("  corrupted frames accepted: {}\n", robot.undetected);
    return robot.undetected == 0 && robot.accepted > 0 ? 0 : 1;
}

}  // namespace rd::app
