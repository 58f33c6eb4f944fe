#include "rd/sim/grsim_status.hpp"

#include "rd/proto/grsim_robotstatus.pb.h"

namespace rd::sim {

std::vector<std::uint8_t> GrsimStatus::changes(TeamColor team, std::span<const GrsimRobotStatus> now) {
    proto::Robots_Status message;
    const std::size_t base = static_cast<std::size_t>(team) * per_team_;
    for (std::size_t id = 0; id < now.size() && id < per_team_; ++id) {
        GrsimRobotStatus& last = last_[base + id];
        if (now[id] == last) continue;
        last = now[id];
        proto::Robot_Status* s = message.add_robots_status();
        s->set_robot_id(static_cast<std::int32_t>(id));
        s->set_infrared(now[id].infrared);
        s->set_flat_kick(now[id].flat_kick);
        s->set_chip_kick(now[id].chip_kick);
    }
    if (message.robots_status_size() == 0) return {};
    std::vector<std::uint8_t> out(message.ByteSizeLong());
    (void)message.SerializeToArray(out.data(), static_cast<int>(out.size()));
    return out;
}

}  // namespace rd::sim
