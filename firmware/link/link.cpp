#include "link/link.hpp"

#include <array>

namespace rd::fw {
namespace {

constexpr float kQualityWeight = 1.0f / 32.0f;  // about the last 32 frames

}  // namespace

const char* to_string(LinkState state) {
    switch (state) {
        case LinkState::NoLink: return "no-link";
        case LinkState::Active: return "active";
        case LinkState::Lost: return "lost";
    }
    return "?";
}

Link::Link(hal::Uart& uart) : intake_(uart), replies_(uart) {}

bool Link::valid(const LinkConfig& config) {
    return config.robot_id <= codec::kMaxRobotId && config.failsafe_timeout_ms != 0;
}

bool Link::configure(const LinkConfig& config) {
    if (!valid(config)) return false;
    config_ = config;
    intake_.configure(config.modem);
    status_ = {};
    failsafe_.reset();
    commands_.forget();
    requests_.reset();
    replies_.reset();
    return true;
}

bool Link::reconfigure(const LinkConfig& config) {
    if (!valid(config)) return false;
    const bool new_identity = config.team_id != config_.team_id || config.robot_id != config_.robot_id;
    const codec::ModemConfig modem = config_.modem;
    config_ = config;
    config_.modem = modem;  // the receiver was built for these
    if (new_identity) {
        commands_.forget();
        failsafe_.forget_commands();
    }
    return true;
}

void Link::step(hal::Micros now_us) {
    now_us_ = now_us;
    packets_this_step_ = 0;
    intake_.step(now_us, config_.modem, *this);
    replies_.step(now_us, config_, status_.counters);
    status_.state = failsafe_.step(now_us, config_.failsafe_timeout_ms);
}

void Link::seen(bool valid) { status_.quality += kQualityWeight * ((valid ? 1.0f : 0.0f) - status_.quality); }

void Link::accept_frame() {
    status_.state = failsafe_.valid_frame(now_us_);
    seen(true);
}

bool Link::on_packet(std::uint16_t source, std::span<const std::uint8_t> message) {
    (void)source;  // any modem may relay the host; the team id is what identifies it
    auto& c = status_.counters;
    ++packets_this_step_;
    codec::FrameHeader header{};
    const auto envelope = codec::read_envelope(message, header);
    if (envelope == codec::DecodeError::BadCrc) {
        ++c.bad_crc;
        seen(false);
        return false;  // damaged: let the receiver rescan the bytes
    }
    if (envelope != codec::DecodeError::Ok) {
        ++c.decode_errors;
        seen(false);
        return true;
    }
    const std::size_t n = message.size();  // read_envelope checked n >= header + CRC
    const auto crc = static_cast<std::uint16_t>((message[n - 2] << 8) | message[n - 1]);
    // A resent parameter write is answered as the original was, before the team check:
    // the original may have changed our team or robot id.
    if (header.type == codec::FrameType::ParamWrite &&
        requests_.resends_write(header.sequence, crc, now_us_, config_.duplicate_window_ms)) {
        ++c.duplicates;
        if (const ReplyFrame* reply = requests_.write_reply()) (void)send_reply(*reply, now_us_);
        return true;
    }
    if (header.team_id != config_.team_id) {
        ++c.wrong_team;
        return true;  // not ours: neither good nor bad for our link quality
    }
    switch (header.type) {
        case codec::FrameType::Command: on_command(message, header); return true;
        case codec::FrameType::BenchKick:
        case codec::FrameType::BenchDribble:
        case codec::FrameType::ParamRead:
        case codec::FrameType::ParamWrite:
        case codec::FrameType::BenchWheel: on_host_frame(message, header, crc); return true;
        case codec::FrameType::FlashBegin:
        case codec::FrameType::FlashData:
        case codec::FrameType::FlashQuery:
        case codec::FrameType::FlashCommit:
        case codec::FrameType::FlashRestart:
        case codec::FrameType::FlashAbort: on_flash_frame(message, header); return true;
        case codec::FrameType::Telemetry:
        case codec::FrameType::ParamValue:
        case codec::FrameType::FlashStatus: break;
    }
    ++c.other_frames;
    return true;
}

void Link::on_command(std::span<const std::uint8_t> message, const codec::FrameHeader& header) {
    auto& c = status_.counters;
    switch (commands_.accept(message, header, config_.robot_id, failsafe_.commanded(), status_.last_sequence)) {
        case CommandVerdict::Accepted:
            status_.last_sequence = commands_.sequence();
            failsafe_.command(now_us_);
            accept_frame();
            ++c.accepted;
            return;
        case CommandVerdict::Malformed: ++c.decode_errors; break;
        case CommandVerdict::Stale: ++c.stale; break;
        case CommandVerdict::NotAddressed: ++c.not_addressed; return;
    }
    seen(false);
}

void Link::on_host_frame(std::span<const std::uint8_t> message, const codec::FrameHeader& header, std::uint16_t crc) {
    auto& c = status_.counters;
    switch (requests_.on_frame(message, header, crc, config_, now_us_, c)) {
        case HostFrameVerdict::Addressed: accept_frame(); return;  // the host talking to us, resend or not
        case HostFrameVerdict::Malformed:
            ++c.decode_errors;
            seen(false);
            return;
        case HostFrameVerdict::NotAddressed: ++c.not_addressed; return;
    }
}

void Link::on_flash_frame(std::span<const std::uint8_t> message, const codec::FrameHeader& header) {
    auto& c = status_.counters;
    codec::DecodeError e = codec::DecodeError::Ok;
    bool ours = true;
    if (header.type == codec::FrameType::FlashData) {
        codec::FlashData data{};
        e = codec::decode_flash_data(message, data);
        if (e == codec::DecodeError::Ok && flash_sink_ != nullptr) flash_sink_->on_flash_data(data);
    } else if (header.type == codec::FrameType::FlashBegin) {
        codec::FlashBegin begin{};
        e = codec::decode_flash_begin(message, begin);
        ours = codec::robot_in_mask(begin.robots, config_.robot_id);
        if (e == codec::DecodeError::Ok && ours && flash_sink_ != nullptr) flash_sink_->on_flash_begin(begin);
    } else {
        codec::FlashControl control{};
        e = codec::decode_flash_control(message, control);
        ours = codec::robot_in_mask(control.robots, config_.robot_id);
        if (e == codec::DecodeError::Ok && ours && flash_sink_ != nullptr) flash_sink_->on_flash_control(control);
    }
    if (e != codec::DecodeError::Ok) {
        ++c.decode_errors;
        seen(false);
        return;
    }
    if (!ours) {
        ++c.not_addressed;
        return;
    }
    seen(true);
    ++c.flash_frames;
}

void Link::on_response(codec::ModemResponse response) { replies_.on_response(response, status_.counters); }

void Link::on_error(codec::ModemRxError error) {
    (void)error;  // the receiver keeps per-kind counts; the link keeps the total
    ++status_.counters.modem_errors;
    seen(false);
}

bool Link::send_telemetry(codec::Telemetry telemetry, hal::Micros now_us) {
    if (replies_.awaiting_response()) {
        ++status_.counters.telemetry_skipped;
        return false;
    }
    telemetry.team_id = config_.team_id;
    telemetry.robot_id = config_.robot_id;
    telemetry.sequence = telemetry_sequence_++;
    telemetry.last_command_sequence = status_.last_sequence;
    telemetry.link_quality = status_.quality;
    std::array<std::uint8_t, codec::kTelemetryFrameBytes> frame{};
    const auto encoded = codec::encode_telemetry(telemetry, frame);
    if (encoded.error != codec::EncodeError::Ok) return false;
    if (!replies_.transmit(std::span<const std::uint8_t>(frame).first(encoded.size), config_, now_us)) return false;
    ++status_.counters.telemetry_sent;
    return true;
}

bool Link::send_param_value(const HostRequest& request, codec::ParamStatus status, float value, hal::Micros now_us) {
    now_us_ = now_us;
    const codec::ParamValue answer{request.team_id,      request.sequence, request.robot_id,
                                   request.parameter_id, status,           value};
    ReplyFrame frame{};
    const auto encoded = codec::encode_param_value(answer, frame.bytes);
    if (encoded.error != codec::EncodeError::Ok) {
        ++status_.counters.replies_dropped;
        return false;
    }
    frame.size = encoded.size;
    requests_.remember_reply(request, frame);
    return send_reply(frame, now_us);
}

bool Link::send_flash_status(codec::FlashStatus status, std::uint16_t query_sequence, hal::Micros now_us) {
    now_us_ = now_us;
    status.team_id = config_.team_id;
    status.robot_id = config_.robot_id;
    status.sequence = query_sequence;
    ReplyFrame frame{};
    const auto encoded = codec::encode_flash_status(status, frame.bytes);
    if (encoded.error != codec::EncodeError::Ok) {
        ++status_.counters.replies_dropped;
        return false;
    }
    frame.size = encoded.size;
    return send_reply(frame, now_us);
}

bool Link::send_reply(const ReplyFrame& frame, hal::Micros now_us) {
    return replies_.queue(frame, config_, now_us, status_.counters);
}

}  // namespace rd::fw
