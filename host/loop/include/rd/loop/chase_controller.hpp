#pragma once
// A scripted controller, not soccer: every robot of ours drives straight at the ball,
// turns to face it, and kicks when the ball is sensed. Deterministic and cheap; it exists
// to exercise the host loop (tests, `rd replay --soccer --controller chase`, the loop's
// benchmark) until the soccer Engine plays, and as a simple scripted opponent.
#include "rd/soccer/decision.hpp"

namespace rd::loop {

struct ChaseConfig {
    double v_max_mps = 1.5;
    double gain_per_s = 2.0;  // speed = gain * distance, up to v_max
    double omega_max_radps = 4.0;
    double turn_gain_per_s = 3.0;
    double kick_distance_m = 0.25;  // closer than this: dribbler on, kick armed
    double kick_speed_mps = 3.0;
};

class ChaseController final : public soccer::Controller {
   public:
    explicit ChaseController(const ChaseConfig& config = {}) : config_(config) {}
    [[nodiscard]] soccer::Decision tick(const world::Snapshot& snapshot) override;

   private:
    ChaseConfig config_;
};

}  // namespace rd::loop
