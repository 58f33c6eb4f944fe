#pragma once
// Builds world snapshots for the soccer tests, in the team frame (our goal at -x), on the
// Division B field (9 x 6 m, 1 x 2 m defense areas).
#include <cstdint>
#include <optional>

#include "rd/referee/game_state.hpp"
#include "rd/world/snapshot.hpp"

namespace rd::soccer::test {

class Scene {
   public:
    Scene() {
        s_.field.length_m = 9.0;
        s_.field.width_m = 6.0;
        s_.field.goal_width_m = 1.0;
        s_.field.penalty_area_depth_m = 1.0;
        s_.field.penalty_area_width_m = 2.0;
        s_.field.from_vision = true;
        s_.referee.game.phase = referee::Phase::Running;
        s_.our_color = vision::TeamColor::Blue;
    }
    Scene& t(double t_s) {
        s_.t_s = t_s;
        return *this;
    }
    Scene& ball(double x, double y, double vx = 0.0, double vy = 0.0) {
        s_.ball = world::Ball{{x, y}, {vx, vy}, s_.t_s, 0.0, std::nullopt, std::nullopt};
        return *this;
    }
    // The ball (set before) chipped: this high now, landing at (x, y) in `in_s`.
    Scene& flying(double height_m, double x, double y, double in_s) {
        s_.ball->height_m = height_m;
        s_.ball->landing_m = Eigen::Vector2d(x, y);
        s_.ball->landing_s = s_.t_s + in_s;
        return *this;
    }
    Scene& no_ball() {
        s_.ball.reset();
        return *this;
    }
    Scene& ours(std::uint8_t id, double x, double y, double theta = 0.0, double vx = 0.0, double vy = 0.0) {
        add(s_.ours, id, x, y, theta, vx, vy);
        return *this;
    }
    Scene& theirs(std::uint8_t id, double x, double y, double theta = 0.0, double vx = 0.0, double vy = 0.0) {
        add(s_.theirs, id, x, y, theta, vx, vy);
        return *this;
    }
    Scene& keeper(std::uint8_t id) {
        s_.referee.our_goalkeeper_id = id;
        return *this;
    }
    // phase, and whose turn: true ours, false theirs, nullopt nobody's
    Scene& phase(referee::Phase p, std::optional<bool> ours = std::nullopt, bool indirect = false) {
        s_.referee.game.phase = p;
        s_.referee.game.indirect = indirect;
        s_.referee.ours = ours.value_or(false);
        if (ours) {
            const auto them =
                s_.our_color == vision::TeamColor::Blue ? vision::TeamColor::Yellow : vision::TeamColor::Blue;
            s_.referee.game.team = *ours ? s_.our_color : them;
        } else {
            s_.referee.game.team.reset();
        }
        return *this;
    }
    Scene& designated(double x, double y) {
        s_.referee.designated_position_m = Eigen::Vector2d{x, y};
        return *this;
    }
    [[nodiscard]] const world::Snapshot& get() const { return s_; }
    [[nodiscard]] world::Snapshot& edit() { return s_; }

   private:
    void add(std::vector<world::Robot>& team, std::uint8_t id, double x, double y, double theta, double vx, double vy) {
        world::Robot r;
        r.id = id;
        r.pos_m = {x, y};
        r.theta_rad = theta;
        r.vel_mps = {vx, vy};
        r.last_seen_s = s_.t_s;
        team.push_back(r);
        std::sort(team.begin(), team.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
    }
    world::Snapshot s_;
};

}  // namespace rd::soccer::test
