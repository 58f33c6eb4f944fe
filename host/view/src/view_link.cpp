#include "rd/view/view_link.hpp"

#include <numbers>

namespace rd::view {

ViewLink::ViewLink(ViewServer& server, std::string source, ViewTargets targets, const world::WorldStore& store)
    : server_(server), source_(std::move(source)), targets_(std::move(targets)), store_(store) {
    refresh_status();
    republish();  // the settings before the first snapshot (a replay held at its start)
}

loop::LoopHooks ViewLink::hooks(loop::LoopHooks inner) {
    loop::LoopHooks h;
    h.on_snapshot = [this, inner = inner.on_snapshot](const world::Snapshot& s) {
        if (inner) inner(s);
        if (targets_.playback != nullptr) targets_.playback->on_frame();
        server_.publish({store_.latest(), decision_, status_, timeline(&s)});
    };
    h.on_tick = [this, inner = inner.on_tick](const world::Snapshot& s, const soccer::Decision& d,
                                              const loop::CommandBatch& b) {
        if (inner) inner(s, d, b);
        decision_ = std::make_shared<const soccer::Decision>(d);
        server_.publish({store_.latest(), decision_, status_, timeline(&s)});
    };
    return h;
}

void ViewLink::republish() {
    const auto latest = store_.latest();
    server_.publish({latest, decision_, status_, timeline(latest.get())});
}

std::optional<Timeline> ViewLink::timeline(const world::Snapshot* s) const {
    if (!first_ns_) return std::nullopt;
    Timeline t;
    if (s != nullptr) t.t_s = static_cast<double>(s->receive_ns - *first_ns_) * 1e-9;
    t.end_s = end_s_;
    t.paused = (targets_.playback != nullptr && targets_.playback->paused()) ||
               (targets_.simulator != nullptr && targets_.simulator->paused());
    t.at_end = at_end_;
    return t;
}

void ViewLink::set_timeline(std::int64_t first_ns, double end_s) {
    first_ns_ = first_ns;
    end_s_ = end_s;
    republish();
}

void ViewLink::set_at_end(bool at_end) {
    if (at_end == at_end_) return;
    at_end_ = at_end;
    republish();
}

std::string ViewLink::apply(const ViewRequest& r) {
    switch (r.kind) {
        case RequestKind::TeamColor:
            if (targets_.pipeline == nullptr) return "team_color: no pipeline to set";
            targets_.pipeline->set_our_color(r.color);
            return "";
        case RequestKind::MaxRobots:
            if (targets_.engine == nullptr) return "max_robots: no soccer engine runs (--soccer)";
            targets_.engine->set_max_robots(static_cast<std::size_t>(r.max_robots));
            return "";
        case RequestKind::PlayLock:
            if (targets_.engine == nullptr) return "play_lock: no soccer engine runs (--soccer)";
            if (!targets_.engine->force_play(r.play)) return "play_lock: no play named '" + r.play.value_or("") + "'";
            return "";
        case RequestKind::Pause:
        case RequestKind::Resume:
        case RequestKind::Step:
        case RequestKind::Seek:
        case RequestKind::Speed:
        case RequestKind::PlaceBall:
        case RequestKind::PlaceRobot: break;
    }
    if (targets_.simulator != nullptr) return apply_to_simulator(r);
    switch (r.kind) {
        case RequestKind::Speed: return "speed: only a simulation (rd sim) has a pace to set";
        case RequestKind::PlaceBall: return "place_ball: only in a simulation (rd sim)";
        case RequestKind::PlaceRobot: return "place_robot: only in a simulation (rd sim)";
        default: break;
    }
    if (targets_.playback == nullptr) return "playback: a live source cannot be paused, stepped or sought";
    Playback& p = *targets_.playback;
    switch (r.kind) {
        case RequestKind::Pause: p.pause(); break;
        case RequestKind::Resume: p.resume(); break;
        case RequestKind::Step: p.step(); break;
        case RequestKind::Seek: p.seek(r.seek_s); break;
        default: break;
    }
    return "";
}

std::string ViewLink::apply_to_simulator(const ViewRequest& r) {
    sim::MatchControl& c = *targets_.simulator;
    // The page's points are in the team frame it draws, the simulator's in the vision frame.
    const auto latest = store_.latest();
    const bool flipped = latest && latest->flipped;
    const Eigen::Vector2d pos_m = flipped ? Eigen::Vector2d(-r.pos_m) : r.pos_m;
    switch (r.kind) {
        case RequestKind::Pause: c.pause(); break;
        case RequestKind::Resume: c.resume(); break;
        case RequestKind::Step: c.step(); break;
        case RequestKind::Seek: return "seek_s: a simulation cannot seek";
        case RequestKind::Speed: c.set_speed(r.speed); break;
        case RequestKind::PlaceBall: return c.place({std::nullopt, 0, pos_m, std::nullopt});
        case RequestKind::PlaceRobot: {
            std::optional<double> theta = r.theta_rad;
            if (theta && flipped) *theta += std::numbers::pi;
            return c.place({r.color, r.robot_id, pos_m, theta});
        }
        default: break;
    }
    return "";
}

void ViewLink::apply_requests() {
    const auto requests = server_.take_requests();
    if (requests.empty()) return;
    std::string refused;
    for (const ViewRequest& r : requests) {
        if (std::string why = apply(r); !why.empty()) refused = std::move(why);
    }
    last_refused_ = std::move(refused);
    refresh_status();
    republish();
}

void ViewLink::refresh_status() {
    auto s = std::make_shared<ViewStatus>();
    s->source = source_;
    if (targets_.pipeline != nullptr) s->our_color = targets_.pipeline->our_color();
    if (targets_.engine != nullptr) {
        s->max_robots = static_cast<int>(targets_.engine->config().max_robots);
        s->play_lock = targets_.engine->forced_play();
    }
    s->plays = targets_.plays;
    s->last_refused = last_refused_;
    if (targets_.simulator != nullptr) s->speed = targets_.simulator->speed();
    status_ = std::move(s);
}

}  // namespace rd::view
