#pragma once
// The robot's parameters across restarts: at start-up the newest stored block is
// loaded into the configuration; after the host changes a persisted parameter the
// block is stored again from the loop. A store starts once the changes have settled
// (a tuning session's burst of writes costs one flash record) and only in ticks the
// caller says are light: one encodes the block, the next hands it to the journal
// (each is a few thousand SH2A cycles). Changes that arrive meanwhile, or while a
// store runs, are picked up by the next store. A failed store is retried a few times, then reported until a later
// change stores cleanly.
#include <array>
#include <cstdint>

#include "config/robot_config.hpp"
#include "params/param_block.hpp"
#include "params/param_journal.hpp"

namespace rd::fw {

enum class ParamBoot : std::uint8_t {
    Loaded = 0,  // the stored block is in use
    Defaults,    // nothing stored yet (a new robot): the built-in configuration
    Corrupt,     // a stored block failed its checks: built-in configuration
    FlashError,  // the flash could not be read: built-in configuration
};

[[nodiscard]] const char* to_string(ParamBoot boot);

struct ParamKeeperConfig {
    JournalConfig journal{};        // max_payload_bytes is set by the keeper
    std::uint32_t settle_ms = 200;  // no new change for this long before a store starts
    std::uint32_t retry_after_ms = 1000;
    std::uint8_t max_retries = 3;
};

struct ParamKeeperStatus {
    ParamBoot boot = ParamBoot::Defaults;
    ParamLoad block = ParamLoad::Empty;  // what the stored block decoded to
    bool store_failed = false;           // the last attempt for the current change failed
    std::uint32_t stored_generation = 0;
};

class ParamKeeper {
   public:
    explicit ParamKeeper(hal::ParamFlash& flash) : journal_(flash) {}

    [[nodiscard]] bool configure(const ParamKeeperConfig& config);
    // Start-up: loads the stored parameters into `config` (left as is unless Loaded).
    [[nodiscard]] ParamBoot load(RobotConfig& config);
    // Each tick: steps a running store; starts one when `generation` (bumped by every
    // applied persisted-parameter write) differs from the last stored generation, the
    // changes have settled and `may_start` (the tick has room for encoding the block).
    void step(hal::Micros now_us, const RobotConfig& config, std::uint32_t generation, bool may_start);
    // False once the flash could not be read at start-up (nothing will be stored).
    [[nodiscard]] bool usable() const { return usable_; }

    [[nodiscard]] const ParamKeeperStatus& status() const { return status_; }
    [[nodiscard]] const JournalStatus& journal() const { return journal_.status(); }

   private:
    ParamJournal journal_;
    ParamKeeperConfig config_{};
    ParamKeeperStatus status_{};
    bool usable_ = false;
    bool encoded_ = false;  // block_ holds storing_generation_'s block, not yet handed over
    std::size_t block_size_ = 0;
    std::array<std::uint8_t, kMaxParamBlockBytes> block_{};
    std::uint32_t storing_generation_ = 0;
    std::uint32_t seen_generation_ = 0;
    hal::Micros changed_at_us_ = 0;
    std::uint8_t retries_ = 0;
    hal::Micros failed_at_us_ = 0;
};

}  // namespace rd::fw
