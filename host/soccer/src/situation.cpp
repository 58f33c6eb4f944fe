#include "rd/soccer/situation.hpp"

#include <algorithm>
#include <limits>

namespace rd::soccer {

namespace {

const world::Robot* find(const std::vector<world::Robot>& robots, std::uint8_t id) {
    for (const world::Robot& r : robots) {
        if (r.id == id) return &r;
    }
    return nullptr;
}

// The robot of `robots` nearest to p (first of equals: ids are sorted, so this is stable).
std::optional<std::uint8_t> nearest(const std::vector<world::Robot>& robots, const Eigen::Vector2d& p,
                                    double& distance) {
    std::optional<std::uint8_t> best;
    distance = std::numeric_limits<double>::infinity();
    for (const world::Robot& r : robots) {
        const double d = (r.pos_m - p).norm();
        if (d < distance) {
            distance = d;
            best = r.id;
        }
    }
    return best;
}

}  // namespace

const world::Robot* Situation::ours(std::uint8_t id) const { return find(snapshot->ours, id); }
const world::Robot* Situation::theirs(std::uint8_t id) const { return find(snapshot->theirs, id); }

Situation analyse(const world::Snapshot& snapshot, const PossessionConfig& config) {
    Situation s;
    s.snapshot = &snapshot;
    s.field = Field::from(snapshot.field);
    const std::uint8_t keeper = snapshot.referee.our_goalkeeper_id;
    if (find(snapshot.ours, keeper) != nullptr) s.keeper_id = keeper;
    if (snapshot.ball) {
        s.ball_seen = true;
        s.ball_m = snapshot.ball->pos_m;
        s.ball_vel_mps = snapshot.ball->vel_mps;
        s.ball_height_m = snapshot.ball->height_m;
        s.ball_landing_m = snapshot.ball->landing_m;
        if (snapshot.ball->landing_s) s.ball_lands_in_s = std::max(0.0, *snapshot.ball->landing_s - snapshot.t_s);
    }
    s.our_nearest_id = nearest(snapshot.ours, s.ball_m, s.our_ball_distance_m);
    s.their_nearest_id = nearest(snapshot.theirs, s.ball_m, s.their_ball_distance_m);
    if (s.ball_seen) {
        const bool ours = s.our_ball_distance_m <= config.control_distance_m;
        const bool theirs = s.their_ball_distance_m <= config.control_distance_m;
        const bool both_close =
            s.our_ball_distance_m <= config.contest_distance_m && s.their_ball_distance_m <= config.contest_distance_m;
        if ((ours && theirs) || ((ours || theirs) && both_close)) {
            s.possession = Possession::Contested;
        } else if (ours) {
            s.possession = Possession::Ours;
        } else if (theirs) {
            s.possession = Possession::Theirs;
        }
    }
    if (const auto& m = snapshot.referee.last_message) {
        const vision::TeamColor us = snapshot.our_color;
        const vision::TeamColor them =
            us == vision::TeamColor::Yellow ? vision::TeamColor::Blue : vision::TeamColor::Yellow;
        s.our_score = m->team(us).score;
        s.their_score = m->team(them).score;
        if (m->stage_time_left_us) s.stage_time_left_s = static_cast<double>(*m->stage_time_left_us) * 1e-6;
    }
    return s;
}

}  // namespace rd::soccer
