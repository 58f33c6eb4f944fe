#pragma once
// From a robot's intent to its command: the route there (avoiding robots, the ball when
// the rules or the skill say so, the defense areas, the field boundary), the velocity to
// send now turned into the robot's frame, the heading, kick and dribbler, and the speed
// limit of the game state. One route planner per robot, so each keeps its choice of way
// from frame to frame.
#include <cstdint>
#include <map>

#include "rd/codec/command_frame.hpp"
#include "rd/motion/route.hpp"
#include "rd/soccer/decision.hpp"
#include "rd/soccer/rules.hpp"
#include "rd/soccer/skill.hpp"

namespace rd::soccer {

class MotionStage {
   public:
    [[nodiscard]] codec::RobotCommand command(const Situation& s, const world::Robot& me, const Intent& intent,
                                              const RobotRules& rules, const RobotAbilities& robot,
                                              const RulesConfig& rules_config, bool charge, RobotDebug& debug);
    // Robots no longer ours to command forget their planner.
    void forget_others(const std::vector<std::uint8_t>& commanded);

   private:
    std::map<std::uint8_t, motion::RoutePlanner> planners_;
};

}  // namespace rd::soccer
