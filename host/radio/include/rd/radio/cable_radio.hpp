#pragma once
// The radio when there is none: the serial port wired straight to one robot's UART
// (--radio ...?cable=1, a flashing cable on the bench). The host plays the robot's
// modem with shared/'s modem side (futaba_modem_side.hpp): frames go to the robot as RBN
// packets from the host's address; the robot's @TBN commands are parsed, answered P1 and
// then P0 at once (a cable loses nothing), and their messages are the robot's frames. A
// send is delivered once it is written.
#include <deque>
#include <memory>

#include "rd/codec/futaba_modem_side.hpp"
#include "rd/radio/radio.hpp"

namespace rd::radio {

class CableRadio final : public Radio {
   public:
    CableRadio(std::unique_ptr<SerialPort> port, std::uint32_t baud, std::uint16_t host_address = 0,
               std::uint16_t address_base = 1);

    SendId send_command(std::span<const std::uint8_t> frame) override;
    Result<SendId, RadioError> send(std::optional<std::uint8_t> robot_id, std::span<const std::uint8_t> frame) override;
    Result<Ok, RadioError> poll(std::int64_t now_ns, int wait_ms, RadioEvents& out) override;
    [[nodiscard]] bool idle() const override { return queue_.empty(); }
    [[nodiscard]] std::string describe() const override { return port_->describe() + ", a cable to the robot"; }
    [[nodiscard]] const RadioStats& stats() const override { return stats_; }

   private:
    struct Outgoing {
        SendId id;
        std::vector<std::uint8_t> frame;
    };
    [[nodiscard]] Result<Ok, RadioError> reply(codec::ModemResponse response);

    std::unique_ptr<SerialPort> port_;
    codec::ModemConfig line_{};
    std::uint16_t host_address_;
    std::uint16_t address_base_;
    codec::TbnCommandParser parser_;
    std::deque<Outgoing> queue_;
    SendId next_id_ = 1;
    std::int64_t last_byte_ns_ = 0;
    RadioStats stats_{};
};

}  // namespace rd::radio
