#pragma once
// The whole tracker: ball and robots of both teams, fed camera frame by camera frame
// (any number of cameras; frames in arrival order). A jump of the vision clock (SSL-Vision
// restarted, a log looped, a hostile time stamp) starts every track afresh instead of
// predicting across it.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "rd/tracker/ball_tracker.hpp"
#include "rd/tracker/config.hpp"
#include "rd/tracker/robot_tracker.hpp"

namespace rd::tracker {

class Tracker {
   public:
    explicit Tracker(const TrackerConfig& config = {}) : config_(config), ball_(config.ball), robots_(config.robot) {}

    void process(const vision::DetectionFrame& frame);
    // The field (walls the ball bounces off), the vision's ball models and the cameras'
    // positions (chips), from geometry.
    void set_geometry(const vision::FieldGeometry& field, const std::optional<vision::BallModels>& models,
                      std::span<const vision::CameraInfo> cameras = {});
    // Estimates at the latest frame time seen.
    [[nodiscard]] Estimates estimates() const;
    // The ball's part of estimates() alone (no robot's estimate computed).
    [[nodiscard]] std::optional<BallEstimate> ball_estimate() const { return ball_.estimate(latest_s()); }
    [[nodiscard]] double latest_s() const { return latest_s_.value_or(0.0); }
    [[nodiscard]] const TrackerConfig& config() const { return config_; }
    [[nodiscard]] const BallTrackerStats& ball_stats() const { return ball_.stats(); }
    [[nodiscard]] const RobotTrackerStats& robot_stats() const { return robots_.stats(); }
    [[nodiscard]] std::uint64_t clock_resets() const { return clock_resets_; }

    static constexpr double kMaxForwardJumpS = 5.0;   // longer than every track timeout
    static constexpr double kMaxBackwardJumpS = 1.0;  // cameras are out of step by a frame, not a second

   private:
    TrackerConfig config_;
    BallTracker ball_;
    RobotTracker robots_;
    std::optional<double> latest_s_;
    std::uint64_t clock_resets_ = 0;
    std::vector<Obstacle> obstacles_;  // scratch: the robots for the ball, per frame
    double robot_radius_m_ = 0.09;
};

}  // namespace rd::tracker
