#pragma once
// The radio through a Futaba FRH-SD07T in packet mode (../shared/reference/
// futaba-frh-sd07t.md), over any serial port: the host's side of the modem framing
// (shared/'s @TBN encoder and RBN receiver) and the modem's handshake. One command at a
// time: the modem answers P1 when it takes a packet and P0 (or N1..N3) when the air is
// done with it, and is busy until then; a command written before that could be ignored.
// No P1 within accept time (100 ms plus the packet's own time on the line) means the
// modem is not there or not at this baud rate; no final reply within reply_timeout means
// it went quiet after taking the packet (both free it again, as the firmware does).
//
// Robots are reached at their modem's address: learned from the RBN source of each
// frame a robot sends (telemetry, parameter values, flash status), else address_base +
// robot id. Broadcast frames go to 255.
#include <array>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "rd/codec/futaba_modem.hpp"
#include "rd/radio/radio.hpp"

namespace rd::radio {

struct ModemRadioConfig {
    codec::ModemConfig modem{};                     // baud rate (line timing), the longest message
    std::uint16_t address_base = 1;                 // robot N's modem until its frames say otherwise
    std::int64_t accept_timeout_ns = 100'000'000;   // P1, beyond the packet's time on the line
    std::int64_t reply_timeout_ns = 1'000'000'000;  // P0/N after P1 (retransmissions take time)
};

class ModemRadio final : public Radio, private codec::ModemSink {
   public:
    ModemRadio(std::unique_ptr<SerialPort> port, const ModemRadioConfig& config);

    SendId send_command(std::span<const std::uint8_t> frame) override;
    Result<SendId, RadioError> send(std::optional<std::uint8_t> robot_id, std::span<const std::uint8_t> frame) override;
    Result<Ok, RadioError> poll(std::int64_t now_ns, int wait_ms, RadioEvents& out) override;
    [[nodiscard]] bool idle() const override { return !in_flight_ && queue_.empty() && !command_; }
    [[nodiscard]] std::string describe() const override { return port_->describe(); }
    [[nodiscard]] const RadioStats& stats() const override { return stats_; }

    // The address frames to `robot_id` go to now.
    [[nodiscard]] std::uint16_t address_of(std::uint8_t robot_id) const;

   private:
    struct Outgoing {
        SendId id = 0;
        std::uint16_t destination = 0;
        std::vector<std::uint8_t> frame;
    };
    struct InFlight {
        SendId id = 0;
        std::int64_t sent_ns = 0;
        std::int64_t accept_by_ns = 0;
        bool accepted = false;
    };

    bool on_packet(std::uint16_t source, std::span<const std::uint8_t> message) override;
    void on_response(codec::ModemResponse response) override;
    void on_error(codec::ModemRxError error) override;

    [[nodiscard]] Result<Ok, RadioError> start_next();
    void finish(SendOutcome outcome);
    void check_timeouts();

    std::unique_ptr<SerialPort> port_;
    ModemRadioConfig config_;
    codec::ModemReceiver receiver_;
    std::deque<Outgoing> queue_;
    std::optional<Outgoing> command_;
    std::optional<InFlight> in_flight_;
    std::vector<SendId> replaced_;
    std::array<std::optional<std::uint16_t>, 16> learned_{};
    SendId next_id_ = 1;
    std::int64_t now_ns_ = 0;
    std::int64_t last_byte_ns_ = 0;
    RadioEvents* out_ = nullptr;  // during poll
    RadioStats stats_{};
};

}  // namespace rd::radio
