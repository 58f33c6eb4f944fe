// The radio in a thread of its own, as the live host loop runs it: command frames handed
// over from another thread reach simulated robots (in real time, in this process), and
// their telemetry comes back through the callback, stamped with the caller's clock.
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "rd/codec/command_frame.hpp"
#include "rd/codec/telemetry_frame.hpp"
#include "rd/radio/modem_radio.hpp"
#include "rd/radio/radio_thread.hpp"
#include "rd/radio/station.hpp"
#include "rd/robot/sim_port.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

TEST_GROUP(RadioThread){};

TEST(RadioThread, CommandsOutTelemetryBack) {
    rd::robot::DeskOptions desk;
    desk.ids = {2};
    desk.team = 1;
    std::mutex mutex;
    std::vector<rd::codec::Telemetry> seen;
    std::int64_t last_at = 0;
    {
        rd::radio::RadioThread thread(
            std::make_unique<rd::radio::ModemRadio>(rd::robot::open_sim_port(desk), rd::radio::ModemRadioConfig{}),
            rd::radio::steady_now_ns, [&](const rd::radio::ReceivedFrame& f) {
                rd::codec::Telemetry t{};
                if (rd::codec::decode_telemetry(f.bytes, t) != rd::codec::DecodeError::Ok) return;
                std::lock_guard lock(mutex);
                seen.push_back(t);
                last_at = f.at_ns;
            });
        // 60 Hz command frames for 1.2 s: charging, standing still.
        for (std::uint16_t n = 1; n <= 72; ++n) {
            rd::codec::CommandFrame frame{};
            frame.team_id = 1;
            frame.sequence = n;
            frame.robot_count = 1;
            frame.robots[0].robot_id = 2;
            frame.robots[0].charge_enable = true;
            std::array<std::uint8_t, rd::codec::kMaxCommandFrameBytes> bytes{};
            const auto e = rd::codec::encode_command(frame, bytes);
            thread.send_command(std::span<const std::uint8_t>(bytes).first(e.size));
            std::this_thread::sleep_for(std::chrono::microseconds(16667));
        }
        const auto stats = thread.stats();
        CHECK(stats.delivered >= 60);  // each frame sent, P1 P0 (the newest one wins while busy)
        CHECK(stats.no_reply == 0);
    }
    std::lock_guard lock(mutex);
    CHECK(seen.size() >= 9);                 // 10 Hz telemetry
    CHECK(seen.back().capacitor_V > 50.0f);  // it charged: our frames were taken
    CHECK(seen.back().last_command_sequence >= 60);
    CHECK(last_at > 0);
}
