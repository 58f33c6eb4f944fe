// The host's side of the Futaba modem: one command at a time, freed by the modem's
// final reply only (P0 or N1..N3, never P1), timeouts when the modem is silent, the
// newest command frame winning, addresses learned from what robots send.
#include <memory>

#include "fake_modem_port.hpp"
#include "rd/codec/telemetry_frame.hpp"
#include "rd/radio/modem_radio.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using rd::radio::ModemRadio;
using rd::radio::RadioEvents;
using rd::radio::SendOutcome;
using rd::radio::test::FakeModemPort;
using rd::radio::test::ModemReply;

namespace {

constexpr std::int64_t kMs = 1'000'000;

std::vector<std::uint8_t> telemetry_frame(std::uint8_t robot) {
    rd::codec::Telemetry t{};
    t.team_id = 1;
    t.robot_id = robot;
    t.battery_V = 15.0f;
    std::vector<std::uint8_t> out(rd::codec::kTelemetryFrameBytes);
    (void)rd::codec::encode_telemetry(t, out);
    return out;
}

}  // namespace

TEST_GROUP(ModemRadio) {
    FakeModemPort* port = nullptr;
    std::unique_ptr<ModemRadio> radio;
    RadioEvents events;
    std::int64_t now = 0;

    void setup() override {
        auto p = std::make_unique<FakeModemPort>();
        port = p.get();
        radio = std::make_unique<ModemRadio>(std::move(p), rd::radio::ModemRadioConfig{});
    }
    void poll(std::int64_t advance_ms = 1) {
        now += advance_ms * kMs;
        CHECK(radio->poll(now, 0, events).ok());
    }
    std::vector<std::uint8_t> frame(std::uint8_t fill, std::size_t n = 20) {
        return std::vector<std::uint8_t>(n, fill);
    }
};

TEST(ModemRadio, TheSecondReplyFreesTheModemNotTheFirst) {
    port->reply = ModemReply::P1Only;
    const auto a = radio->send(std::nullopt, frame(1)).value();
    const auto b = radio->send(std::nullopt, frame(2)).value();
    poll();
    LONGS_EQUAL(1, port->commands.size());  // P1 came: still busy
    poll();
    LONGS_EQUAL(1, port->commands.size());
    port->put("P0\r\n");  // now the final reply
    port->reply = ModemReply::P1P0;
    poll();
    LONGS_EQUAL(2, port->commands.size());
    poll();
    CHECK(radio->idle());
    LONGS_EQUAL(2, events.sends.size());
    LONGS_EQUAL(a, events.sends[0].id);
    CHECK(events.sends[0].outcome == SendOutcome::Delivered);
    LONGS_EQUAL(b, events.sends[1].id);
    LONGS_EQUAL(2, radio->stats().replies_accepted);
}

TEST(ModemRadio, N1AfterP1EndsTheSendAsUndelivered) {
    port->reply = ModemReply::P1N1;
    (void)radio->send(3, frame(1));
    poll();
    poll();
    LONGS_EQUAL(1, events.sends.size());
    CHECK(events.sends[0].outcome == SendOutcome::NoAnswer);
    LONGS_EQUAL(4, port->commands[0].destination);  // robot 3 at address_base 1 + 3
    port->reply = ModemReply::P1N3;
    (void)radio->send(3, frame(2));
    poll();
    poll();
    CHECK(events.sends[1].outcome == SendOutcome::BufferFull);
    LONGS_EQUAL(2, radio->stats().no_answer);
}

TEST(ModemRadio, ASilentModemTimesOutAndIsFreedAgain) {
    port->reply = ModemReply::Silent;
    (void)radio->send(std::nullopt, frame(1));
    (void)radio->send(std::nullopt, frame(2));
    poll();
    LONGS_EQUAL(1, port->commands.size());
    poll(50);
    CHECK(events.sends.empty());
    poll(60);  // past 100 ms plus the packet's 2.8 ms on the line
    LONGS_EQUAL(1, events.sends.size());
    CHECK(events.sends[0].outcome == SendOutcome::NoReply);
    LONGS_EQUAL(2, port->commands.size());  // the next one went out
    // P1 and then nothing: the reply timeout.
    port->reply = ModemReply::P1Only;
    poll(200);
    (void)radio->send(std::nullopt, frame(3));
    poll();
    poll();
    poll(999);
    poll(2);
    CHECK(events.sends.back().outcome == SendOutcome::NoFinal);
    LONGS_EQUAL(1, radio->stats().no_final);
}

TEST(ModemRadio, TheNewestCommandFrameWinsAndOtherFramesGoFirst) {
    port->reply = ModemReply::P1Only;
    (void)radio->send(std::nullopt, frame(9));
    poll();  // busy with frame 9
    const auto c1 = radio->send_command(frame(1));
    const auto c2 = radio->send_command(frame(2));
    (void)radio->send(5, frame(7));
    port->reply = ModemReply::P1P0;
    port->put("P0\r\n");
    poll();
    poll();
    poll();
    LONGS_EQUAL(3, port->commands.size());
    CHECK(port->commands[1].message == frame(7));  // the bench frame before the command
    CHECK(port->commands[2].message == frame(2));  // command 1 never went
    bool replaced = false;
    for (const auto& s : events.sends) replaced = replaced || (s.id == c1 && s.outcome == SendOutcome::Replaced);
    CHECK(replaced);
    (void)c2;
    LONGS_EQUAL(1, radio->stats().replaced);
}

TEST(ModemRadio, FramesComeWithTheirSenderAndTeachItsAddress) {
    port->deliver(42, telemetry_frame(5));
    port->put("xx");  // noise between packets
    poll();
    LONGS_EQUAL(1, events.frames.size());
    LONGS_EQUAL(42, events.frames[0].source);
    LONGS_EQUAL(42, radio->address_of(5));
    LONGS_EQUAL(7, radio->address_of(6));  // not heard: address_base + id
    (void)radio->send(5, frame(1));
    poll();
    LONGS_EQUAL(42, port->commands[0].destination);
}

TEST(ModemRadio, ADamagedPacketIsDroppedAndTheNextFound) {
    auto good = telemetry_frame(2);
    auto bad = good;
    bad[7] ^= 0x40;
    port->deliver(3, bad);
    port->deliver(3, good);
    poll();
    LONGS_EQUAL(1, events.frames.size());
    CHECK(events.frames[0].bytes == good);
}

TEST(ModemRadio, AFrameTooLongForOnePacketIsRefused) {
    CHECK_FALSE(radio->send(std::nullopt, frame(1, 256)).ok());
    CHECK(radio->send(std::nullopt, frame(1, 255)).ok());
}

TEST(ModemRadio, AnUnpluggedPortKeepsTheFrameForLater) {
    port->unplugged = true;
    (void)radio->send(std::nullopt, frame(4));
    now += kMs;
    CHECK_FALSE(radio->poll(now, 0, events).ok());
    CHECK_FALSE(radio->idle());
    port->unplugged = false;
    poll();
    LONGS_EQUAL(1, port->commands.size());
    CHECK(port->commands[0].message == frame(4));
}
