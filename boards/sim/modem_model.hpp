#pragma once
// One Futaba FRH-SD07T in packet mode, as ../shared/reference/futaba-frh-sd07t.md
// describes it, seen from its serial port (the DTE: a robot's UART, or the host on a
// pseudo-terminal) and from the air (RadioAir).
//
//   "@TBN" ddd lll <message> CR LF in  ->  P1 at once (taken, being sent), then P0 (the
//   destination acknowledged; for 255 after the broadcast's repeats) or N1 (nobody
//   answered) or N3 (the destination's buffer is full); N0 for a malformed command.
//   A packet from the air out as "RBN" sss lll <message> CR LF, sss the sender's address.
//
// While a send is under way (until its second reply) the modem is busy and ignores
// further commands, as the sister manuals say (counted). Both directions of the serial
// port run at the configured baud rate, so every byte takes its time on the line. The
// modem acts on its port and the air once per call of poll (every millisecond).
//
// Not known for the FRH and so configuration here: the baud rate, the retransmission
// count, the airtime (RadioAir), whether a partial command times out (50 ms here).
#include <array>
#include <cstdint>
#include <span>

#include "rd/codec/futaba_modem_side.hpp"
#include "serial_line.hpp"

namespace rd::simboard {

struct ModemParams {
    std::uint16_t address = 0;  // 000-254
    std::uint32_t baud = 115200;
    std::uint8_t retransmissions = 0;  // extra attempts (the register the FDL01TU calls REG11)
    std::uint16_t max_message_bytes = codec::kModemMaxMessageBytes;
    Nanos command_idle_ns = 50'000'000;  // a partial command this old is dropped (N0)
    std::size_t port_buffer_bytes = 1024;
};

struct ModemStats {
    std::uint32_t commands = 0;        // sends taken (P1)
    std::uint32_t command_errors = 0;  // N0
    std::uint32_t ignored_busy = 0;    // commands while a send was under way
    std::uint32_t done = 0;            // P0
    std::uint32_t no_answer = 0;       // N1
    std::uint32_t buffer_full = 0;     // N3
    std::uint32_t delivered = 0;       // RBN handed to the DTE
    std::uint32_t dropped_full = 0;    // from the air, no room on the port
};

// The send the modem is making, for the air.
struct OutgoingPacket {
    std::uint16_t destination = 0;
    std::uint16_t length = 0;
    std::array<std::uint8_t, codec::kModemMaxMessageBytes> data{};
    [[nodiscard]] std::span<const std::uint8_t> message() const {
        return std::span<const std::uint8_t>(data).first(length);
    }
};

class FutabaModemModel final : public DtePort {
   public:
    explicit FutabaModemModel(const ModemParams& params);

    // The DTE's side of the port.
    std::size_t dte_write(std::span<const std::uint8_t> bytes, Nanos now) override {
        return from_dte_.send(bytes, now);
    }
    std::size_t dte_read(std::span<std::uint8_t> out, Nanos now) override { return to_dte_.receive(out, now); }

    // Reads what has arrived from the DTE; true if a new send was taken (see outgoing()).
    [[nodiscard]] bool poll(Nanos now);
    // The air's side.
    [[nodiscard]] const OutgoingPacket& outgoing() const { return outgoing_; }
    // A packet for us from `source`: handed to the DTE as RBN; false if the port's
    // buffer cannot take it (the sender hears N3).
    bool deliver(std::uint16_t source, std::span<const std::uint8_t> message, Nanos at);
    // The send's final reply (P0, N1 or N3): the modem is free again.
    void finish_send(codec::ModemResponse reply, Nanos at);

    [[nodiscard]] std::uint16_t address() const { return params_.address; }
    [[nodiscard]] std::uint8_t retransmissions() const { return params_.retransmissions; }
    [[nodiscard]] bool busy() const { return busy_; }
    [[nodiscard]] const ModemStats& stats() const { return stats_; }
    [[nodiscard]] const ModemParams& params() const { return params_; }

   private:
    void reply(codec::ModemResponse response, Nanos at);

    ModemParams params_;
    SerialLine from_dte_;
    SerialLine to_dte_;
    codec::TbnCommandParser parser_;
    OutgoingPacket outgoing_{};
    bool busy_ = false;
    Nanos last_byte_ns_ = 0;
    ModemStats stats_{};
};

}  // namespace rd::simboard
