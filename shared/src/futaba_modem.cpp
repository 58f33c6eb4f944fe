#include "rd/codec/futaba_modem.hpp"

#include <algorithm>

#include "decimal_field.hpp"

namespace rd::codec {
namespace {

using detail::is_digit;

constexpr std::size_t kMessageOffset = 3 + kModemAddressDigits + kModemLengthDigits;

}  // namespace

const char* to_string(ModemEncodeError error) {
    switch (error) {
        case ModemEncodeError::Ok: return "ok";
        case ModemEncodeError::BadAddress: return "bad modem address";
        case ModemEncodeError::EmptyMessage: return "empty message";
        case ModemEncodeError::MessageTooLong: return "message too long for one modem packet";
        case ModemEncodeError::BufferTooSmall: return "buffer too small";
    }
    return "unknown modem encode error";
}

const char* to_string(ModemRxError error) {
    switch (error) {
        case ModemRxError::BadDigit: return "bad digit";
        case ModemRxError::BadLength: return "bad length";
        case ModemRxError::BadSource: return "source address 255";
        case ModemRxError::MissingTerminator: return "missing CR LF";
        case ModemRxError::Truncated: return "truncated packet";
        case ModemRxError::Rejected: return "message rejected by its consumer";
        case ModemRxError::Count: break;
    }
    return "unknown modem receive error";
}

ModemEncodeResult encode_tbn(const ModemConfig& config, std::uint16_t destination,
                             std::span<const std::uint8_t> message, std::span<std::uint8_t> out) {
    const bool station = destination <= config.max_destination && destination <= kModemMaxStation;
    if (destination != kModemBroadcastAddress && !station) return {ModemEncodeError::BadAddress, 0};
    if (message.empty()) return {ModemEncodeError::EmptyMessage, 0};
    if (message.size() > config.max_message_bytes || message.size() > kModemMaxMessageBytes) {
        return {ModemEncodeError::MessageTooLong, 0};
    }
    const std::size_t size = kTbnOverheadBytes + message.size();
    if (out.size() < size) return {ModemEncodeError::BufferTooSmall, 0};
    return {ModemEncodeError::Ok, detail::write_packet(out, "@TBN", destination, message)};
}

ModemReceiver::ModemReceiver(const ModemConfig& config)
    : max_message_bytes_(
          static_cast<std::uint16_t>(std::min<std::size_t>(config.max_message_bytes, kModemMaxMessageBytes))) {}

void ModemReceiver::push(std::uint8_t byte, ModemSink& sink) {
    feed(byte, sink);
    while (replay_pos_ < replay_len_) feed(replay_[replay_pos_++], sink);
    replay_pos_ = replay_len_ = 0;
}

void ModemReceiver::push(std::span<const std::uint8_t> bytes, ModemSink& sink) {
    for (const std::uint8_t b : bytes) push(b, sink);
}

void ModemReceiver::line_idle(ModemSink& sink) {
    if (state_ == State::Hunt) return;
    ++stats_.errors[static_cast<std::size_t>(ModemRxError::Truncated)];
    sink.on_error(ModemRxError::Truncated);
    restart();
}

void ModemReceiver::restart() {
    state_ = State::Hunt;
    raw_len_ = 0;
    digits_ = 0;
    address_ = 0;
    length_ = 0;
}

void ModemReceiver::fail(ModemRxError error, ModemSink& sink) {
    ++stats_.errors[static_cast<std::size_t>(error)];
    sink.on_error(error);
    rescan_after_start();
}

void ModemReceiver::false_start() { rescan_after_start(); }

void ModemReceiver::rescan_after_start() {
    ++stats_.garbage_bytes;  // the start byte itself
    // Rescan everything after the failed start byte, ahead of what was still queued.
    // Bytes in flight (raw + queued) never exceed kMaxRawBytes + 1, so this fits.
    const std::size_t rescan = raw_len_ - 1;
    const std::size_t queued = replay_len_ - replay_pos_;
    const auto queued_first = replay_.begin() + static_cast<std::ptrdiff_t>(replay_pos_);
    const auto queued_last = replay_.begin() + static_cast<std::ptrdiff_t>(replay_len_);
    if (rescan <= replay_pos_) {
        std::copy(queued_first, queued_last, replay_.begin() + static_cast<std::ptrdiff_t>(rescan));
    } else {
        std::copy_backward(queued_first, queued_last, replay_.begin() + static_cast<std::ptrdiff_t>(rescan + queued));
    }
    std::copy(raw_.begin() + 1, raw_.begin() + static_cast<std::ptrdiff_t>(raw_len_), replay_.begin());
    replay_pos_ = 0;
    replay_len_ = rescan + queued;
    restart();
}

void ModemReceiver::feed(std::uint8_t byte, ModemSink& sink) {
    if (state_ == State::Hunt) {
        if (byte == 'R' || byte == 'P' || byte == 'N') {
            raw_[0] = byte;
            raw_len_ = 1;
            if (byte == 'R') {
                state_ = State::HeaderB;
            } else {
                response_ = {byte == 'P', 0};
                state_ = State::ResponseDigit;
            }
        } else if (byte != '\r' && byte != '\n') {
            ++stats_.garbage_bytes;
        }
        return;
    }
    raw_[raw_len_++] = byte;
    switch (state_) {
        case State::Hunt: break;
        case State::HeaderB:
            if (byte == 'B') {
                state_ = State::HeaderN;
            } else {
                false_start();
            }
            break;
        case State::HeaderN:
            if (byte == 'N') {
                state_ = State::Address;
            } else {
                false_start();
            }
            break;
        case State::Address:
            if (!is_digit(byte)) {
                fail(ModemRxError::BadDigit, sink);
                break;
            }
            address_ = static_cast<std::uint16_t>(address_ * 10 + (byte - '0'));
            if (++digits_ == kModemAddressDigits) {
                digits_ = 0;
                if (address_ > kModemMaxStation) {
                    fail(ModemRxError::BadSource, sink);
                    break;
                }
                state_ = State::Length;
            }
            break;
        case State::Length:
            if (!is_digit(byte)) {
                fail(ModemRxError::BadDigit, sink);
                break;
            }
            length_ = static_cast<std::uint16_t>(length_ * 10 + (byte - '0'));
            if (++digits_ == kModemLengthDigits) {
                digits_ = 0;
                if (length_ == 0 || length_ > max_message_bytes_) {
                    fail(ModemRxError::BadLength, sink);
                    break;
                }
                state_ = State::Message;
            }
            break;
        case State::Message:
            if (raw_len_ == kMessageOffset + length_) state_ = State::TrailerCr;
            break;
        case State::TrailerCr:
            if (byte == '\r') {
                state_ = State::TrailerLf;
            } else {
                fail(ModemRxError::MissingTerminator, sink);
            }
            break;
        case State::TrailerLf:
            if (byte != '\n') {
                fail(ModemRxError::MissingTerminator, sink);
                break;
            }
            if (!sink.on_packet(address_, std::span<const std::uint8_t>(raw_).subspan(kMessageOffset, length_))) {
                fail(ModemRxError::Rejected, sink);
                break;
            }
            ++stats_.packets;
            restart();
            break;
        case State::ResponseDigit:
            if (!is_digit(byte)) {
                false_start();
                break;
            }
            response_.code = static_cast<std::uint8_t>(byte - '0');
            state_ = State::ResponseCr;
            break;
        case State::ResponseCr:
            if (byte == '\r') {
                state_ = State::ResponseLf;
            } else {
                false_start();
            }
            break;
        case State::ResponseLf:
            if (byte != '\n') {
                false_start();
                break;
            }
            ++stats_.responses;
            sink.on_response(response_);
            restart();
            break;
    }
}

}  // namespace rd::codec
