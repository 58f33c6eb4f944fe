#pragma once
// IR ball sensing across the mouth: three emitter/receiver pairs.
//
// The emitters toggle every step; each receiver is read once with the emitter on and
// once with it off, and only the difference (the emitter's own light) is used, so
// sunlight and hall lighting cancel. Per pair:
//   - an adaptive baseline follows the unblocked signal slowly (LED ageing, dust);
//   - the pair counts as blocked when the signal falls below block_ratio · baseline,
//     and changes state only after debounce_samples agreeing samples;
//   - a receiver stuck at an ADC rail in both phases is a dead receiver; a pair that
//     sees no emitter light at all for emitter_dead_timeout_ms is a dead emitter.
//     A dead pair is left out of ball detection, so it cannot fire an armed kick.
#include <array>
#include <cstdint>

#include "config/ball_sense_config.hpp"
#include "control/timing.hpp"
#include "rd/hal/clock.hpp"
#include "rd/hal/ir_pairs.hpp"

namespace rd::fw {

using hal::kIrPairCount;

struct BallSenseStatus {
    std::uint8_t blocked_mask = 0;  // bit i: pair i blocked (debounced)
    bool ball_detected = false;
    float ball_lateral_m = 0.0f;  // mean lateral position of the blocked pairs, 0 if none
    std::uint8_t emitter_dead_mask = 0;
    std::uint8_t receiver_dead_mask = 0;
    std::array<float, kIrPairCount> signal_counts{};  // last on - off difference
    std::array<float, kIrPairCount> baseline_counts{};
};

class BallSense {
   public:
    explicit BallSense(hal::IrPairs& ir) : ir_(ir) {}

    [[nodiscard]] bool configure(const BallSenseConfig& config);
    // A changed configuration while running (a parameter write): the same checks, but
    // the baselines, debounce and dead-pair state are kept.
    [[nodiscard]] bool reconfigure(const BallSenseConfig& config);
    void step(hal::Micros now_us);

    [[nodiscard]] const BallSenseStatus& status() const { return status_; }

   private:
    struct Pair {
        std::uint16_t off_counts = 0;
        bool blocked = false;
        std::uint8_t disagree = 0;  // consecutive samples contradicting `blocked`
        HeldFor dark{};             // no emitter light
        HeldFor at_rail{};          // at an ADC rail in both phases
    };

    [[nodiscard]] static bool valid(const BallSenseConfig& config);
    void evaluate(std::size_t i, std::uint16_t on_counts, hal::Micros now_us);
    void summarise();

    hal::IrPairs& ir_;
    BallSenseConfig config_{};
    std::array<Pair, kIrPairCount> pairs_{};
    bool emitters_on_ = false;  // state the last read reflects
    bool have_off_ = false;
    BallSenseStatus status_{};
};

}  // namespace rd::fw
