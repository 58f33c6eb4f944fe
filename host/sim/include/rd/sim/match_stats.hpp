#pragma once
// A match's statistics per team, from the simulator's true state (not from either
// team's perception), so they are the same whoever plays:
//   shots        kicks (>= 1 m/s) whose line crosses the goal line the team attacks
//                between the posts (0.1 m outside each counted);
//   possession   share of the time the ball was in play in which the team touched it last;
//   passes       a kick, then the next touch by another robot of the same team, 0.5 m on;
//   intercepts   tried: an opponent's kick during which one of the team's robots came
//                within 0.3 m of the moving ball; succeeded: the team touched it first;
//   fouls        the game controller's;
//   failsafe     robots whose link failsafe engaged (link lost, wheels braked to zero).
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "rd/sim/game_controller.hpp"

namespace rd::sim {

struct TeamStats {
    std::uint32_t goals = 0;
    std::uint32_t shots = 0;
    double possession = 0.0;
    std::uint32_t passes = 0;
    std::uint32_t intercepts_tried = 0;
    std::uint32_t intercepts_succeeded = 0;
    std::uint32_t fouls = 0;
    std::uint32_t failsafe_stops = 0;
    std::uint32_t kicks = 0;
    Legality legality;
    PlacementCounters placements;
    std::map<std::string, std::uint32_t> foul_types;
};

class MatchStats {
   public:
    explicit MatchStats(const FieldConfig& field) : field_(field) {}

    void on_kick(const KickRecord& kick, const Eigen::Vector2d& from_m, double attack_sign);
    void on_touch(const Touch& touch);
    // Every millisecond.
    void on_ms(const GameController& gc, const BallState& ball, const std::vector<TruthRobot>& robots);
    void on_failsafe(TeamColor team) { ++team_[static_cast<std::size_t>(team)].failsafe_stops; }

    // Final numbers (goals and fouls from the game controller).
    [[nodiscard]] TeamStats result(TeamColor team, const GameController& gc) const;

   private:
    struct OpenKick {
        TeamColor team;
        std::uint8_t id;
        Eigen::Vector2d from_m;
        bool tried_by_other = false;
    };

    FieldConfig field_;
    std::array<TeamStats, 2> team_{};
    std::array<std::uint64_t, 2> possession_ms_{};
    std::uint64_t in_play_ms_ = 0;
    std::optional<OpenKick> kick_;
};

}  // namespace rd::sim
