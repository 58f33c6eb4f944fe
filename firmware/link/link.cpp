#include "link/link.hpp"

#include <algorithm>
#include <array>

#include "control/timing.hpp"

namespace rd::fw {
namespace {

constexpr float kQualityWeight = 1.0f / 32.0f;  // about the last 32 frames
constexpr std::size_t kUartChunk = 64;
constexpr std::size_t kMaxChunksPerStep = 4;  // 256 bytes/ms: far above the modem's rate
constexpr std::size_t kMaxTbnFrameBytes =
    std::max({codec::kTelemetryFrameBytes, codec::kParamValueFrameBytes, codec::kFlashStatusFrameBytes});

}  // namespace

const char* to_string(LinkState state) {
    switch (state) {
        case LinkState::NoLink: return "no-link";
        case LinkState::Active: return "active";
        case LinkState::Lost: return "lost";
    }
    return "?";
}

Link::Link(hal::Uart& uart) : uart_(uart), receiver_(codec::ModemConfig{}) {}

bool Link::valid(const LinkConfig& config) {
    return config.robot_id <= codec::kMaxRobotId && config.failsafe_timeout_ms != 0;
}

bool Link::configure(const LinkConfig& config) {
    if (!valid(config)) return false;
    config_ = config;
    receiver_ = codec::ModemReceiver(config.modem);
    status_ = {};
    fresh_command_ = false;
    commands_fresh_ = false;
    have_sequence_ = false;
    awaiting_response_ = false;
    request_count_ = 0;
    last_kick_ = last_dribble_ = last_wheel_ = last_write_ = {};
    write_reply_ready_ = false;
    reply_pending_ = false;
    return true;
}

bool Link::reconfigure(const LinkConfig& config) {
    if (!valid(config)) return false;
    const bool new_identity = config.team_id != config_.team_id || config.robot_id != config_.robot_id;
    const codec::ModemConfig modem = config_.modem;
    config_ = config;
    config_.modem = modem;  // the receiver was built for these
    if (new_identity) {
        fresh_command_ = false;
        commands_fresh_ = false;
        have_sequence_ = false;
    }
    return true;
}

void Link::step(hal::Micros now_us) {
    now_us_ = now_us;
    packets_this_step_ = 0;
    std::array<std::uint8_t, kUartChunk> chunk{};
    for (std::size_t i = 0; i < kMaxChunksPerStep; ++i) {
        const std::size_t n = uart_.read(chunk);
        if (n == 0) break;
        last_byte_us_ = now_us;
        receiver_.push(std::span<const std::uint8_t>(chunk).first(n), *this);
    }
    if (receiver_.in_packet() && hal::elapsed_us(now_us, last_byte_us_) >= codec::line_idle_us(config_.modem)) {
        receiver_.line_idle(*this);
    }
    if (awaiting_response_ && timed_out(now_us, sent_at_us_, config_.response_timeout_ms)) {
        awaiting_response_ = false;
    }
    if (reply_pending_ && !awaiting_response_) {
        reply_pending_ = false;
        if (transmit(pending_reply_.frame(), now_us)) {
            ++status_.counters.replies_sent;
        } else {
            ++status_.counters.replies_dropped;
        }
    }
    if (commands_fresh_ && timed_out(now_us, last_command_us_, config_.failsafe_timeout_ms)) {
        commands_fresh_ = false;
    }
    if (status_.state == LinkState::Active && timed_out(now_us, last_valid_us_, config_.failsafe_timeout_ms)) {
        status_.state = find_link_transition(status_.state, LinkEvent::Timeout);
    }
}

bool Link::take_command(codec::RobotCommand& out) {
    if (!fresh_command_) return false;
    fresh_command_ = false;
    out = command_;
    return true;
}

bool Link::take_request(HostRequest& out) {
    if (request_count_ == 0) return false;
    out = requests_[request_head_];
    request_head_ = (request_head_ + 1) % kHostRequestQueue;
    --request_count_;
    return true;
}

void Link::seen(bool valid) { status_.quality += kQualityWeight * ((valid ? 1.0f : 0.0f) - status_.quality); }

void Link::accept_frame() {
    last_valid_us_ = now_us_;
    status_.state = find_link_transition(status_.state, LinkEvent::ValidFrame);
    seen(true);
}

bool Link::repeats(const SeenFrame& frame, std::uint16_t sequence, std::uint16_t crc) const {
    return frame.valid && frame.sequence == sequence && frame.crc == crc &&
           !timed_out(now_us_, frame.at_us, config_.duplicate_window_ms);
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
    if (header.type == codec::FrameType::ParamWrite && repeats(last_write_, header.sequence, crc)) {
        ++c.duplicates;
        if (write_reply_ready_) (void)queue_reply(write_reply_);
        return true;
    }
    if (header.team_id != config_.team_id) {
        ++c.wrong_team;
        return true;  // not ours: neither good nor bad for our link quality
    }
    switch (header.type) {
        case codec::FrameType::Command: return on_command(message, header);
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

bool Link::on_command(std::span<const std::uint8_t> message, const codec::FrameHeader& header) {
    auto& c = status_.counters;
    if (codec::decode_command_body(message, header, frame_) != codec::DecodeError::Ok) {
        ++c.decode_errors;
        seen(false);
        return true;
    }
    // Stale check first: an old frame says nothing about our robot now.
    if (have_sequence_ && commands_fresh_ && !codec::sequence_newer(frame_.sequence, status_.last_sequence)) {
        ++c.stale;
        seen(false);
        return true;
    }
    for (const auto& robot : frame_.active()) {
        if (robot.robot_id != config_.robot_id) continue;
        command_ = robot;
        fresh_command_ = true;
        commands_fresh_ = true;
        have_sequence_ = true;
        status_.last_sequence = frame_.sequence;
        last_command_us_ = now_us_;
        accept_frame();
        ++c.accepted;
        return true;
    }
    ++c.not_addressed;
    return true;
}

void Link::on_host_frame(std::span<const std::uint8_t> message, const codec::FrameHeader& header, std::uint16_t crc) {
    auto& c = status_.counters;
    HostRequest r{};
    r.team_id = header.team_id;
    r.sequence = header.sequence;
    codec::DecodeError e = codec::DecodeError::Ok;
    SeenFrame* memory = nullptr;  // kinds whose resends must not act twice
    std::uint32_t* counter = nullptr;
    switch (header.type) {
        case codec::FrameType::BenchKick:
            r.kind = HostRequestKind::BenchKick;
            e = codec::decode_bench_kick(message, r.kick);
            r.robot_id = r.kick.robot_id;
            memory = &last_kick_;
            counter = &c.bench_kicks;
            break;
        case codec::FrameType::BenchDribble:
            r.kind = HostRequestKind::BenchDribble;
            e = codec::decode_bench_dribble(message, r.dribble);
            r.robot_id = r.dribble.robot_id;
            memory = &last_dribble_;
            counter = &c.bench_dribbles;
            break;
        case codec::FrameType::BenchWheel:
            r.kind = HostRequestKind::BenchWheel;
            e = codec::decode_bench_wheel(message, r.wheel);
            r.robot_id = r.wheel.robot_id;
            memory = &last_wheel_;
            counter = &c.bench_wheels;
            break;
        case codec::FrameType::ParamRead: {
            r.kind = HostRequestKind::ParamRead;
            codec::ParamRead read{};
            e = codec::decode_param_read(message, read);
            r.robot_id = read.robot_id;
            r.parameter_id = read.parameter_id;
            counter = &c.param_reads;
            break;
        }
        default: {  // ParamWrite
            r.kind = HostRequestKind::ParamWrite;
            codec::ParamWrite write{};
            e = codec::decode_param_write(message, write);
            r.robot_id = write.robot_id;
            r.parameter_id = write.parameter_id;
            r.value = write.value;
            memory = &last_write_;
            counter = &c.param_writes;
            break;
        }
    }
    if (e != codec::DecodeError::Ok) {
        ++c.decode_errors;
        seen(false);
        return;
    }
    if (r.robot_id != config_.robot_id) {
        ++c.not_addressed;
        return;
    }
    accept_frame();  // the host talking to us, resend or not
    if (memory != nullptr && repeats(*memory, header.sequence, crc)) {
        ++c.duplicates;
        return;
    }
    if (request_count_ == kHostRequestQueue) {
        ++c.requests_dropped;  // not remembered either: the host's resend will be acted on
        return;
    }
    requests_[(request_head_ + request_count_) % kHostRequestQueue] = r;
    ++request_count_;
    if (memory != nullptr) *memory = {true, header.sequence, crc, now_us_};
    if (memory == &last_write_) write_reply_ready_ = false;
    ++*counter;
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

void Link::on_response(codec::ModemResponse response) {
    // The modem answers twice per send: P1 (or P2, at a repeater) while it is still
    // sending, then P0 or an N code. Only the second frees it.
    if (!codec::ends_send(response)) return;
    awaiting_response_ = false;
    if (response.accepted) return;
    if (response.code == 0) {
        ++status_.counters.modem_command_errors;  // our command was malformed
    } else {
        ++status_.counters.modem_refused;  // the air: no answer, not accepting, buffer full
    }
}

void Link::on_error(codec::ModemRxError error) {
    (void)error;  // the receiver keeps per-kind counts; the link keeps the total
    ++status_.counters.modem_errors;
    seen(false);
}

bool Link::transmit(std::span<const std::uint8_t> frame, hal::Micros now_us) {
    std::array<std::uint8_t, kMaxTbnFrameBytes + codec::kTbnOverheadBytes> packet{};
    const auto tbn = codec::encode_tbn(config_.modem, config_.host_address, frame, packet);
    if (tbn.error != codec::ModemEncodeError::Ok) return false;
    if (uart_.write(std::span<const std::uint8_t>(packet).first(tbn.size)) != tbn.size) return false;
    awaiting_response_ = true;
    sent_at_us_ = now_us;
    return true;
}

bool Link::send_telemetry(codec::Telemetry telemetry, hal::Micros now_us) {
    if (awaiting_response_) {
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
    if (!transmit(std::span<const std::uint8_t>(frame).first(encoded.size), now_us)) return false;
    ++status_.counters.telemetry_sent;
    return true;
}

bool Link::send_param_value(const HostRequest& request, codec::ParamStatus status, float value, hal::Micros now_us) {
    now_us_ = now_us;
    const codec::ParamValue answer{request.team_id,      request.sequence, request.robot_id,
                                   request.parameter_id, status,           value};
    ReplyBytes frame{};
    const auto encoded = codec::encode_param_value(answer, frame.bytes);
    if (encoded.error != codec::EncodeError::Ok) {
        ++status_.counters.replies_dropped;
        return false;
    }
    frame.size = encoded.size;
    if (request.kind == HostRequestKind::ParamWrite && last_write_.valid && last_write_.sequence == request.sequence) {
        write_reply_ = frame;
        write_reply_ready_ = true;
    }
    return queue_reply(frame);
}

bool Link::send_flash_status(codec::FlashStatus status, std::uint16_t query_sequence, hal::Micros now_us) {
    now_us_ = now_us;
    status.team_id = config_.team_id;
    status.robot_id = config_.robot_id;
    status.sequence = query_sequence;
    ReplyBytes frame{};
    const auto encoded = codec::encode_flash_status(status, frame.bytes);
    if (encoded.error != codec::EncodeError::Ok) {
        ++status_.counters.replies_dropped;
        return false;
    }
    frame.size = encoded.size;
    return queue_reply(frame);
}

bool Link::queue_reply(const ReplyBytes& frame) {
    auto& c = status_.counters;
    if (!awaiting_response_) {
        if (transmit(frame.frame(), now_us_)) {
            ++c.replies_sent;
            return true;
        }
        ++c.replies_dropped;
        return false;
    }
    if (reply_pending_) {
        ++c.replies_dropped;
        return false;
    }
    pending_reply_ = frame;
    reply_pending_ = true;
    return true;
}

}  // namespace rd::fw
