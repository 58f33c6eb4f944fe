#include "rd/tracker/robot_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rd::tracker {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
// A robot missing for less than about one frame has not had time to go far.
constexpr double kUnseenGraceS = 0.02;

}  // namespace

double RobotTracker::gate_m(const Track& track, double t_s) const {
    // While a robot is unseen it may have moved further than one frame's worth.
    return config_.gate_m + config_.max_speed_mps * std::max(0.0, t_s - track.last_seen_s - kUnseenGraceS);
}

void RobotTracker::process(const vision::DetectionFrame& frame) {
    const double t = frame.t_capture_s;
    for (auto& team : tracks_) {
        for (auto& track : team) {
            if (track.filter) track.filter->predict(t, config_);
        }
    }
    const std::size_t n = frame.robots.size();
    // Which detection each track takes in this frame, and which track each detection goes to.
    std::array<std::array<std::size_t, kRobotIds>, 2> taken{};
    for (auto& team : taken) team.fill(kNone);
    std::vector<std::size_t> assigned(n, kNone);

    // Pass 1: by id, nearest detection of that id inside the gate.
    for (std::size_t i = 0; i < n; ++i) {
        const auto& obs = frame.robots[i];
        const auto team = static_cast<std::size_t>(obs.team);
        const Track& track = tracks_[team][obs.id];
        if (!track.filter) continue;
        const double d = track.filter->distance_m(obs.pos_m, t);
        if (d > gate_m(track, t)) continue;
        std::size_t& slot = taken[team][obs.id];
        if (slot == kNone || d < track.filter->distance_m(frame.robots[slot].pos_m, t)) {
            if (slot != kNone) assigned[slot] = kNone;
            slot = i;
            assigned[i] = obs.id;
        }
    }
    // Pass 2: a detection that does not fit its own live track may be a neighbour's
    // misread pattern. Without a track for its id it is more likely a new robot (robots
    // can stand closer than the gate), so it is left to become a candidate.
    for (std::size_t i = 0; i < n; ++i) {
        if (assigned[i] != kNone) continue;
        const auto& obs = frame.robots[i];
        const auto team = static_cast<std::size_t>(obs.team);
        if (!tracks_[team][obs.id].filter) continue;
        std::size_t best = kNone;
        double best_d = std::numeric_limits<double>::infinity();
        for (std::size_t id = 0; id < kRobotIds; ++id) {
            const Track& track = tracks_[team][id];
            if (!track.filter || taken[team][id] != kNone || id == obs.id) continue;
            const double d = track.filter->distance_m(obs.pos_m, t);
            if (d <= gate_m(track, t) && d < best_d) {
                best_d = d;
                best = id;
            }
        }
        if (best == kNone) continue;
        taken[team][best] = i;
        assigned[i] = best;
        ++stats_.id_corrections;
    }
    for (std::size_t team = 0; team < 2; ++team) {
        for (std::size_t id = 0; id < kRobotIds; ++id) {
            const std::size_t i = taken[team][id];
            if (i == kNone) continue;
            Track& track = tracks_[team][id];
            const auto& obs = frame.robots[i];
            track.filter->update(obs.pos_m, obs.theta_rad, obs.has_theta, t, config_);
            track.last_seen_s = std::max(track.last_seen_s, t);
            track.candidates.clear();
            ++stats_.updates;
        }
    }
    // Pass 3: the rest are candidates for their own id.
    for (std::size_t i = 0; i < n; ++i) {
        if (assigned[i] != kNone) continue;
        const auto& obs = frame.robots[i];
        add_candidate(tracks_[static_cast<std::size_t>(obs.team)][obs.id], obs, t);
    }
    // Last, so that a robot seen again in this very frame lives on.
    for (auto& team : tracks_) {
        for (auto& track : team) {
            if (track.filter && t - track.last_seen_s > config_.timeout_s) {
                track.filter.reset();
                ++stats_.deaths;
            }
        }
    }
}

void RobotTracker::add_candidate(Track& track, const vision::RobotObservation& obs, double t_s) {
    std::erase_if(track.candidates, [&](const Candidate& c) {
        const double dt = std::abs(t_s - c.t_s);
        return dt > config_.birth_window_s ||
               (obs.pos_m - c.pos_m).norm() > config_.max_speed_mps * dt + config_.gate_m;
    });
    track.candidates.push_back({obs.pos_m, obs.theta_rad, obs.has_theta, t_s});
    const auto [first, last] =
        std::minmax_element(track.candidates.begin(), track.candidates.end(),
                            [](const Candidate& a, const Candidate& b) { return a.t_s < b.t_s; });
    if (static_cast<int>(track.candidates.size()) < config_.birth_min_samples ||
        last->t_s - first->t_s < config_.birth_min_span_s) {
        return;
    }
    RobotFilter filter(first->pos_m, first->has_theta ? first->theta_rad : 0.0, first->t_s, config_);
    std::sort(track.candidates.begin(), track.candidates.end(),
              [](const Candidate& a, const Candidate& b) { return a.t_s < b.t_s; });
    for (std::size_t k = 1; k < track.candidates.size(); ++k) {
        const Candidate& c = track.candidates[k];
        filter.predict(c.t_s, config_);
        filter.update(c.pos_m, c.theta_rad, c.has_theta, c.t_s, config_);
    }
    track.filter = filter;
    track.last_seen_s = filter.time_s();
    track.candidates.clear();
    ++stats_.births;
}

void RobotTracker::obstacles(double t_s, double radius_m, std::vector<Obstacle>& out) const {
    out.clear();
    for (const auto& team : tracks_) {
        for (const auto& track : team) {
            if (!track.filter || t_s - track.last_seen_s > config_.timeout_s) continue;
            const RobotFilter& f = *track.filter;
            const double dt = t_s - f.time_s();
            out.push_back({f.pos_m() + f.vel_mps() * dt, f.vel_mps(), radius_m, t_s,
                           f.theta_rad() + f.omega_radps() * dt, config_.center_to_dribbler_m});
        }
    }
}

std::array<TeamEstimates, 2> RobotTracker::estimate(double t_s) const {
    std::array<TeamEstimates, 2> out{};
    for (std::size_t team = 0; team < 2; ++team) {
        for (std::size_t id = 0; id < kRobotIds; ++id) {
            const Track& track = tracks_[team][id];
            if (!track.filter || t_s - track.last_seen_s > config_.timeout_s) continue;
            RobotFilter f = *track.filter;
            f.predict(t_s, config_);
            out[team][id] = RobotEstimate{f.pos_m(), f.theta_rad(), f.vel_mps(), f.omega_radps(), track.last_seen_s};
        }
    }
    return out;
}

}  // namespace rd::tracker
