#include "rd/sim/grsim_status.hpp"

#include <algorithm>

#include "rd/proto/grsim_robotstatus.pb.h"
#include "rd/proto/wire_bytes.hpp"

namespace rd::sim {

std::vector<std::uint8_t> GrsimStatus::changes(TeamColor team, std::span<const GrsimRobotStatus> now) {
    const std::size_t per_team = last_.size() / 2;
    const std::span<GrsimRobotStatus> last(last_.data() + static_cast<std::size_t>(team) * per_team, per_team);
    const std::size_t n = std::min(now.size(), per_team);
    // Every millisecond: most steps change nothing, and then no message is built.
    if (std::equal(now.begin(), now.begin() + static_cast<std::ptrdiff_t>(n), last.begin())) return {};
    proto::Robots_Status message;
    for (std::size_t id = 0; id < n; ++id) {
        if (now[id] == last[id]) continue;
        last[id] = now[id];
        proto::Robot_Status* s = message.add_robots_status();
        s->set_robot_id(static_cast<std::int32_t>(id));
        s->set_infrared(now[id].infrared);
        s->set_flat_kick(now[id].flat_kick);
        s->set_chip_kick(now[id].chip_kick);
    }
    return proto::bytes_of(message);
}

}  // namespace rd::sim
