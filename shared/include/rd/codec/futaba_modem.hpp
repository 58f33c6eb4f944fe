#pragma once
// Futaba FRH-SD07T packet-mode framing, the only place that knows it.
//
//   transmit:  "@TBN" ddd lll <message> CR LF      ddd destination, lll length (decimal)
//   receive:   "RBN"  sss lll <message> CR LF      sss source address
//   response:  'P' d CR LF  (accepted / done)  or  'N' d CR LF  (refused, error d)
//              two per send: P1 when the modem takes the command, then P0 when the
//              destination acknowledged it, or N1..N3 when the air failed; N0 is a
//              command error (futaba-frh-sd07t.md). The modem is busy until the second.
//
// The message is binary: it may contain CR, LF, 'R' … so the receiver trusts the
// length field and checks the CR LF trailer. A command sent before the previous
// send's final reply may be ignored: senders wait for it (ends_send()).
// Baud rate, addresses and the maximum message length are configuration; check them
// against the modem's manual (see ModemConfig).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace rd::codec {

inline constexpr std::size_t kModemAddressDigits = 3;
inline constexpr std::size_t kModemLengthDigits = 3;
inline constexpr std::size_t kModemMaxMessageBytes = 255;  // one packet, per the manual
inline constexpr std::size_t kTbnOverheadBytes = 4 + kModemAddressDigits + kModemLengthDigits + 2;
inline constexpr std::size_t kRbnOverheadBytes = 3 + kModemAddressDigits + kModemLengthDigits + 2;

inline constexpr std::uint16_t kModemBroadcastAddress = 255;  // every modem takes it; always a valid destination
inline constexpr std::uint16_t kModemMaxStation = 254;        // 000-239 stations, 240-254 groups

struct ModemConfig {
    std::uint32_t baud_rate = 115200;  // UART speed to the modem (8N1)
    std::uint16_t own_address = 0;     // this modem's radio address
    // Highest station or group address a send may go to (at most 254); the broadcast
    // address 255 is always allowed, whatever this says.
    std::uint16_t max_destination = kModemMaxStation;
    std::uint16_t max_message_bytes = kModemMaxMessageBytes;
    // Silence that ends a partial packet, at least: line_idle_us() stretches it to three
    // character times, so a slow line's own gaps between bytes never end a packet.
    std::uint32_t inter_byte_gap_us = 2000;
};

// The silence after which a partial packet is dropped: inter_byte_gap_us, or three
// character times (10 bits each, 8N1) at baud_rate if that is longer (2 ms is less than
// one character at 4800 baud and below).
[[nodiscard]] constexpr std::uint32_t line_idle_us(const ModemConfig& config) {
    const std::uint32_t baud = config.baud_rate == 0 ? 1 : config.baud_rate;
    const std::uint32_t three_chars_us = (30'000'000u + baud - 1) / baud;
    return config.inter_byte_gap_us > three_chars_us ? config.inter_byte_gap_us : three_chars_us;
}

enum class ModemEncodeError : std::uint8_t { Ok = 0, BadAddress, EmptyMessage, MessageTooLong, BufferTooSmall };

struct ModemEncodeResult {
    ModemEncodeError error = ModemEncodeError::Ok;
    std::size_t size = 0;
};

// Writes one "@TBN" packet for `message` into `out`. The destination is 255 (broadcast)
// or at most config.max_destination (and never above 254): BadAddress otherwise.
[[nodiscard]] ModemEncodeResult encode_tbn(const ModemConfig& config, std::uint16_t destination,
                                           std::span<const std::uint8_t> message, std::span<std::uint8_t> out);

// Errors are counted only once a packet header ("RBN") has been seen; bytes that merely
// look like the start of a packet or a response ('R', 'P', 'N' in line noise) and turn
// out not to be one are counted as garbage.
enum class ModemRxError : std::uint8_t {
    BadDigit = 0,       // non-digit in the address or length field
    BadLength,          // length 0 or above max_message_bytes
    BadSource,          // source 255: the broadcast address is never a sender's (000-254)
    MissingTerminator,  // no CR LF where the length says the packet ends
    Truncated,          // the line went idle in the middle of a packet
    Rejected,           // the consumer refused the message (e.g. its frame CRC failed)
    Count
};

[[nodiscard]] const char* to_string(ModemEncodeError error);
[[nodiscard]] const char* to_string(ModemRxError error);

struct ModemResponse {
    bool accepted = false;  // 'P' (true) or 'N' (false)
    std::uint8_t code = 0;  // the digit after it
};

// The replies named in the manual (futaba-frh-sd07t.md); N2 and N3 from sister modems.
inline constexpr ModemResponse kReplyDone{true, 0};           // P0 transmission done (acknowledged)
inline constexpr ModemResponse kReplyAccepted{true, 1};       // P1 command accepted, data being sent
inline constexpr ModemResponse kReplyRepeater{true, 2};       // P2 the packet reached the repeater
inline constexpr ModemResponse kReplyCommandError{false, 0};  // N0
inline constexpr ModemResponse kReplyNoAnswer{false, 1};      // N1 no answer from the destination
inline constexpr ModemResponse kReplyNotAccepting{false, 2};  // N2 destination not accepting reception
inline constexpr ModemResponse kReplyBufferFull{false, 3};    // N3 destination receive buffer full

// True for the reply that ends a send (P0, or any N): the modem is free again.
[[nodiscard]] constexpr bool ends_send(ModemResponse reply) { return !reply.accepted || reply.code == 0; }

// What the receiver hands out. Payload spans are valid only during the call.
class ModemSink {
   public:
    // Return false if the message is not valid at the next layer (its frame CRC
    // fails): the receiver then treats the packet as damaged and rescans its bytes,
    // which recovers a real packet that a damaged length field had swallowed.
    virtual bool on_packet(std::uint16_t source, std::span<const std::uint8_t> message) = 0;
    virtual void on_response(ModemResponse response) = 0;
    virtual void on_error(ModemRxError error) { (void)error; }

   protected:
    ~ModemSink() = default;
};

struct ModemRxStats {
    std::uint32_t packets = 0;
    std::uint32_t responses = 0;
    std::uint32_t garbage_bytes = 0;  // bytes skipped: outside any packet, or a false start
    std::array<std::uint32_t, static_cast<std::size_t>(ModemRxError::Count)> errors{};
};

// Streaming "RBN" / response parser: one byte at a time, fixed memory
// (2 × (max packet + 1) bytes), never reads or writes out of bounds. After a
// malformed packet it rescans the bytes it had taken, one past the failed start, so
// a real packet hidden behind line noise or a truncated packet is still found.
class ModemReceiver {
   public:
    explicit ModemReceiver(const ModemConfig& config);

    void push(std::uint8_t byte, ModemSink& sink);
    void push(std::span<const std::uint8_t> bytes, ModemSink& sink);
    // The line has been silent for inter_byte_gap_us: drop a partial packet.
    void line_idle(ModemSink& sink);

    [[nodiscard]] const ModemRxStats& stats() const { return stats_; }
    [[nodiscard]] bool in_packet() const { return state_ != State::Hunt; }

    static constexpr std::size_t kMaxRawBytes = kRbnOverheadBytes + kModemMaxMessageBytes;

   private:
    enum class State : std::uint8_t {
        Hunt,
        HeaderB,
        HeaderN,
        Address,
        Length,
        Message,
        TrailerCr,
        TrailerLf,
        ResponseDigit,
        ResponseCr,
        ResponseLf
    };

    void feed(std::uint8_t byte, ModemSink& sink);
    void fail(ModemRxError error, ModemSink& sink);
    void false_start();
    void rescan_after_start();
    void restart();

    std::uint16_t max_message_bytes_;
    State state_ = State::Hunt;
    std::size_t digits_ = 0;
    std::uint16_t address_ = 0;
    std::uint16_t length_ = 0;
    ModemResponse response_{};
    // Bytes of the candidate packet, from its first byte; rescanned on failure.
    std::array<std::uint8_t, kMaxRawBytes> raw_{};
    std::size_t raw_len_ = 0;
    // Bytes waiting to be rescanned.
    std::array<std::uint8_t, kMaxRawBytes + 1> replay_{};
    std::size_t replay_pos_ = 0;
    std::size_t replay_len_ = 0;
    ModemRxStats stats_{};
};

}  // namespace rd::codec
