// Target test: the bootloader and the updater as SH2A code on the GNU SH simulator,
// through one complete update and one cut short by a power loss. The firmware takes the
// image over its radio link (RBN packets in, FlashStatus answers out), writes it into
// the update area, verifies and commits it; the board's reset runs the bootloader over
// the two areas (firmware/boot), which installs it; the restarted robot reports the new
// version. A power cut during the second update leaves the first update's image running,
// and a third update completes. Exits 0 only if every check passed.
#include <array>
#include <cstdio>

#include "boot/boot_loader.hpp"
#include "rd/codec/crc32.hpp"
#include "rd/codec/flash_frames.hpp"
#include "scenario.hpp"

namespace {

using rd::codec::FlashState;
using rd::sim::SimImageArea;

int failures = 0;

void check(bool ok, const char* what) {
    if (ok) return;
    ++failures;
    char line[160];
    std::snprintf(line, sizeof line, "FAIL: %s\n", what);
    rd::sim::record(line);
}

constexpr std::uint32_t kPayloadBytes = 3000;
constexpr std::uint8_t kChunk = 200;
constexpr std::uint8_t kBoard = static_cast<std::uint8_t>(rd::codec::BoardId::Sh2aSim);
std::array<std::uint8_t, kPayloadBytes> payload;  // constant-initialised (no constructor)

rd::codec::ImageHeader make_payload(std::uint32_t version) {
    std::uint32_t x = version;
    for (auto& b : payload) {
        x = x * 1664525u + 1013904223u;
        b = static_cast<std::uint8_t>(x >> 24);
    }
    return {kBoard, version, kPayloadBytes, rd::codec::crc32(payload), 0};
}

class NoWait final : public rd::fw::FlashIdle {
   public:
    void wait() override {}
};

// The board as a program: areas, parameter flash and a robot started over them.
struct Board {
    rd::sim::SimParamFlash params;
    SimImageArea running{rd::sim::kRunningAreaBlocks, 1, 1, 0x1234u};
    SimImageArea update{rd::sim::kUpdateAreaBlocks, 1, 1, 0x4321u};
    std::uint16_t sequence = 0;

    // Reset: the bootloader decides, then the firmware starts with what it chose.
    rd::fw::BootResult boot() {
        NoWait idle;
        return rd::fw::run_bootloader(running, update, {kBoard}, idle);
    }
};

template <typename Frame, typename Encode>
void send(rd::sim::Scenario& s, Board& b, Frame f, Encode encode) {
    std::array<std::uint8_t, rd::codec::kMaxFlashDataFrameBytes> bytes{};
    f.sequence = ++b.sequence;
    const auto e = encode(f, bytes);
    s.send_frame(std::span<const std::uint8_t>(bytes).first(e.size));
}

void ticks(rd::sim::Scenario& s, int n) {
    for (int i = 0; i < n; ++i) (void)s.tick();
}

// The robot's answer to a FlashQuery, read back from what it wrote to its modem.
rd::codec::FlashStatus query(rd::sim::Scenario& s, Board& b, std::uint16_t session) {
    s.uart.last_packet_size = 0;
    send(s, b, rd::codec::FlashControl{rd::codec::FrameType::FlashQuery, 1, 0, 1u << 4, session},
         rd::codec::encode_flash_control);
    rd::codec::FlashStatus status{};
    for (int i = 0; i < 200; ++i) {
        ticks(s, 1);
        constexpr std::size_t kHead = 10;  // "@TBN" ddd lll
        if (s.uart.last_packet_size == kHead + rd::codec::kFlashStatusFrameBytes + 2 &&
            rd::codec::decode_flash_status(
                std::span<const std::uint8_t>(s.uart.last_packet).subspan(kHead, rd::codec::kFlashStatusFrameBytes),
                status) == rd::codec::DecodeError::Ok) {
            return status;
        }
    }
    check(false, "a FlashStatus answer");
    return status;
}

// Sends a whole image; returns the robot's last status (Committed when all went well).
rd::codec::FlashStatus update(rd::sim::Scenario& s, Board& b, const rd::codec::ImageHeader& h, std::uint16_t session,
                              bool restart) {
    send(s, b, rd::codec::FlashBegin{1, 0, 1u << 4, session, kChunk, h}, rd::codec::encode_flash_begin);
    ticks(s, 30);
    for (std::uint32_t at = 0; at < kPayloadBytes; at += kChunk) {
        const std::uint32_t n = kPayloadBytes - at < kChunk ? kPayloadBytes - at : kChunk;
        send(s, b, rd::codec::FlashData{1, 0, session, at, std::span<const std::uint8_t>(payload).subspan(at, n)},
             rd::codec::encode_flash_data);
        ticks(s, 10);
        if (b.update.power_lost()) return {};
    }
    ticks(s, 20);
    send(s, b, rd::codec::FlashControl{rd::codec::FrameType::FlashCommit, 1, 0, 1u << 4, session},
         rd::codec::encode_flash_control);
    ticks(s, 60);
    const auto status = query(s, b, session);
    if (restart && status.state == FlashState::Committed) {
        send(s, b, rd::codec::FlashControl{rd::codec::FrameType::FlashRestart, 1, 0, 1u << 4, session},
             rd::codec::encode_flash_control);
        ticks(s, 80);
    }
    return status;
}

void report(const char* what, const rd::fw::BootResult& r) {
    char line[160];
    std::snprintf(line, sizeof line, "%s: bootloader %s, running %u.%u.%u\n", what, rd::fw::to_string(r.action),
                  static_cast<unsigned>(r.image.version >> 16), static_cast<unsigned>(r.image.version >> 8 & 0xFF),
                  static_cast<unsigned>(r.image.version & 0xFF));
    rd::sim::record(line);
}

}  // namespace

int main() {
    // Locals, not globals: newlib's SH crt0 calls main without running constructors.
    Board b;
    // The factory's image, written straight into the running area.
    const auto v100 = make_payload(rd::codec::make_version(1, 0, 0));
    {
        std::array<std::uint8_t, rd::codec::kImageHeaderBytes + kPayloadBytes + rd::sim::kImageUnitBytes> bytes{};
        (void)rd::codec::encode_image_header(v100, bytes);
        for (std::uint32_t i = 0; i < kPayloadBytes; ++i) bytes[rd::codec::kImageHeaderBytes + i] = payload[i];
        for (std::uint32_t at = 0; at < 4096; at += b.running.block_at(at).bytes) (void)b.running.start_erase(at);
        for (std::uint32_t at = 0; at < rd::codec::kImageHeaderBytes + kPayloadBytes; at += rd::sim::kImageUnitBytes) {
            while (b.running.poll() == rd::hal::FlashStatus::Busy) {}
            (void)b.running.start_program(at,
                                          std::span<const std::uint8_t>(bytes).subspan(at, rd::sim::kImageUnitBytes));
        }
        while (b.running.poll() == rd::hal::FlashStatus::Busy) {}
    }
    auto booted = b.boot();
    report("power on", booted);
    check(booted.action == rd::fw::BootAction::Run && booted.image == v100, "the factory image runs");

    // 1. A complete update to 1.1.0.
    const auto v110 = make_payload(rd::codec::make_version(1, 1, 0));
    {
        rd::sim::Scenario s(b.params, b.update);
        s.running = {kBoard, booted.image.version};
        s.uart.capture = true;
        check(s.configure(), "the robot configures");
        const auto status = update(s, b, v110, 0x0101, true);
        char line[160];
        std::snprintf(line, sizeof line, "first update: %s, %s, %lu bytes stored\n", rd::codec::to_string(status.state),
                      rd::codec::to_string(status.fault), static_cast<unsigned long>(status.received));
        rd::sim::record(line);
        check(status.state == FlashState::Committed, "the update is verified and committed");
        check(status.running_version == v100.version && status.staged_version == v110.version,
              "1.0.0 runs, 1.1.0 staged");
        check(s.reset.restarts == 1, "the robot asked its board for a restart");
    }
    booted = b.boot();
    report("after the update", booted);
    check(booted.action == rd::fw::BootAction::Installed && booted.image == v110, "the bootloader installed 1.1.0");
    {
        rd::sim::Scenario s(b.params, b.update);
        s.running = {kBoard, booted.image.version};
        s.uart.capture = true;
        check(s.configure(), "the robot configures on 1.1.0");
        check(s.robot.read_param(0x0008).value == static_cast<float>(v110.version),
              "it reports firmware.version 1.1.0");
        check(query(s, b, 0).running_version == v110.version, "and says so in its flash status");
    }

    // 2. An update to 1.2.0, the power cut in the middle of it (the 10th flash operation).
    const auto v120 = make_payload(rd::codec::make_version(1, 2, 0));
    {
        rd::sim::Scenario s(b.params, b.update);
        s.running = {kBoard, v110.version};
        s.uart.capture = true;
        check(s.configure(), "the robot configures for the second update");
        b.update.cut_power_at_operation(10);
        (void)update(s, b, v120, 0x0202, true);
        check(b.update.power_lost(), "the power went during the update");
    }
    b.update.power_on();
    booted = b.boot();
    report("after the cut", booted);
    check(booted.action == rd::fw::BootAction::Run && booted.image == v110, "1.1.0 still runs");

    // 3. The same update again: completes.
    {
        rd::sim::Scenario s(b.params, b.update);
        s.running = {kBoard, booted.image.version};
        s.uart.capture = true;
        check(s.configure(), "the robot configures for the third update");
        const auto status = update(s, b, v120, 0x0303, true);
        check(status.state == FlashState::Committed, "the second try commits");
    }
    booted = b.boot();
    report("after the second try", booted);
    check(booted.action == rd::fw::BootAction::Installed && booted.image == v120, "1.2.0 installed and running");

    char line[96];
    std::snprintf(line, sizeof line, "bootloader on the SH2A simulator: %d failures\n", failures);
    rd::sim::record(line);
    return failures == 0 ? 0 : 1;
}
