// Per-frame cost of the radio codec on the host: encode, decode, and the full path
// (encode + Futaba framing + streaming receive + decode) of a 6-robot command frame.
#include <benchmark/benchmark.h>

#include <array>

#include "rd/codec/command_frame.hpp"
#include "rd/codec/futaba_modem.hpp"
#include "rd/codec/futaba_modem_side.hpp"
#include "rd/codec/telemetry_frame.hpp"

using namespace rd::codec;

namespace {

CommandFrame six_robots() {
    CommandFrame f;
    f.team_id = 1;
    f.robot_count = 6;
    for (std::uint8_t i = 0; i < 6; ++i) {
        RobotCommand& c = f.robots[i];
        c.robot_id = i;
        c.vx_mps = 0.37f * i - 1.0f;
        c.vy_mps = 1.9f - 0.41f * i;
        c.omega_radps = 2.0f * i - 5.0f;
        c.dribbler_radps = 300.0f;
        c.kick = {KickKind::Straight, 6.0f, KickTrigger::WhenBallSensed, 0.5f};
        c.charge_enable = true;
    }
    return f;
}

void BM_EncodeCommand6(benchmark::State& state) {
    CommandFrame f = six_robots();
    std::array<std::uint8_t, kMaxCommandFrameBytes> out{};
    for (auto _ : state) {
        f.sequence++;
        benchmark::DoNotOptimize(encode_command(f, out));
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_EncodeCommand6);

void BM_DecodeCommand6(benchmark::State& state) {
    std::array<std::uint8_t, kMaxCommandFrameBytes> bytes{};
    const EncodeResult r = encode_command(six_robots(), bytes);
    CommandFrame f;
    for (auto _ : state) {
        benchmark::DoNotOptimize(decode_command(std::span(bytes).first(r.size), f));
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_DecodeCommand6);

void BM_EncodeDecodeCommand6(benchmark::State& state) {
    CommandFrame f = six_robots();
    std::array<std::uint8_t, kMaxCommandFrameBytes> bytes{};
    CommandFrame out;
    for (auto _ : state) {
        f.sequence++;
        const EncodeResult r = encode_command(f, bytes);
        benchmark::DoNotOptimize(decode_command(std::span(bytes).first(r.size), out));
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_EncodeDecodeCommand6);

class Decoder final : public ModemSink {
   public:
    bool on_packet(std::uint16_t, std::span<const std::uint8_t> message) override {
        const bool valid = decode_command(message, frame) == DecodeError::Ok;
        ok += valid;
        return valid;
    }
    void on_response(ModemResponse) override {}
    CommandFrame frame;
    std::uint64_t ok = 0;
};

void BM_CommandThroughModemFraming6(benchmark::State& state) {
    CommandFrame f = six_robots();
    ModemConfig config;
    ModemReceiver rx(config);
    Decoder sink;
    std::array<std::uint8_t, kMaxCommandFrameBytes> bytes{};
    std::array<std::uint8_t, 128> tbn{};
    std::array<std::uint8_t, 128> rbn{};
    constexpr std::uint16_t kHostModem = 0;
    for (auto _ : state) {
        f.sequence++;
        const EncodeResult r = encode_command(f, bytes);
        const ModemEncodeResult m = encode_tbn(config, 255, std::span(bytes).first(r.size), tbn);
        benchmark::DoNotOptimize(m);
        // The robots' modems hand the broadcast on as "RBN" with the host modem as the sender
        // (the modems' own work, timed here too: it is about as small as ours).
        const ModemEncodeResult in = encode_rbn(kHostModem, std::span(bytes).first(r.size), rbn);
        rx.push(std::span(rbn).first(in.size), sink);
    }
    if (sink.ok != static_cast<std::uint64_t>(state.iterations())) state.SkipWithError("frames lost");
}
BENCHMARK(BM_CommandThroughModemFraming6);

void BM_EncodeDecodeTelemetry(benchmark::State& state) {
    Telemetry t;
    t.battery_V = 15.2f;
    t.capacitor_V = 180.0f;
    t.wheel_speed_radps = {10.0f, -10.0f, 20.0f, -20.0f};
    std::array<std::uint8_t, kTelemetryFrameBytes> bytes{};
    Telemetry out;
    for (auto _ : state) {
        t.sequence++;
        const EncodeResult r = encode_telemetry(t, bytes);
        benchmark::DoNotOptimize(decode_telemetry(std::span(bytes).first(r.size), out));
    }
}
BENCHMARK(BM_EncodeDecodeTelemetry);

}  // namespace

BENCHMARK_MAIN();
