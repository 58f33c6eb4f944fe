#include "ballsense/ball_sense.hpp"

namespace rd::fw {

bool BallSense::valid(const BallSenseConfig& config) {
    return config.block_ratio > 0.0f && config.block_ratio < 1.0f && config.baseline_alpha > 0.0f &&
           config.debounce_samples != 0 && config.rail_low_counts < config.rail_high_counts;
}

bool BallSense::configure(const BallSenseConfig& config) {
    if (!valid(config)) return false;
    config_ = config;
    pairs_ = {};
    status_ = {};
    status_.baseline_counts.fill(config.baseline_initial_counts);
    emitters_on_ = false;
    have_off_ = false;
    ir_.set_emitters(false);
    return true;
}

bool BallSense::reconfigure(const BallSenseConfig& config) {
    if (!valid(config)) return false;
    config_ = config;
    return true;
}

void BallSense::step(hal::Micros now_us) {
    const auto readings = ir_.read_receivers();
    if (emitters_on_) {
        if (have_off_) {
            for (std::size_t i = 0; i < kIrPairCount; ++i) evaluate(i, readings[i], now_us);
            summarise();
        }
    } else {
        for (std::size_t i = 0; i < kIrPairCount; ++i) pairs_[i].off_counts = readings[i];
        have_off_ = true;
    }
    emitters_on_ = !emitters_on_;
    ir_.set_emitters(emitters_on_);
}

void BallSense::evaluate(std::size_t i, std::uint16_t on_counts, hal::Micros now_us) {
    Pair& p = pairs_[i];
    const auto bit = static_cast<std::uint8_t>(1u << i);
    const float signal = static_cast<float>(on_counts) - static_cast<float>(p.off_counts);
    status_.signal_counts[i] = signal;

    const auto at_rail_counts = [&](std::uint16_t c) {
        return c <= config_.rail_low_counts || c >= config_.rail_high_counts;
    };
    const bool at_rail = at_rail_counts(on_counts) && at_rail_counts(p.off_counts);
    if (p.at_rail.update(at_rail, now_us, config_.receiver_dead_timeout_ms)) {
        status_.receiver_dead_mask = static_cast<std::uint8_t>(status_.receiver_dead_mask | bit);
    } else if (!at_rail) {
        status_.receiver_dead_mask = static_cast<std::uint8_t>(status_.receiver_dead_mask & ~bit);
    }

    const bool dark = !at_rail && signal < static_cast<float>(config_.dead_signal_counts);
    if (p.dark.update(dark, now_us, config_.emitter_dead_timeout_ms)) {
        status_.emitter_dead_mask = static_cast<std::uint8_t>(status_.emitter_dead_mask | bit);
    } else if (!dark) {
        status_.emitter_dead_mask = static_cast<std::uint8_t>(status_.emitter_dead_mask & ~bit);
    }

    float& baseline = status_.baseline_counts[i];
    const bool looks_blocked = signal < config_.block_ratio * baseline;
    // The baseline learns only from unblocked samples, so a held ball is not learnt.
    if (!looks_blocked && !p.blocked) baseline += config_.baseline_alpha * (signal - baseline);
    if (looks_blocked != p.blocked) {
        if (++p.disagree >= config_.debounce_samples) {
            p.blocked = looks_blocked;
            p.disagree = 0;
        }
    } else {
        p.disagree = 0;
    }
}

void BallSense::summarise() {
    const auto dead = static_cast<std::uint8_t>(status_.emitter_dead_mask | status_.receiver_dead_mask);
    std::uint8_t mask = 0;
    float lateral_sum = 0.0f;
    unsigned blocked = 0;
    for (std::size_t i = 0; i < kIrPairCount; ++i) {
        const auto bit = static_cast<std::uint8_t>(1u << i);
        if (pairs_[i].blocked && (dead & bit) == 0) {
            mask = static_cast<std::uint8_t>(mask | bit);
            lateral_sum += config_.pair_lateral_m[i];
            ++blocked;
        }
    }
    status_.blocked_mask = mask;
    status_.ball_detected = blocked > 0;
    status_.ball_lateral_m = blocked > 0 ? lateral_sum / static_cast<float>(blocked) : 0.0f;
}

}  // namespace rd::fw
