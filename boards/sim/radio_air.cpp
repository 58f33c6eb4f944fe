#include "radio_air.hpp"

#include <algorithm>

namespace rd::simboard {

RadioAir::RadioAir(const AirParams& params) : params_(params), rng_(params.seed) {
    scratch_.resize(codec::kModemMaxMessageBytes);
}

void RadioAir::attach(FutabaModemModel& modem) {
    modems_.push_back(&modem);
    last_copy_.push_back(0);
    out_of_range_.push_back(0);
    waiting_.reserve(modems_.size());
}

void RadioAir::set_out_of_range(const FutabaModemModel& modem, bool out) {
    for (std::size_t i = 0; i < modems_.size(); ++i)
        if (modems_[i] == &modem) out_of_range_[i] = out ? 1 : 0;
}

bool RadioAir::in_range(const FutabaModemModel& modem) const {
    for (std::size_t i = 0; i < modems_.size(); ++i)
        if (modems_[i] == &modem) return out_of_range_[i] == 0;
    return false;
}

Nanos RadioAir::airtime_ns(std::size_t message_bytes) const {
    return params_.packet_overhead_ns + Nanos{message_bytes} * 8u * 1'000'000'000u / params_.air_bps;
}

bool RadioAir::copy_arrives() {
    if (params_.loss_probability <= 0.0f || rng_.unit() >= params_.loss_probability) return true;
    ++stats_.copies_lost;
    return false;
}

bool RadioAir::hand_over(FutabaModemModel& to, Nanos at) {
    const auto message = sender_->outgoing().message();
    std::copy(message.begin(), message.end(), scratch_.begin());
    if (params_.byte_error_probability > 0.0f) {
        for (std::size_t i = 0; i < message.size(); ++i) {
            if (rng_.unit() >= params_.byte_error_probability) continue;
            scratch_[i] = static_cast<std::uint8_t>(scratch_[i] ^ (1u << (rng_.next() % 8)));
            ++stats_.bytes_corrupted;
        }
    }
    return to.deliver(sender_->address(), std::span<const std::uint8_t>(scratch_).first(message.size()), at);
}

void RadioAir::start_next(Nanos at) {
    if (waiting_.empty()) {
        phase_ = Phase::Idle;
        free_since_ns_ = at;
        return;
    }
    sender_ = waiting_.front();
    waiting_.erase(waiting_.begin());
    attempts_left_ = sender_->retransmissions();
    destination_full_ = false;
    ++send_id_;
    phase_ = Phase::Data;
    phase_ends_ns_ = at + airtime_ns(sender_->outgoing().length);
    ++stats_.transmissions;
}

void RadioAir::end_data(Nanos at) {
    stats_.busy_ns += airtime_ns(sender_->outgoing().length);
    const std::uint16_t destination = sender_->outgoing().destination;
    if (destination == codec::kModemBroadcastAddress) {
        for (std::size_t i = 0; i < modems_.size(); ++i) {
            FutabaModemModel& m = *modems_[i];
            if (&m == sender_ || last_copy_[i] == send_id_ || out_of_range_[i] != 0 || !in_range(*sender_) ||
                !copy_arrives())
                continue;
            if (hand_over(m, at)) last_copy_[i] = send_id_;
        }
        if (attempts_left_ > 0) {
            --attempts_left_;
            phase_ends_ns_ = at + airtime_ns(sender_->outgoing().length);
            ++stats_.transmissions;
            return;
        }
        sender_->finish_send(codec::kReplyDone, at);
        start_next(at);
        return;
    }
    FutabaModemModel* to = nullptr;
    for (FutabaModemModel* m : modems_)
        if (m != sender_ && m->address() == destination) to = m;
    if (to != nullptr && in_range(*to) && in_range(*sender_) && copy_arrives()) {
        destination_full_ = !hand_over(*to, at);
        phase_ = Phase::Ack;  // the destination answers either way: taken, or buffer full
        phase_ends_ns_ = at + params_.ack_ns;
        stats_.busy_ns += params_.ack_ns;
        return;
    }
    // No ack: wait as long as one would take, then send again or give up.
    if (attempts_left_ > 0) {
        --attempts_left_;
        phase_ends_ns_ = at + params_.ack_ns + airtime_ns(sender_->outgoing().length);
        ++stats_.transmissions;
        return;
    }
    sender_->finish_send(codec::kReplyNoAnswer, at + params_.ack_ns);
    start_next(at + params_.ack_ns);
}

void RadioAir::advance(Nanos now) {
    for (FutabaModemModel* m : modems_)
        if (m->poll(now)) waiting_.push_back(m);
    for (;;) {
        if (phase_ == Phase::Idle) {
            if (waiting_.empty()) return;
            start_next(std::max(now, free_since_ns_));
            continue;
        }
        if (phase_ends_ns_ > now) return;
        const Nanos at = phase_ends_ns_;
        if (phase_ == Phase::Data) {
            end_data(at);
        } else {
            sender_->finish_send(destination_full_ ? codec::kReplyBufferFull : codec::kReplyDone, at);
            start_next(at);
        }
    }
}

}  // namespace rd::simboard
