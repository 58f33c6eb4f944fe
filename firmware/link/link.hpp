#pragma once
// The radio link, one facade over its five jobs:
//   - byte intake (byte_intake.hpp): modem bytes in, Futaba RBN framing (shared codec);
//   - command acceptance (command_acceptor.hpp): our robot's command out of each
//     accepted command frame;
//   - host requests and resend detection (host_requests.hpp): bench and parameter
//     frames out to the robot as HostRequests;
//   - the reply handshake (reply_channel.hpp): telemetry and replies back (TBN);
//   - failsafe timing (failsafe.hpp, which states the failsafe rule).
// The link decodes every frame's envelope here: a frame whose CRC holds and that names
// our team goes to the job for its type. Bench and parameter frames for our robot
// keep the link ok; only command frames keep it commanded. Every rejection is counted
// (link_counters.hpp).
//
// Flash frames (flash_frames.hpp) for our team go straight to the FlashFrameSink the
// robot set (FlashBegin and the controls only when our robot is in their mask); a
// FlashData frame is only valid during the call, so it is never queued. They do not keep
// the link ok (failsafe.hpp). FlashStatus replies go out like parameter values.
#include <cstdint>

#include "config/link_config.hpp"
#include "link/byte_intake.hpp"
#include "link/command_acceptor.hpp"
#include "link/failsafe.hpp"
#include "link/host_requests.hpp"
#include "link/link_counters.hpp"
#include "link/reply_channel.hpp"
#include "rd/codec/bench_frames.hpp"
#include "rd/codec/command_frame.hpp"
#include "rd/codec/flash_frames.hpp"
#include "rd/codec/futaba_modem.hpp"
#include "rd/codec/telemetry_frame.hpp"
#include "rd/hal/clock.hpp"
#include "rd/hal/uart.hpp"

namespace rd::fw {

struct LinkStatus {
    LinkState state = LinkState::NoLink;
    std::uint16_t last_sequence = 0;
    float quality = 0.0f;  // accepted / frames seen, exponentially weighted
    LinkCounters counters{};
};

// Where the link hands flash frames (the robot, which owns the image updater).
class FlashFrameSink {
   public:
    virtual void on_flash_begin(const codec::FlashBegin& frame) = 0;
    virtual void on_flash_data(const codec::FlashData& frame) = 0;
    // Query, commit, restart, abort.
    virtual void on_flash_control(const codec::FlashControl& frame) = 0;

   protected:
    ~FlashFrameSink() = default;
};

class Link final : public codec::ModemSink {
   public:
    explicit Link(hal::Uart& uart);

    [[nodiscard]] bool configure(const LinkConfig& config);
    // A changed configuration while running (a parameter write): the same checks as
    // configure(); keeps the state, counters, queues and the modem receiver (modem
    // settings take effect at configure()). A new team or robot id is our identity
    // from then on: frames for the old one are no longer ours, and the command
    // sequence and command freshness start over (the wheels brake until a command for
    // the new identity comes).
    [[nodiscard]] bool reconfigure(const LinkConfig& config);
    // Reads what the UART has, decodes, sends a waiting reply once the modem is free,
    // and updates the failsafe.
    void step(hal::Micros now_us);
    // The newest accepted command for our robot, once; false if none since last call.
    [[nodiscard]] bool take_command(codec::RobotCommand& out) { return commands_.take(out); }
    // The oldest bench or parameter request not yet taken; false if none.
    [[nodiscard]] bool take_request(HostRequest& out) { return requests_.take(out); }
    [[nodiscard]] bool has_request() const { return requests_.any(); }
    // Encodes and queues one telemetry frame; false if skipped or it did not fit.
    bool send_telemetry(codec::Telemetry telemetry, hal::Micros now_us);
    // Answers a ParamRead or ParamWrite with a ParamValue frame under the request's
    // identity and sequence: sent now if the modem is free, else held until it is.
    // False if dropped (counted).
    bool send_param_value(const HostRequest& request, codec::ParamStatus status, float value, hal::Micros now_us);
    // Answers a FlashQuery (team, robot and sequence are filled in); false if dropped (counted).
    bool send_flash_status(codec::FlashStatus status, std::uint16_t query_sequence, hal::Micros now_us);
    void set_flash_sink(FlashFrameSink* sink) { flash_sink_ = sink; }
    // A reply is waiting for the modem or the modem has not answered the last packet.
    [[nodiscard]] bool sending() const { return replies_.sending(); }

    // The link is ok / commanded, as the failsafe rule (failsafe.hpp) defines them.
    [[nodiscard]] bool ok() const { return failsafe_.ok(); }
    [[nodiscard]] bool commanded() const { return failsafe_.commanded(); }
    // Modem packets handed to the frame decoder in the last step (the costly part).
    [[nodiscard]] std::uint32_t packets_this_step() const { return packets_this_step_; }
    [[nodiscard]] const LinkStatus& status() const { return status_; }

    bool on_packet(std::uint16_t source, std::span<const std::uint8_t> message) override;
    void on_response(codec::ModemResponse response) override;
    void on_error(codec::ModemRxError error) override;

   private:
    [[nodiscard]] static bool valid(const LinkConfig& config);
    void seen(bool valid);
    void accept_frame();
    void on_command(std::span<const std::uint8_t> message, const codec::FrameHeader& header);
    void on_host_frame(std::span<const std::uint8_t> message, const codec::FrameHeader& header, std::uint16_t crc);
    void on_flash_frame(std::span<const std::uint8_t> message, const codec::FrameHeader& header);
    bool send_reply(const ReplyFrame& frame, hal::Micros now_us);

    LinkConfig config_{};
    hal::Micros now_us_ = 0;
    std::uint32_t packets_this_step_ = 0;
    LinkStatus status_{};  // its state is the failsafe's, copied where it changes
    LinkFailsafe failsafe_{};
    ByteIntake intake_;
    ReplyChannel replies_;
    CommandAcceptor commands_{};
    HostRequests requests_{};
    std::uint16_t telemetry_sequence_ = 0;
    FlashFrameSink* flash_sink_ = nullptr;
};

}  // namespace rd::fw
