#include "link/reply_channel.hpp"

namespace rd::fw {

void ReplyChannel::send_pending(hal::Micros now_us, const LinkConfig& config, LinkCounters& counters) {
    reply_pending_ = false;
    if (transmit(pending_reply_.frame(), config, now_us)) {
        ++counters.replies_sent;
    } else {
        ++counters.replies_dropped;
    }
}

void ReplyChannel::on_response(codec::ModemResponse response, LinkCounters& counters) {
    // The modem answers twice per send: P1 (or P2, at a repeater) while it is still
    // sending, then P0 or an N code. Only the second frees it.
    if (!codec::ends_send(response)) return;
    awaiting_response_ = false;
    if (response.accepted) return;
    if (response.code == 0) {
        ++counters.modem_command_errors;  // our command was malformed
    } else {
        ++counters.modem_refused;  // the air: no answer, not accepting, buffer full
    }
}

}  // namespace rd::fw
