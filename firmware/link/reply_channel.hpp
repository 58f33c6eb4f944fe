#pragma once
// The reply handshake: telemetry and replies go out as TBN packets and obey the
// modem's handshake, a packet sent only once the previous one's final response has
// come (or response_timeout_ms has passed). The modem responds twice per send, P1
// when it takes the packet and then P0 or N1..N3 (../shared/reference/
// futaba-frh-sd07t.md); P1 and P2 leave it busy. One reply can wait for the modem;
// another finding that slot taken is dropped and counted (the host resends, and the
// resend is answered).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "config/link_config.hpp"
#include "control/timing.hpp"
#include "link/link_counters.hpp"
#include "rd/codec/bench_frames.hpp"
#include "rd/codec/flash_frames.hpp"
#include "rd/codec/futaba_modem.hpp"
#include "rd/codec/telemetry_frame.hpp"
#include "rd/hal/clock.hpp"
#include "rd/hal/uart.hpp"

namespace rd::fw {

inline constexpr std::size_t kMaxTbnFrameBytes =
    std::max({codec::kTelemetryFrameBytes, codec::kParamValueFrameBytes, codec::kFlashStatusFrameBytes});

// One encoded reply frame (the largest is a FlashStatus).
struct ReplyFrame {
    std::array<std::uint8_t, codec::kFlashStatusFrameBytes> bytes{};
    std::size_t size = 0;
    [[nodiscard]] std::span<const std::uint8_t> frame() const {
        return std::span<const std::uint8_t>(bytes).first(size);
    }
};

class ReplyChannel {
   public:
    explicit ReplyChannel(hal::Uart& uart) : uart_(uart) {}

    void reset() {
        awaiting_response_ = false;
        reply_pending_ = false;
    }
    // Wraps one frame in a TBN packet to the host and writes it; false if it did not
    // fit or the UART refused it. The caller checks awaiting_response() first.
    bool transmit(std::span<const std::uint8_t> frame, const LinkConfig& config, hal::Micros now_us) {
        std::array<std::uint8_t, kMaxTbnFrameBytes + codec::kTbnOverheadBytes> packet{};
        const auto tbn = codec::encode_tbn(config.modem, config.host_address, frame, packet);
        if (tbn.error != codec::ModemEncodeError::Ok) return false;
        if (uart_.write(std::span<const std::uint8_t>(packet).first(tbn.size)) != tbn.size) return false;
        awaiting_response_ = true;
        sent_at_us_ = now_us;
        return true;
    }
    // Sends a reply now if the modem is free, else holds it until it is; false if
    // dropped (counted).
    bool queue(const ReplyFrame& frame, const LinkConfig& config, hal::Micros now_us, LinkCounters& counters) {
        if (!awaiting_response_) {
            if (transmit(frame.frame(), config, now_us)) {
                ++counters.replies_sent;
                return true;
            }
            ++counters.replies_dropped;
            return false;
        }
        if (reply_pending_) {
            ++counters.replies_dropped;
            return false;
        }
        pending_reply_ = frame;
        reply_pending_ = true;
        return true;
    }
    // The response timeout, then the waiting reply once the modem is free.
    void step(hal::Micros now_us, const LinkConfig& config, LinkCounters& counters) {
        if (awaiting_response_ && timed_out(now_us, sent_at_us_, config.response_timeout_ms)) {
            awaiting_response_ = false;
        }
        if (reply_pending_ && !awaiting_response_) send_pending(now_us, config, counters);
    }
    void on_response(codec::ModemResponse response, LinkCounters& counters);

    // The modem has not given the last packet's final response.
    [[nodiscard]] bool awaiting_response() const { return awaiting_response_; }
    // That, or a reply is waiting for the modem.
    [[nodiscard]] bool sending() const { return reply_pending_ || awaiting_response_; }

   private:
    void send_pending(hal::Micros now_us, const LinkConfig& config, LinkCounters& counters);

    hal::Uart& uart_;
    bool awaiting_response_ = false;
    bool reply_pending_ = false;
    hal::Micros sent_at_us_ = 0;
    ReplyFrame pending_reply_{};  // waits for the modem's response to the previous packet
};

}  // namespace rd::fw
