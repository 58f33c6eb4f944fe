#include "rd/world/build_snapshot.hpp"
#include "rd/world/team_frame.hpp"

namespace rd::world {

std::vector<GameEvent> team_frame_events(const std::vector<referee::GameEvent>& events, bool flipped,
                                         vision::TeamColor our_color) {
    const TeamFrame frame{flipped};
    const auto point = [&](const std::optional<Eigen::Vector2d>& p) -> std::optional<Eigen::Vector2d> {
        if (!p) return std::nullopt;
        return frame.point(*p);
    };
    std::vector<GameEvent> out;
    out.reserve(events.size());
    for (const referee::GameEvent& e : events) {
        GameEvent g;
        g.type = e.type;
        g.team = e.team;
        g.ours = e.team && *e.team == our_color;
        g.robot = e.robot;
        g.other_robot = e.other_robot;
        g.location_m = point(e.location_m);
        g.kick_location_m = point(e.kick_location_m);
        g.end_location_m = point(e.end_location_m);
        g.ball_location_m = point(e.ball_location_m);
        g.speed_mps = e.speed_mps;
        g.distance_m = e.distance_m;
        g.duration_s = e.duration_s;
        out.push_back(g);
    }
    return out;
}

}  // namespace rd::world
