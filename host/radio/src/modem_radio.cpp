#include "rd/radio/modem_radio.hpp"

#include "rd/codec/bench_frames.hpp"
#include "rd/codec/flash_frames.hpp"
#include "rd/codec/frame_header.hpp"

namespace rd::radio {
namespace {

constexpr std::size_t kReadChunk = 1024;
constexpr int kMaxReadsPerPoll = 64;

}  // namespace

const char* to_string(SendOutcome outcome) {
    switch (outcome) {
        case SendOutcome::Delivered: return "delivered (P0)";
        case SendOutcome::NoAnswer: return "no answer from the destination (N1)";
        case SendOutcome::NotAccepting: return "destination not accepting (N2)";
        case SendOutcome::BufferFull: return "destination buffer full (N3)";
        case SendOutcome::CommandError: return "modem refused the command (N0)";
        case SendOutcome::NoReply: return "no reply from the modem";
        case SendOutcome::NoFinal: return "the modem took it (P1) but never finished";
        case SendOutcome::Replaced: return "replaced by a newer command frame";
    }
    return "?";
}

std::optional<std::uint8_t> sender_robot(std::span<const std::uint8_t> frame) {
    codec::FrameHeader header{};
    if (codec::read_envelope(frame, header) != codec::DecodeError::Ok) return std::nullopt;
    switch (header.type) {
        case codec::FrameType::Telemetry:
        case codec::FrameType::ParamValue:
        case codec::FrameType::FlashStatus: break;
        default: return std::nullopt;
    }
    const std::uint8_t id = frame[codec::kHeaderSize];
    if (id > codec::kMaxRobotId) return std::nullopt;
    return id;
}

ModemRadio::ModemRadio(std::unique_ptr<SerialPort> port, const ModemRadioConfig& config)
    : port_(std::move(port)), config_(config), receiver_(config.modem) {}

std::uint16_t ModemRadio::address_of(std::uint8_t robot_id) const {
    if (robot_id < learned_.size() && learned_[robot_id]) return *learned_[robot_id];
    return static_cast<std::uint16_t>(config_.address_base + robot_id);
}

SendId ModemRadio::send_command(std::span<const std::uint8_t> frame) {
    if (command_) {
        ++stats_.replaced;
        replaced_.push_back(command_->id);  // reported at the next poll
    }
    command_ = Outgoing{next_id_++, codec::kModemBroadcastAddress, {frame.begin(), frame.end()}};
    return command_->id;
}

Result<SendId, RadioError> ModemRadio::send(std::optional<std::uint8_t> robot_id, std::span<const std::uint8_t> frame) {
    if (frame.empty() || frame.size() > config_.modem.max_message_bytes)
        return fail(RadioError::TooLarge,
                    "a frame of " + std::to_string(frame.size()) + " bytes does not fit one modem packet");
    const std::uint16_t destination = robot_id ? address_of(*robot_id) : codec::kModemBroadcastAddress;
    queue_.push_back({next_id_++, destination, {frame.begin(), frame.end()}});
    return queue_.back().id;
}

void ModemRadio::finish(SendOutcome outcome) {
    if (!in_flight_) return;
    switch (outcome) {
        case SendOutcome::Delivered: ++stats_.delivered; break;
        case SendOutcome::NoAnswer:
        case SendOutcome::NotAccepting:
        case SendOutcome::BufferFull: ++stats_.no_answer; break;
        case SendOutcome::CommandError: ++stats_.command_errors; break;
        case SendOutcome::NoReply: ++stats_.no_reply; break;
        case SendOutcome::NoFinal: ++stats_.no_final; break;
        case SendOutcome::Replaced: break;
    }
    if (out_ != nullptr) out_->sends.push_back({in_flight_->id, outcome, now_ns_});
    in_flight_.reset();
}

void ModemRadio::check_timeouts() {
    if (!in_flight_) return;
    if (!in_flight_->accepted && now_ns_ >= in_flight_->accept_by_ns) {
        finish(SendOutcome::NoReply);
    } else if (in_flight_->accepted && now_ns_ - in_flight_->sent_ns >= config_.reply_timeout_ns) {
        finish(SendOutcome::NoFinal);
    }
}

Result<Ok, RadioError> ModemRadio::start_next() {
    if (in_flight_) return Ok{};
    Outgoing next;
    if (!queue_.empty()) {
        next = std::move(queue_.front());
        queue_.pop_front();
    } else if (command_) {
        next = std::move(*command_);
        command_.reset();
    } else {
        return Ok{};
    }
    std::vector<std::uint8_t> packet(codec::kTbnOverheadBytes + next.frame.size());
    const auto e = codec::encode_tbn(config_.modem, next.destination, next.frame, packet);
    if (e.error != codec::ModemEncodeError::Ok) {
        if (out_ != nullptr) out_->sends.push_back({next.id, SendOutcome::CommandError, now_ns_});
        return fail(RadioError::TooLarge, std::string("cannot frame for the modem: ") + codec::to_string(e.error));
    }
    packet.resize(e.size);
    if (auto w = port_->write(packet); !w) {
        queue_.push_front(std::move(next));  // tried again at the next poll (a replugged modem)
        return fail(RadioError::Port, w.message());
    }
    ++stats_.sent;
    stats_.bytes_out += packet.size();
    // P1 is due once the packet is through the serial line, and 100 ms more.
    const std::int64_t line_ns = static_cast<std::int64_t>(packet.size()) * 10 * 1'000'000'000 /
                                 static_cast<std::int64_t>(config_.modem.baud_rate);
    in_flight_ = InFlight{next.id, now_ns_, now_ns_ + line_ns + config_.accept_timeout_ns, false};
    return Ok{};
}

Result<Ok, RadioError> ModemRadio::poll(std::int64_t now_ns, int wait_ms, RadioEvents& out) {
    now_ns_ = now_ns;
    out_ = &out;
    for (const SendId id : replaced_) out.sends.push_back({id, SendOutcome::Replaced, now_ns});
    replaced_.clear();
    Result<Ok, RadioError> result = Ok{};
    check_timeouts();
    if (auto s = start_next(); !s) result = s;
    std::array<std::uint8_t, kReadChunk> buffer{};
    int wait = wait_ms;
    for (int i = 0; i < kMaxReadsPerPoll; ++i) {
        auto r = port_->read(buffer, wait);
        if (!r) {
            result = fail(RadioError::Port, r.message());
            break;
        }
        if (r.value() == 0) break;
        wait = 0;
        last_byte_ns_ = now_ns_;
        stats_.bytes_in += r.value();
        receiver_.push(std::span<const std::uint8_t>(buffer).first(r.value()), *this);
        // A final reply frees the modem: the next waiting frame goes out at once.
        if (!in_flight_ && result) {
            if (auto s = start_next(); !s) result = s;
        }
    }
    if (auto notice = port_->take_notice(); !notice.empty()) out.notices.push_back(std::move(notice));
    if (receiver_.in_packet() && now_ns_ - last_byte_ns_ >= std::int64_t{codec::line_idle_us(config_.modem)} * 1000)
        receiver_.line_idle(*this);
    out_ = nullptr;
    return result;
}

bool ModemRadio::on_packet(std::uint16_t source, std::span<const std::uint8_t> message) {
    codec::FrameHeader header{};
    if (codec::read_envelope(message, header) == codec::DecodeError::BadCrc) return false;  // rescan the bytes
    if (const auto robot = sender_robot(message)) learned_[*robot] = source;
    ++stats_.frames_received;
    if (out_ != nullptr) out_->frames.push_back({now_ns_, source, {message.begin(), message.end()}});
    return true;
}

void ModemRadio::on_response(codec::ModemResponse response) {
    if (!in_flight_) return;  // a late reply to a send we gave up on
    if (!codec::ends_send(response)) {
        ++stats_.replies_accepted;
        in_flight_->accepted = true;
        return;
    }
    if (response.accepted) return finish(SendOutcome::Delivered);
    switch (response.code) {
        case 0: return finish(SendOutcome::CommandError);
        case 2: return finish(SendOutcome::NotAccepting);
        case 3: return finish(SendOutcome::BufferFull);
        default: return finish(SendOutcome::NoAnswer);
    }
}

void ModemRadio::on_error(codec::ModemRxError error) {
    (void)error;
    ++stats_.receive_errors;
}

}  // namespace rd::radio
