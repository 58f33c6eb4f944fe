#include "rd/radio/cable_radio.hpp"

#include <array>

namespace rd::radio {

CableRadio::CableRadio(std::unique_ptr<SerialPort> port, std::uint32_t baud, std::uint16_t host_address,
                       std::uint16_t address_base)
    : port_(std::move(port)), host_address_(host_address), address_base_(address_base) {
    line_.baud_rate = baud;
}

SendId CableRadio::send_command(std::span<const std::uint8_t> frame) {
    queue_.push_back({next_id_++, {frame.begin(), frame.end()}});
    return queue_.back().id;
}

Result<SendId, RadioError> CableRadio::send(std::optional<std::uint8_t>, std::span<const std::uint8_t> frame) {
    if (frame.empty() || frame.size() > codec::kModemMaxMessageBytes)
        return fail(RadioError::TooLarge,
                    "a frame of " + std::to_string(frame.size()) + " bytes does not fit one packet");
    return send_command(frame);
}

Result<Ok, RadioError> CableRadio::reply(codec::ModemResponse response) {
    std::array<std::uint8_t, codec::kModemReplyBytes> bytes{};
    (void)codec::encode_reply(response, bytes);
    if (auto w = port_->write(bytes); !w) return fail(RadioError::Port, w.message());
    return Ok{};
}

Result<Ok, RadioError> CableRadio::poll(std::int64_t now_ns, int wait_ms, RadioEvents& out) {
    while (!queue_.empty()) {
        const Outgoing& next = queue_.front();
        std::vector<std::uint8_t> packet(codec::kRbnOverheadBytes + next.frame.size());
        const auto e = codec::encode_rbn(host_address_, next.frame, packet);
        packet.resize(e.size);
        if (auto w = port_->write(packet); !w) return fail(RadioError::Port, w.message());
        ++stats_.sent;
        ++stats_.delivered;
        stats_.bytes_out += packet.size();
        out.sends.push_back({next.id, SendOutcome::Delivered, now_ns});
        queue_.pop_front();
    }
    std::array<std::uint8_t, 1024> buffer{};
    auto r = port_->read(buffer, wait_ms);
    if (!r) return fail(RadioError::Port, r.message());
    for (std::size_t i = 0; i < r.value(); ++i) {
        last_byte_ns_ = now_ns;
        ++stats_.bytes_in;
        const codec::TbnEvent event = parser_.push(buffer[i]);
        if (event == codec::TbnEvent::CommandError) {
            ++stats_.receive_errors;
            if (auto a = reply(codec::kReplyCommandError); !a) return a;
        } else if (event == codec::TbnEvent::Command) {
            // The two replies a modem gives, so the robot's link is free for the next.
            if (auto a = reply(codec::kReplyAccepted); !a) return a;
            if (auto a = reply(codec::kReplyDone); !a) return a;
            const auto message = parser_.message();
            const auto robot = sender_robot(message);
            ++stats_.frames_received;
            out.frames.push_back({now_ns,
                                  static_cast<std::uint16_t>(robot ? address_base_ + *robot : 0),
                                  {message.begin(), message.end()}});
        }
    }
    if (parser_.in_command() && now_ns - last_byte_ns_ >= std::int64_t{codec::line_idle_us(line_)} * 1000 &&
        parser_.line_idle() == codec::TbnEvent::CommandError) {
        ++stats_.receive_errors;
    }
    return Ok{};
}

}  // namespace rd::radio
