#pragma once
// The scripted baseline opponent (not soccer): in play, every robot runs to the point
// behind the ball on the line from the goal it attacks, then drives through the ball with
// the dribbler on and a straight kick armed at the goal. While the ball is out of play it
// keeps the rules' 0.5 m (backing off at 1 m/s), stays in its own half for a kickoff, and
// stands still on HALT. Deterministic and cheap: the yardstick for the win rate.
#include "rd/soccer/decision.hpp"

namespace rd::sim {

struct ScriptedConfig {
    double v_max_mps = 2.0;
    double gain_per_s = 3.0;
    double omega_max_radps = 5.0;
    double turn_gain_per_s = 4.0;
    double behind_m = 0.15;   // where it lines up behind the ball
    double aligned_m = 0.06;  // off the line by less than this: go for the ball
    double kick_speed_mps = 5.0;
    double stop_clearance_m = 0.7;
};

class ScriptedOpponent final : public soccer::Controller {
   public:
    explicit ScriptedOpponent(const ScriptedConfig& config = {}) : config_(config) {}
    [[nodiscard]] soccer::Decision tick(const world::Snapshot& snapshot) override;

   private:
    ScriptedConfig config_;
};

}  // namespace rd::sim
