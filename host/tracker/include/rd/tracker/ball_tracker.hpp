#pragma once
// The ball track around a BallFilter: gating, kicks, bounces nobody predicted, balls
// that vanish and turn up elsewhere, births.
//
// A detection inside the track's gate is fused. One outside it that the ball could
// have reached (max_speed since it was last seen) starts a challenger at once: a new
// filter at the detection, its velocity from the jump (zero after a long gap), sliding
// if it was kicked from rest. The challenger is the output from its first detection
// (a kick is followed within a frame instead of confirmed for several), replaces the
// track after confirm_updates more, and is dropped if the next detection fits the old
// track instead (a single near outlier costs a frame) or none comes in time. A lone
// detection beyond any reach changes nothing. Without a track, a challenger that gets
// one more consistent detection is born.
//
// A ball at rest at a robot may be kicked: there a smaller jump (kick_gate_sigma) is
// fused as usual but also starts a challenger, shown at once if the jump points away
// from the robot (as a kick would), else hidden until the next detection agrees with it.
//
// The decelerations the filters learn outlive the tracks: the carpet stays the same.
#include <optional>
#include <span>
#include <vector>

#include "rd/tracker/ball_filter.hpp"
#include "rd/tracker/estimates.hpp"
#include "rd/vision/types.hpp"

namespace rd::tracker {

struct BallTrackerStats {
    std::uint64_t updates = 0;
    std::uint64_t rejected = 0;    // detections outside every gate and reach
    std::uint64_t challenges = 0;  // challengers started (kicks, unmodelled bounces, reappearances)
    std::uint64_t reinits = 0;     // challengers that became the track (and births)
};

class BallTracker {
   public:
    explicit BallTracker(const BallConfig& config);

    // robots: where the robots are at the frame time (the ball bounces off them).
    void process(const vision::DetectionFrame& frame, std::span<const Obstacle> robots = {});
    // Walls from the field; decelerations and switch from the vision's ball model.
    void set_geometry(const vision::FieldGeometry& field, const std::optional<vision::BallModels>& models);
    // The estimate at t_s (>= the last frame time), or nullopt without a live track.
    [[nodiscard]] std::optional<BallEstimate> estimate(double t_s) const;
    [[nodiscard]] const BallTrackerStats& stats() const { return stats_; }
    [[nodiscard]] const BallConfig& config() const { return config_; }

   private:
    struct Track {
        BallFilter filter;
        double last_seen_s = 0.0;
        int updates = 0;
        bool shown = true;
    };
    [[nodiscard]] BallWorldModel world() const;
    void fuse(Track& track, const Eigen::Vector2d& z, double t);
    void challenge(const Eigen::Vector2d& z, double t, bool shown = true);
    // A ball at rest at a robot: a jump away from the robot looks like its kick.
    enum class KickLook : std::uint8_t { No, Near, Away };
    [[nodiscard]] KickLook kick_look(const Track& track, const Eigen::Vector2d& z) const;
    [[nodiscard]] const Track* output() const;

    BallConfig config_;
    Walls walls_;
    double ball_radius_m_ = 0.0215;
    std::vector<Obstacle> robots_;
    std::optional<Track> main_;
    std::optional<Track> challenger_;
    double learnt_roll_decel_;
    double learnt_slide_decel_;
    Eigen::Vector2d learnt_sigmas_;
    BallTrackerStats stats_;
};

}  // namespace rd::tracker
