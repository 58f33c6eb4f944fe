#pragma once
// grSim's robot status, as grSim sends it after each step: for one team, the robots whose
// infrared (ball at the kicker) or kick state (a straight or chip kick in this step)
// changed since the last step, as a Robots_Status message; nothing when none changed.
#include <cstdint>
#include <span>
#include <vector>

#include "rd/sim/sim_world.hpp"

namespace rd::sim {

struct GrsimRobotStatus {
    bool infrared = false;
    bool flat_kick = false;
    bool chip_kick = false;
    bool operator==(const GrsimRobotStatus&) const = default;
};

class GrsimStatus {
   public:
    explicit GrsimStatus(std::size_t robots_per_team) : last_(2 * robots_per_team) {}
    // `now`: the team's robots by id. The encoded Robots_Status of those that changed; empty if none.
    [[nodiscard]] std::vector<std::uint8_t> changes(TeamColor team, std::span<const GrsimRobotStatus> now);

   private:
    std::vector<GrsimRobotStatus> last_;  // team-major, both teams
};

}  // namespace rd::sim
