#pragma once
// What every part of the soccer module wants to know about a snapshot, worked out once
// per frame: the field, our goalkeeper, the ball (or where it was last), who has it,
// the score and time. Pure: a function of the snapshot.
#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "rd/soccer/field.hpp"
#include "rd/world/snapshot.hpp"

namespace rd::soccer {

enum class Possession : std::uint8_t { Loose, Ours, Theirs, Contested };

struct PossessionConfig {
    double control_distance_m = 0.14;  // ball centre to robot centre: the robot has it
    double contest_distance_m = 0.30;  // both teams this close: contested
};

struct Situation {
    const world::Snapshot* snapshot = nullptr;
    Field field;
    std::optional<std::uint8_t> keeper_id;  // our goalkeeper, when the referee's one is on the field
    bool ball_seen = false;
    Eigen::Vector2d ball_m{0.0, 0.0};  // the tracked ball, else the field centre
    Eigen::Vector2d ball_vel_mps{0.0, 0.0};
    // A chipped ball in flight: its height, and where and in how long it lands (none on the floor).
    double ball_height_m = 0.0;
    std::optional<Eigen::Vector2d> ball_landing_m;
    double ball_lands_in_s = 0.0;
    Possession possession = Possession::Loose;
    std::optional<std::uint8_t> our_nearest_id;  // nearest to the ball, goalkeeper included
    std::optional<std::uint8_t> their_nearest_id;
    double our_ball_distance_m = 1e9;
    double their_ball_distance_m = 1e9;
    std::uint32_t our_score = 0;
    std::uint32_t their_score = 0;
    double stage_time_left_s = 1e9;  // unknown: as good as unlimited

    [[nodiscard]] const world::Snapshot& world() const { return *snapshot; }
    [[nodiscard]] const world::Robot* ours(std::uint8_t id) const;
    [[nodiscard]] const world::Robot* theirs(std::uint8_t id) const;
};

[[nodiscard]] Situation analyse(const world::Snapshot& snapshot, const PossessionConfig& config = {});

}  // namespace rd::soccer
