#pragma once
// One frame for the view: the world snapshot, what the controller decided on it (its
// commands and debug record: play, roles, routes, marks, intercepts), and the settings in
// force, so a page shows what the host really does. Everything is shared and immutable:
// publishing a frame copies three pointers and the timeline, never the data.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rd/soccer/decision.hpp"
#include "rd/world/snapshot.hpp"

namespace rd::view {

// A replay's (or a simulation's) place in time, in seconds from its first record.
struct Timeline {
    double t_s = 0.0;
    double end_s = 0.0;  // 0: unknown
    bool paused = false;
    bool at_end = false;  // the source has ended (a seek back goes on)
};

struct ViewStatus {
    std::string source;  // "perceive", "replay" or "sim"
    vision::TeamColor our_color = vision::TeamColor::Yellow;
    int max_robots = 0;  // robots we play with; 0: no controller runs
    std::optional<std::string> play_lock;
    std::vector<std::string> plays;  // the names a page may lock
    std::string last_refused;        // why the last setting from a page was refused; "" when none was
    std::optional<double> speed;     // a simulation's pace (x real time; 0: as fast as possible); null: no simulation
};

struct ViewFrame {
    std::shared_ptr<const world::Snapshot> snapshot;
    std::shared_ptr<const soccer::Decision> decision;  // the newest tick's; null: no controller
    std::shared_ptr<const ViewStatus> status;
    std::optional<Timeline> timeline;  // replay and simulation; nullopt live
};

}  // namespace rd::view
