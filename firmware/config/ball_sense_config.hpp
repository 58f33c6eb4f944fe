#pragma once
// The ball sensor's configuration (ballsense/ball_sense.hpp).
#include <array>
#include <cstdint>

#include "rd/hal/ir_pairs.hpp"

namespace rd::fw {

struct BallSenseConfig {
    float block_ratio = 0.5f;  // blocked below this fraction of the baseline
    float baseline_initial_counts = 1000.0f;
    float baseline_alpha = 0.002f;  // per on/off sample (time constant ≈ 1 s at 500 Hz)
    std::uint8_t debounce_samples = 3;
    std::uint16_t rail_low_counts = 2;      // receiver reads at or below: shorted / open
    std::uint16_t rail_high_counts = 4090;  // at or above: saturated
    std::uint16_t dead_signal_counts = 20;  // on-off difference below this: no emitter light
    std::uint32_t receiver_dead_timeout_ms = 200;
    // Longer than any ball is held: a ball blocks a pair, but it does not hold it
    // completely dark for this long in play.
    std::uint32_t emitter_dead_timeout_ms = 10000;
    std::array<float, hal::kIrPairCount> pair_lateral_m{0.015f, 0.0f, -0.015f};  // left, centre, right
};

}  // namespace rd::fw
