#pragma once
// The soccer module (paper 3.1, Fig. 4): per world snapshot, choose the play, give the
// roles to robots, run each robot's skill under the rules of the game state, plan its
// route, and command it. One command per robot of ours, plus a debug record for the view.
// Deterministic: the same snapshots in the same order give the same commands.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "rd/soccer/decision.hpp"
#include "rd/soccer/motion_stage.hpp"
#include "rd/soccer/playbook.hpp"
#include "rd/soccer/roles.hpp"
#include "rd/soccer/rules.hpp"
#include "rd/soccer/selection.hpp"
#include "rd/soccer/skill.hpp"

namespace rd::soccer {

struct SoccerConfig {
    SelectionConfig selection;
    AssignmentConfig assignment;
    SkillConfig skills;
    RobotAbilities robot;
    RulesConfig rules;
    PossessionConfig possession;
    std::size_t max_robots = 11;  // how many robots we play with (the paper's View setting), goalkeeper included
    bool charge = true;           // keep the kickers charged
};

class Engine final : public Controller {
   public:
    // The play book must outlive the engine.
    Engine(const Playbook& book, const SoccerConfig& config);

    [[nodiscard]] Decision tick(const world::Snapshot& snapshot) override;

    // Lock a play by name (nullopt: unlock); an unknown name is refused.
    [[nodiscard]] Result<Ok, int> force_play(const std::optional<std::string>& name) { return selector_.force(name); }
    void set_max_robots(std::size_t n) { config_.max_robots = n; }
    [[nodiscard]] const SoccerConfig& config() const { return config_; }

   private:
    // The robot that took our kick and may not touch the ball again until another did.
    void track_double_touch(const Situation& s);

    SoccerConfig config_;
    PlaySelector selector_;
    RoleAssigner assigner_;
    MotionStage motion_;
    std::optional<std::uint8_t> kick_taker_;  // during our set play
    std::optional<std::uint8_t> double_touch_;
    bool our_kick_phase_ = false;
};

}  // namespace rd::soccer
