#include <CppUTest/TestHarness.h>

#include <array>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "rd/codec/crc16.hpp"
#include "rd/codec/futaba_modem.hpp"

using namespace rd::codec;

namespace {

struct Packet {
    std::uint16_t source;
    std::vector<std::uint8_t> message;
};

class Recorder final : public ModemSink {
   public:
    bool on_packet(std::uint16_t source, std::span<const std::uint8_t> message) override {
        if (require_crc) {
            // Messages end in a CRC-16 of the rest, as radio frames do.
            if (message.size() < 3) return false;
            const std::uint16_t crc = crc16_ccitt_false(message.first(message.size() - 2));
            if (message[message.size() - 2] != (crc >> 8) || message[message.size() - 1] != (crc & 0xFF)) return false;
        }
        packets.push_back({source, {message.begin(), message.end()}});
        return true;
    }
    bool require_crc = false;
    void on_response(ModemResponse r) override { responses.push_back(r); }
    void on_error(ModemRxError e) override { errors.push_back(e); }

    std::vector<Packet> packets;
    std::vector<ModemResponse> responses;
    std::vector<ModemRxError> errors;
};

std::vector<std::uint8_t> rbn(std::uint16_t source, const std::vector<std::uint8_t>& message) {
    char head[16];
    std::snprintf(head, sizeof head, "RBN%03u%03u", source, static_cast<unsigned>(message.size()));
    std::vector<std::uint8_t> out(head, head + 9);
    out.insert(out.end(), message.begin(), message.end());
    out.push_back('\r');
    out.push_back('\n');
    return out;
}

std::vector<std::uint8_t> random_message(std::mt19937& rng, std::size_t max_len) {
    std::vector<std::uint8_t> m(std::uniform_int_distribution<std::size_t>(1, max_len)(rng));
    for (auto& b : m) b = static_cast<std::uint8_t>(rng());
    return m;
}

}  // namespace

TEST_GROUP(FutabaModemTx){};

TEST(FutabaModemTx, PacketModeEnvelope) {
    const std::array<std::uint8_t, 3> msg{0x0D, 0x0A, 0x00};
    std::array<std::uint8_t, 32> out{};
    const ModemEncodeResult r = encode_tbn(ModemConfig{}, 7, msg, out);
    LONGS_EQUAL(static_cast<int>(ModemEncodeError::Ok), static_cast<int>(r.error));
    LONGS_EQUAL(kTbnOverheadBytes + 3, r.size);
    MEMCMP_EQUAL("@TBN007003\r\n\0\r\n", out.data(), r.size);
}

TEST(FutabaModemTx, LimitsComeFromTheConfiguration) {
    std::array<std::uint8_t, 300> out{};
    std::array<std::uint8_t, 255> msg{};
    ModemConfig config;
    CHECK_TRUE(encode_tbn(config, 0, msg, out).error == ModemEncodeError::Ok);
    config.max_message_bytes = 100;
    CHECK_TRUE(encode_tbn(config, 0, msg, out).error == ModemEncodeError::MessageTooLong);
    config.max_destination = 239;
    CHECK_TRUE(encode_tbn(config, 240, std::span(msg).first(1), out).error == ModemEncodeError::BadAddress);
    // A lower limit never refuses the broadcast address.
    CHECK_TRUE(encode_tbn(config, kModemBroadcastAddress, std::span(msg).first(1), out).error == ModemEncodeError::Ok);
    CHECK_TRUE(encode_tbn(config, 1, {}, out).error == ModemEncodeError::EmptyMessage);
    CHECK_TRUE(encode_tbn(config, 1, std::span(msg).first(10), std::span(out).first(21)).error ==
               ModemEncodeError::BufferTooSmall);
}

TEST(FutabaModemTx, DestinationsStopAt255) {
    std::array<std::uint8_t, 32> out{};
    const std::array<std::uint8_t, 1> msg{'x'};
    const ModemConfig config;
    CHECK_TRUE(encode_tbn(config, 254, msg, out).error == ModemEncodeError::Ok);
    CHECK_TRUE(encode_tbn(config, 255, msg, out).error == ModemEncodeError::Ok);
    CHECK_TRUE(encode_tbn(config, 256, msg, out).error == ModemEncodeError::BadAddress);
    CHECK_TRUE(encode_tbn(config, 999, msg, out).error == ModemEncodeError::BadAddress);
    ModemConfig loose = config;
    loose.max_destination = 999;  // a limit above 254 does not let 256-999 through
    CHECK_TRUE(encode_tbn(loose, 300, msg, out).error == ModemEncodeError::BadAddress);
}

TEST(FutabaModemTx, IdleGapCoversThreeCharactersOnSlowLines) {
    ModemConfig config;  // 2 ms at least
    LONGS_EQUAL(2000, line_idle_us(config));
    config.baud_rate = 9600;  // 1.04 ms a character
    LONGS_EQUAL(3125, line_idle_us(config));
    config.baud_rate = 4800;  // 2.08 ms a character: longer than the 2 ms floor
    LONGS_EQUAL(6250, line_idle_us(config));
    config.baud_rate = 1200;
    LONGS_EQUAL(25000, line_idle_us(config));
}

TEST_GROUP(FutabaModemRx) {
    ModemConfig config;
    Recorder rec;
};

TEST(FutabaModemRx, TransmitOutputParsesBackWhenHeaderIsSwapped) {
    ModemReceiver rx(config);
    std::mt19937 rng(7);
    for (int i = 0; i < 200; ++i) {
        const auto msg = random_message(rng, 255);
        std::array<std::uint8_t, 300> tbn{};
        const ModemEncodeResult r = encode_tbn(config, static_cast<std::uint16_t>(i % 255), msg, tbn);
        // A receiving modem turns "@TBN ddd" into "RBN sss": same length field and body.
        const std::uint8_t r_byte = 'R';
        rx.push(r_byte, rec);
        rx.push(std::span(tbn).subspan(2, r.size - 2), rec);
    }
    LONGS_EQUAL(200, rec.packets.size());
    LONGS_EQUAL(0, rec.errors.size());
    LONGS_EQUAL(200, rx.stats().packets);
}

TEST(FutabaModemRx, PacketsSurviveNoiseWithoutStartBytes) {
    // Noise drawn from bytes that cannot start a packet or response: every packet
    // must come through intact, whatever noise lies between them.
    ModemReceiver rx(config);
    std::mt19937 rng(42);
    std::vector<std::vector<std::uint8_t>> sent;
    std::vector<std::uint8_t> stream;
    for (int i = 0; i < 300; ++i) {
        const int noise = std::uniform_int_distribution<int>(0, 20)(rng);
        for (int n = 0; n < noise; ++n) {
            std::uint8_t b;
            do { b = static_cast<std::uint8_t>(rng()); } while (b == 'R' || b == 'P' || b == 'N');
            stream.push_back(b);
        }
        sent.push_back(random_message(rng, 64));
        const auto p = rbn(static_cast<std::uint16_t>(i % 255), sent.back());
        stream.insert(stream.end(), p.begin(), p.end());
    }
    rx.push(stream, rec);
    LONGS_EQUAL(sent.size(), rec.packets.size());
    for (std::size_t i = 0; i < sent.size(); ++i) {
        LONGS_EQUAL(i % 255, rec.packets[i].source);
        CHECK_TRUE(sent[i] == rec.packets[i].message);
    }
}

TEST(FutabaModemRx, BroadcastAddressIsNoSendersAddress) {
    // RBN carries the sender's address, 000-254; 255 is only ever a destination.
    ModemReceiver rx(config);
    rx.push(rbn(255, {1, 2}), rec);
    rx.push(rbn(254, {3}), rec);
    LONGS_EQUAL(1, rx.stats().errors[static_cast<std::size_t>(ModemRxError::BadSource)]);
    LONGS_EQUAL(1, rec.packets.size());
    LONGS_EQUAL(254, rec.packets[0].source);
}

std::vector<std::uint8_t> with_crc(std::vector<std::uint8_t> m) {
    const std::uint16_t crc = crc16_ccitt_false(m);
    m.push_back(static_cast<std::uint8_t>(crc >> 8));
    m.push_back(static_cast<std::uint8_t>(crc));
    return m;
}

TEST(FutabaModemRx, ResynchronisesAfterTruncatedPacketsWithoutAnIdleGap) {
    // A packet cut short (bytes lost on the UART) swallows the start of the next one
    // through its length field. The CR LF check, and when that happens to pass, the
    // consumer's CRC check, make the receiver rescan and find the good packet.
    rec.require_crc = true;
    ModemReceiver rx(config);
    std::mt19937 rng(3);
    std::vector<std::vector<std::uint8_t>> sent;
    for (int i = 0; i < 500; ++i) {
        auto cut = rbn(2, with_crc(random_message(rng, 40)));
        cut.resize(std::uniform_int_distribution<std::size_t>(1, cut.size() - 1)(rng));
        rx.push(cut, rec);
        sent.push_back(with_crc(random_message(rng, 40)));
        rx.push(rbn(1, sent.back()), rec);
    }
    LONGS_EQUAL(sent.size(), rec.packets.size());
    for (std::size_t i = 0; i < sent.size(); ++i) {
        LONGS_EQUAL(1, rec.packets[i].source);
        CHECK_TRUE(sent[i] == rec.packets[i].message);
    }
    CHECK_TRUE(rx.stats().errors[static_cast<std::size_t>(ModemRxError::Rejected)] > 0);
}

TEST(FutabaModemRx, RejectedPacketIsCountedAndRescanned) {
    rec.require_crc = true;
    ModemReceiver rx(config);
    const auto inner = rbn(3, with_crc({1, 2, 3}));
    // An outer "packet" whose message is exactly the inner packet minus its CR LF,
    // followed by that CR LF: the framing passes, the CRC does not.
    std::vector<std::uint8_t> outer = rbn(4, std::vector<std::uint8_t>(inner.begin(), inner.end() - 2));
    rx.push(outer, rec);
    LONGS_EQUAL(1, rx.stats().errors[static_cast<std::size_t>(ModemRxError::Rejected)]);
    LONGS_EQUAL(1, rec.packets.size());
    LONGS_EQUAL(3, rec.packets[0].source);
}

TEST(FutabaModemRx, IdleLineDropsAPartialPacket) {
    ModemReceiver rx(config);
    const auto p = rbn(5, {1, 2, 3});
    rx.push(std::span(p).first(6), rec);
    CHECK_TRUE(rx.in_packet());
    rx.line_idle(rec);
    CHECK_FALSE(rx.in_packet());
    LONGS_EQUAL(1, rx.stats().errors[static_cast<std::size_t>(ModemRxError::Truncated)]);
    rx.line_idle(rec);  // idle again while hunting is not an error
    LONGS_EQUAL(1, rx.stats().errors[static_cast<std::size_t>(ModemRxError::Truncated)]);
    rx.push(p, rec);
    LONGS_EQUAL(1, rec.packets.size());
}

TEST(FutabaModemRx, ConfiguredMaximumLengthIsEnforced) {
    config.max_message_bytes = 16;
    ModemReceiver rx(config);
    rx.push(rbn(1, std::vector<std::uint8_t>(17, 'x')), rec);
    rx.push(rbn(1, std::vector<std::uint8_t>(16, 'y')), rec);
    LONGS_EQUAL(1, rec.packets.size());
    LONGS_EQUAL(16, rec.packets[0].message.size());
    LONGS_EQUAL(1, rx.stats().errors[static_cast<std::size_t>(ModemRxError::BadLength)]);
}

TEST(FutabaModemRx, RandomBytesNeverCrashAndCountersAddUp) {
    ModemReceiver rx(config);
    std::mt19937 rng(99);
    const std::string alphabet = "RBNP0123456789\r\nxyz";
    for (int i = 0; i < 200000; ++i) {
        const auto b = rng() % 3 == 0 ? static_cast<std::uint8_t>(rng())
                                      : static_cast<std::uint8_t>(alphabet[rng() % alphabet.size()]);
        rx.push(b, rec);
    }
    std::uint32_t errors = 0;
    for (const auto e : rx.stats().errors) errors += e;
    LONGS_EQUAL(rec.errors.size(), errors);
    LONGS_EQUAL(rec.packets.size(), rx.stats().packets);
    LONGS_EQUAL(rec.responses.size(), rx.stats().responses);
    for (const Packet& p : rec.packets) CHECK_TRUE(p.message.size() >= 1 && p.message.size() <= 255);
}

TEST(FutabaModemRx, ResponsesAreReported) {
    ModemReceiver rx(config);
    const std::string s = "P0\r\nN3\r\n";
    rx.push(std::span(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()), rec);
    LONGS_EQUAL(2, rec.responses.size());
    CHECK_TRUE(rec.responses[0].accepted);
    LONGS_EQUAL(0, rec.responses[0].code);
    CHECK_FALSE(rec.responses[1].accepted);
    LONGS_EQUAL(3, rec.responses[1].code);
}
