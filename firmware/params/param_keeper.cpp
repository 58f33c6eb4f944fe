#include "params/param_keeper.hpp"

#include "control/timing.hpp"

namespace rd::fw {

const char* to_string(ParamBoot boot) {
    switch (boot) {
        case ParamBoot::Loaded: return "loaded";
        case ParamBoot::Defaults: return "defaults";
        case ParamBoot::Corrupt: return "corrupt";
        case ParamBoot::FlashError: return "flash-error";
    }
    return "?";
}

bool ParamKeeper::configure(const ParamKeeperConfig& config) {
    ParamKeeperConfig c = config;
    c.journal.max_payload_bytes = static_cast<std::uint32_t>(kMaxParamBlockBytes);
    usable_ = false;
    if (c.max_retries == 0 || !journal_.configure(c.journal)) return false;
    config_ = c;
    status_ = {};
    return true;
}

ParamBoot ParamKeeper::load(RobotConfig& config) {
    std::size_t size = 0;
    encoded_ = false;  // block_ is the load buffer too
    const JournalLoad loaded = journal_.load(block_, size);
    status_.store_failed = false;
    usable_ = loaded == JournalLoad::Ok || loaded == JournalLoad::Empty;
    if (loaded == JournalLoad::Empty) {
        status_.boot = ParamBoot::Defaults;
    } else if (loaded != JournalLoad::Ok) {
        status_.boot = ParamBoot::FlashError;
    } else {
        status_.block = decode_param_block(std::span<const std::uint8_t>(block_).first(size), config);
        status_.boot = status_.block == ParamLoad::Ok ? ParamBoot::Loaded : ParamBoot::Corrupt;
    }
    return status_.boot;
}

void ParamKeeper::step(hal::Micros now_us, const RobotConfig& config, std::uint32_t generation, bool may_start) {
    if (!usable_) return;
    if (generation != seen_generation_) {
        seen_generation_ = generation;
        changed_at_us_ = now_us;
    }
    if (journal_.status().busy) {
        journal_.step(now_us);
        if (journal_.status().busy) return;
        const bool ok = journal_.status().last_error == JournalError::None;
        if (ok) {
            status_.stored_generation = storing_generation_;
            retries_ = 0;
        } else {
            ++retries_;
            failed_at_us_ = now_us;
        }
        status_.store_failed = !ok;
    }
    if (generation == status_.stored_generation) {
        status_.store_failed = false;
        return;
    }
    if (generation != storing_generation_) retries_ = 0;  // a new change earns fresh attempts
    if (retries_ > config_.max_retries || !may_start) return;
    if (!timed_out(now_us, changed_at_us_, config_.settle_ms)) return;
    if (retries_ > 0 && !timed_out(now_us, failed_at_us_, config_.retry_after_ms)) return;
    if (!encoded_ || storing_generation_ != generation) {
        block_size_ = encode_param_block(config, block_);
        storing_generation_ = generation;
        encoded_ = true;
        return;  // handed to the journal in the next light tick
    }
    encoded_ = false;
    const JournalError started = journal_.begin_store(std::span<const std::uint8_t>(block_).first(block_size_), now_us);
    if (started != JournalError::None || !journal_.status().busy) {  // refused, or failed at once
        ++retries_;
        failed_at_us_ = now_us;
        status_.store_failed = true;
    }
}

}  // namespace rd::fw
