#pragma once
// Between one host loop and one view server: every snapshot the loop makes goes to the
// view with the newest decision and the settings in force, and the settings pages send
// are applied to what they set (the pipeline's team colour, the engine's robot count and
// play lock, a replay's playback, a simulation's pause, step, speed and placements).
// `rd perceive`, `rd replay` and `rd sim` each make one:
//
//   ViewLink link(server, "replay", targets, store);
//   HostLoop loop({pipeline, clock, controller, sink, nullptr, &store}, config, link.hooks());
//   ... between packets: link.apply_requests();
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rd/loop/host_loop.hpp"
#include "rd/sim/match_control.hpp"
#include "rd/soccer/engine.hpp"
#include "rd/view/playback.hpp"
#include "rd/view/view_server.hpp"
#include "rd/world/world_store.hpp"

namespace rd::view {

struct ViewTargets {
    perception::Pipeline* pipeline = nullptr;  // team colour; null: refused
    soccer::Engine* engine = nullptr;          // robots we play with, play lock; null: refused (no --soccer)
    Playback* playback = nullptr;              // a replay's pause, step, seek; null: refused (a live source)
    std::vector<std::string> plays;            // the play book's names, for the page's list
    sim::MatchControl* simulator = nullptr;    // a simulation's pause, step, speed, placing; null: refused
};

class ViewLink {
   public:
    // The store must be the loop's (LoopParts::store): the view reads each snapshot there.
    ViewLink(ViewServer& server, std::string source, ViewTargets targets, const world::WorldStore& store);

    // The loop's hooks, calling `inner`'s first.
    [[nodiscard]] loop::LoopHooks hooks(loop::LoopHooks inner = {});
    // Applies the settings pages sent since the last call; between packets only.
    void apply_requests();
    // A replay's (or simulation's) timeline: receive time of its first record (its time 0)
    // and its length.
    void set_timeline(std::int64_t first_ns, double end_s);
    void set_at_end(bool at_end);
    // The newest frame again (after a setting changed while nothing moves).
    void republish();

   private:
    void refresh_status();
    [[nodiscard]] std::string apply(const ViewRequest& r);  // "" or why refused
    [[nodiscard]] std::string apply_to_simulator(const ViewRequest& r);
    [[nodiscard]] std::optional<Timeline> timeline(const world::Snapshot* s) const;

    ViewServer& server_;
    std::string source_;
    ViewTargets targets_;
    const world::WorldStore& store_;
    std::shared_ptr<const soccer::Decision> decision_;
    std::shared_ptr<const ViewStatus> status_;
    std::string last_refused_;
    std::optional<std::int64_t> first_ns_;
    double end_s_ = 0.0;
    bool at_end_ = false;
};

}  // namespace rd::view
