#pragma once
// Tracks of both teams' robots, one per (team, id). Per camera frame:
//  1. a detection goes to the track of its id if it is inside that track's gate;
//  2. otherwise, if its id has a live track elsewhere, to the nearest other live track
//     of the team that got no detection in this frame, if inside its gate (SSL-Vision
//     misread the pattern for a frame);
//  3. otherwise it is a candidate for its id: enough consistent candidates give birth
//     to the track, or move it (a robot placed by hand).
// Tracks unseen for timeout_s die.
#include <array>
#include <optional>
#include <vector>

#include "rd/tracker/ball_motion.hpp"
#include "rd/tracker/estimates.hpp"
#include "rd/tracker/robot_filter.hpp"
#include "rd/vision/types.hpp"

namespace rd::tracker {

struct RobotTrackerStats {
    std::uint64_t updates = 0;
    std::uint64_t id_corrections = 0;
    std::uint64_t births = 0;
    std::uint64_t deaths = 0;
};

class RobotTracker {
   public:
    explicit RobotTracker(const RobotConfig& config) : config_(config) {}

    void process(const vision::DetectionFrame& frame);
    // Live tracks predicted to t_s (>= the last frame time).
    [[nodiscard]] std::array<TeamEstimates, 2> estimate(double t_s) const;
    // Every live robot as something the ball bounces off, at t_s (straight on from where
    // its filter is; cheap, for every frame).
    void obstacles(double t_s, double radius_m, std::vector<Obstacle>& out) const;
    [[nodiscard]] const RobotTrackerStats& stats() const { return stats_; }

   private:
    struct Candidate {
        Eigen::Vector2d pos_m;
        double theta_rad;
        bool has_theta;
        double t_s;
    };
    struct Track {
        std::optional<RobotFilter> filter;
        double last_seen_s = 0.0;
        std::vector<Candidate> candidates;
    };
    [[nodiscard]] double gate_m(const Track& track, double t_s) const;
    void add_candidate(Track& track, const vision::RobotObservation& obs, double t_s);

    RobotConfig config_;
    std::array<std::array<Track, kRobotIds>, 2> tracks_{};
    RobotTrackerStats stats_;
};

}  // namespace rd::tracker
