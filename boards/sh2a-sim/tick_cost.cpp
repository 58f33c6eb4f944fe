// Runs the whole firmware for RD_TICKS ticks after a fixed warm-up, so that the
// simulator's cycle counts of two builds differ by exactly RD_TICKS ticks' work.
// Every variant does the same set-up (same packets generated, same warm-up).
#include <array>
#include <cstdio>

#include "params/param_block.hpp"
#include "params/param_journal.hpp"
#include "rd/codec/bench_frames.hpp"
#include "scenario.hpp"
#include "stack_watermark.hpp"

#ifndef RD_TICKS
#error "RD_TICKS must be defined"
#endif
#ifndef RD_WORST_CASE
// 1: telemetry due every tick; 2: a frame every tick; 3: a parameter write every tick;
// 4, 5: typical ticks, each also doing the work of the first (encode the parameter
// block) or the second (hand it to the journal) tick that starts a parameter store
#define RD_WORST_CASE 0
#endif
#ifndef RD_PLANT_ONLY
#define RD_PLANT_ONLY 0
#endif

namespace {

constexpr int kWarmupTicks = 1000;
constexpr int kPackets = 1200;  // enough for a frame in every measured tick
constexpr int kFramePeriodTicks = RD_WORST_CASE == 2 ? 1 : 16;

struct Packet {
    std::array<std::uint8_t, rd::sim::Scenario::kMaxPacketBytes> bytes{};
    std::size_t size = 0;
};

std::array<Packet, kPackets> packets;  // constant-initialised: no constructor needed

struct ParamPacket {
    std::array<std::uint8_t, rd::codec::kParamWriteFrameBytes + rd::codec::kRbnOverheadBytes> bytes{};
    std::size_t size = 0;
};
// Parameter writes, made by every variant (the same set-up) and sent by variant 3 only:
// motion.max_accel alternating 3.0 / 3.5 m/s², applied and answered each time.
constexpr std::size_t kParamPackets = 1000;  // the same number in every variant, so the set-up is the same
std::array<ParamPacket, kParamPackets> param_packets;

// Variant 5's flash: blank, and refusing every erase, so each store attempt does all of
// the journal's first-tick work (build and CRC the record, start the erase) and leaves
// the journal idle for the next tick's attempt.
class RefusingFlash final : public rd::hal::ParamFlash {
   public:
    rd::hal::FlashGeometry geometry() override { return rd::sim::SimParamFlash::kGeometry; }
    rd::hal::FlashStatus read(std::uint32_t, std::span<std::uint8_t>) override { return rd::hal::FlashStatus::Ok; }
    rd::hal::FlashStatus blank_check(std::uint32_t, std::uint32_t, bool& blank) override {
        blank = true;
        return rd::hal::FlashStatus::Ok;
    }
    rd::hal::FlashStatus start_erase(std::uint8_t) override { return rd::hal::FlashStatus::DeviceError; }
    rd::hal::FlashStatus start_program(std::uint32_t, std::span<const std::uint8_t>) override {
        return rd::hal::FlashStatus::DeviceError;
    }
    rd::hal::FlashStatus poll() override { return rd::hal::FlashStatus::Ok; }
    void abort() override {}
};

}  // namespace

int main() {
    // Everything below main's frame from here to the report: configure, load, ticks.
    const std::uintptr_t stack_from = rd::sim::paint_stack();
    // A local, not a global: newlib's SH crt0 calls main without running constructors.
    rd::sim::SimParamFlash flash;
    rd::sim::Scenario s(flash);
    if (RD_WORST_CASE == 1) s.config.telemetry_period_ms = 1;
    if (!s.configure()) return 2;
    RefusingFlash refusing;
    rd::fw::ParamJournal store_probe(refusing);
    rd::fw::JournalConfig probe_config{};
    probe_config.max_payload_bytes = static_cast<std::uint32_t>(rd::fw::kMaxParamBlockBytes);
    std::array<std::uint8_t, rd::fw::kMaxParamBlockBytes> block{};
    std::size_t loaded_size = 0;
    if (!store_probe.configure(probe_config) || store_probe.load(block, loaded_size) != rd::fw::JournalLoad::Empty)
        return 3;
    std::size_t block_size = rd::fw::encode_param_block(s.robot.config(), block);
    rd::codec::RobotCommand drive{};
    drive.vx_mps = 1.0f;
    drive.vy_mps = 0.3f;
    drive.omega_radps = 1.0f;
    drive.dribbler_radps = 300.0f;
    drive.charge_enable = true;
    for (auto& p : packets) p.size = s.make_packet(drive, p.bytes);
    for (std::size_t i = 0; i < param_packets.size(); ++i) {
        const rd::codec::ParamWrite write{s.config.link.team_id, static_cast<std::uint16_t>(i + 1),
                                          s.config.link.robot_id, 0x0300, i % 2 == 0 ? 3.5f : 3.0f};
        std::array<std::uint8_t, rd::codec::kParamWriteFrameBytes> frame{};
        const auto encoded = rd::codec::encode_param_write(write, frame);
        param_packets[i].size = rd::sim::Scenario::make_frame_packet(
            std::span<const std::uint8_t>(frame).first(encoded.size), param_packets[i].bytes);
    }

    int next = 0;
    const auto feed = [&](int tick) {
        if (tick % kFramePeriodTicks == 0 && next < kPackets) {
            (void)s.uart.receive(std::span<const std::uint8_t>(packets[static_cast<std::size_t>(next)].bytes)
                                     .first(packets[static_cast<std::size_t>(next)].size));
            ++next;
        }
    };
    for (int t = 0; t < kWarmupTicks; ++t) {
        if (t % 16 == 0 && next < kPackets) feed(0);
        (void)s.tick();
    }
    next = 100;  // the measured ticks use the later packets (newer sequences)
    unsigned late = 0;
    for (int t = 0; t < RD_TICKS; ++t) {
        if (RD_PLANT_ONLY) {
            for (auto& m : s.wheels.motors) m.advance_1ms();
            s.dribbler.motor.advance_1ms();
            s.kicker_hw.advance_1ms();
            (void)s.clock.wait_tick();
        } else {
            if (RD_WORST_CASE == 3) {
                const auto& p = param_packets[static_cast<std::size_t>(t) % kParamPackets];
                (void)s.uart.receive(std::span<const std::uint8_t>(p.bytes).first(p.size));
            } else {
                feed(t);
            }
            if (!s.tick()) ++late;
            if (RD_WORST_CASE == 4) block_size = rd::fw::encode_param_block(s.robot.config(), block);
            if (RD_WORST_CASE == 5) {
                (void)store_probe.begin_store(std::span<const std::uint8_t>(block).first(block_size), s.clock.now_us());
            }
        }
    }
    const std::size_t stack_bytes = rd::sim::stack_high_water_bytes(stack_from);
    char line[200];
    std::snprintf(line, sizeof line,
                  "tick_cost: %d ticks (worst=%d plant_only=%d), accepted %lu frames, %lu parameter writes, sent %lu "
                  "telemetry, %lu replies, %u late; stack high-water %lu bytes\n",
                  RD_TICKS, RD_WORST_CASE, RD_PLANT_ONLY,
                  static_cast<unsigned long>(s.robot.link().status().counters.accepted),
                  static_cast<unsigned long>(s.robot.link().status().counters.param_writes),
                  static_cast<unsigned long>(s.robot.link().status().counters.telemetry_sent),
                  static_cast<unsigned long>(s.robot.link().status().counters.replies_sent), late,
                  static_cast<unsigned long>(stack_bytes));
    rd::sim::record(line);
    if (block_size != rd::fw::kMaxParamBlockBytes) return 4;
    if (RD_WORST_CASE == 5 && store_probe.status().counters.stores_failed != static_cast<std::uint32_t>(RD_TICKS))
        return 5;  // every tick must have made a full store attempt
    return late == 0 ? 0 : 1;
}
