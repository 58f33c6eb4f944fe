#pragma once
// The radio link: modem bytes in (Futaba RBN framing, shared codec), our robot's
// command out of each accepted frame, bench and parameter requests out to the robot,
// telemetry and parameter replies back (TBN), and the failsafe.
//
// A command frame is accepted only if its CRC holds, it is for our team, it carries
// an entry for our robot, and its sequence is newer than the last accepted one. When
// no command has been accepted for the failsafe timeout any sequence is accepted
// again, so a restarted host (whose sequence starts over) is not locked out.
//
// Bench and parameter frames (BenchKick, BenchDribble, ParamRead, ParamWrite) are
// accepted if their CRC holds and they name our team and robot; they are handed to
// the robot as HostRequests (a queue of kHostRequestQueue). Each keeps the link ok,
// but only command frames keep it commanded (the failsafe rule, failsafe.hpp).
//
// The host may resend a frame it got no answer to: a BenchKick, BenchDribble or
// ParamWrite with the same sequence and CRC as the last accepted one of its kind,
// within duplicate_window_ms of it, is a resend and is not acted on again. A resent
// ParamWrite is answered with the reply the original got, even if that write changed
// our team or robot id (so a host that lost the reply still hears it, from the
// identity it wrote to). A ParamRead has no side effect and is simply answered again.
// Every rejection is counted.
//
// Replies go out as TBN packets like telemetry and obey the modem's handshake: a
// packet is sent only once the previous one's final reply has come (or timed out).
// The modem replies twice per send, P1 when it takes the packet and then P0 or N1..N3
// (../shared/reference/futaba-frh-sd07t.md); P1 and P2 leave it busy.
// One reply can wait for the modem; another finding that slot taken is dropped and
// counted (the host resends, and the resend is answered).
//
// Flash frames (flash_frames.hpp) for our team go straight to the FlashFrameSink the
// robot set (FlashBegin and the controls only when our robot is in their mask); a
// FlashData frame is only valid during the call, so it is never queued. They do not keep
// the link ok (failsafe.hpp). FlashStatus replies go out like parameter values.
#include <array>
#include <cstddef>
#include <cstdint>

#include "config/link_config.hpp"
#include "link/failsafe.hpp"
#include "rd/codec/bench_frames.hpp"
#include "rd/codec/command_frame.hpp"
#include "rd/codec/flash_frames.hpp"
#include "rd/codec/futaba_modem.hpp"
#include "rd/codec/telemetry_frame.hpp"
#include "rd/hal/clock.hpp"
#include "rd/hal/uart.hpp"

namespace rd::fw {

struct LinkCounters {
    std::uint32_t accepted = 0;  // command frames
    std::uint32_t bad_crc = 0;
    std::uint32_t wrong_team = 0;
    std::uint32_t stale = 0;
    std::uint32_t not_addressed = 0;  // valid command frame without an entry for us, bench/param for another robot
    std::uint32_t other_frames = 0;   // valid frames of a type the robot does not act on (telemetry, replies)
    std::uint32_t decode_errors = 0;  // valid CRC but malformed
    std::uint32_t modem_errors = 0;   // framing errors reported by the modem receiver
    std::uint32_t telemetry_sent = 0;
    std::uint32_t telemetry_skipped = 0;     // modem still busy with the previous packet
    std::uint32_t modem_refused = 0;         // N1..N3: the destination did not take the packet
    std::uint32_t modem_command_errors = 0;  // N0: the modem refused our command
    // Bench and parameter frames for us handed to the robot, per kind (resends not included).
    std::uint32_t bench_kicks = 0;
    std::uint32_t bench_dribbles = 0;
    std::uint32_t bench_wheels = 0;
    std::uint32_t param_reads = 0;
    std::uint32_t param_writes = 0;
    std::uint32_t duplicates = 0;        // resent bench kicks, dribbles and parameter writes, not acted on again
    std::uint32_t requests_dropped = 0;  // the request queue was full
    std::uint32_t replies_sent = 0;
    std::uint32_t replies_dropped = 0;  // a reply was already waiting for the modem, or the UART refused it
    std::uint32_t flash_frames = 0;     // handed to the flash sink
};

struct LinkStatus {
    LinkState state = LinkState::NoLink;
    std::uint16_t last_sequence = 0;
    float quality = 0.0f;  // accepted / frames seen, exponentially weighted
    LinkCounters counters{};
};

enum class HostRequestKind : std::uint8_t { BenchKick = 0, BenchDribble, ParamRead, ParamWrite, BenchWheel };

// One bench or parameter frame for our robot. team_id and robot_id are the identity
// the host addressed: the reply goes out under it, even if the request changes it.
struct HostRequest {
    HostRequestKind kind = HostRequestKind::ParamRead;
    std::uint8_t team_id = 0;
    std::uint8_t robot_id = 0;
    std::uint16_t sequence = 0;
    codec::BenchKick kick{};         // kind == BenchKick
    codec::BenchDribble dribble{};   // kind == BenchDribble
    codec::BenchWheel wheel{};       // kind == BenchWheel
    std::uint16_t parameter_id = 0;  // ParamRead, ParamWrite
    float value = 0.0f;              // ParamWrite
};

inline constexpr std::size_t kHostRequestQueue = 4;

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
    [[nodiscard]] bool take_command(codec::RobotCommand& out);
    // The oldest bench or parameter request not yet taken; false if none.
    [[nodiscard]] bool take_request(HostRequest& out);
    [[nodiscard]] bool has_request() const { return request_count_ != 0; }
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
    [[nodiscard]] bool sending() const { return reply_pending_ || awaiting_response_; }

    // The link is ok / commanded, as the failsafe rule (failsafe.hpp) defines them.
    [[nodiscard]] bool ok() const { return status_.state == LinkState::Active; }
    [[nodiscard]] bool commanded() const { return commands_fresh_; }
    // Modem packets handed to the frame decoder in the last step (the costly part).
    [[nodiscard]] std::uint32_t packets_this_step() const { return packets_this_step_; }
    [[nodiscard]] const LinkStatus& status() const { return status_; }

    bool on_packet(std::uint16_t source, std::span<const std::uint8_t> message) override;
    void on_response(codec::ModemResponse response) override;
    void on_error(codec::ModemRxError error) override;

   private:
    // The last accepted frame of one kind, to tell a resend.
    struct SeenFrame {
        bool valid = false;
        std::uint16_t sequence = 0;
        std::uint16_t crc = 0;
        hal::Micros at_us = 0;
    };
    struct ReplyBytes {
        std::array<std::uint8_t, codec::kFlashStatusFrameBytes> bytes{};
        std::size_t size = 0;
        [[nodiscard]] std::span<const std::uint8_t> frame() const {
            return std::span<const std::uint8_t>(bytes).first(size);
        }
    };

    [[nodiscard]] static bool valid(const LinkConfig& config);
    void seen(bool valid);
    void accept_frame();
    bool on_command(std::span<const std::uint8_t> message, const codec::FrameHeader& header);
    void on_host_frame(std::span<const std::uint8_t> message, const codec::FrameHeader& header, std::uint16_t crc);
    void on_flash_frame(std::span<const std::uint8_t> message, const codec::FrameHeader& header);
    [[nodiscard]] bool repeats(const SeenFrame& frame, std::uint16_t sequence, std::uint16_t crc) const;
    bool queue_reply(const ReplyBytes& frame);
    bool transmit(std::span<const std::uint8_t> frame, hal::Micros now_us);

    hal::Uart& uart_;
    LinkConfig config_{};
    codec::ModemReceiver receiver_;
    codec::CommandFrame frame_{};  // decode scratch: large, kept out of the stack
    codec::RobotCommand command_{};
    bool fresh_command_ = false;
    bool commands_fresh_ = false;
    bool have_sequence_ = false;
    bool awaiting_response_ = false;
    hal::Micros sent_at_us_ = 0;
    hal::Micros now_us_ = 0;
    hal::Micros last_valid_us_ = 0;
    hal::Micros last_command_us_ = 0;
    hal::Micros last_byte_us_ = 0;
    std::uint16_t telemetry_sequence_ = 0;
    std::uint32_t packets_this_step_ = 0;
    std::array<HostRequest, kHostRequestQueue> requests_{};
    std::size_t request_head_ = 0;
    std::size_t request_count_ = 0;
    SeenFrame last_kick_{};
    SeenFrame last_dribble_{};
    SeenFrame last_wheel_{};
    SeenFrame last_write_{};
    ReplyBytes write_reply_{};  // the answer to last_write_, resent for a resend
    bool write_reply_ready_ = false;
    ReplyBytes pending_reply_{};  // waits for the modem's response to the previous packet
    bool reply_pending_ = false;
    FlashFrameSink* flash_sink_ = nullptr;
    LinkStatus status_{};
};

}  // namespace rd::fw
