#include "rd/tracker/tracker.hpp"

#include <algorithm>

namespace rd::tracker {

void Tracker::process(const vision::DetectionFrame& frame) {
    const double t = frame.t_capture_s;
    if (latest_s_ && (t - *latest_s_ > kMaxForwardJumpS || *latest_s_ - t > kMaxBackwardJumpS)) {
        ball_ = BallTracker(config_.ball);
        robots_ = RobotTracker(config_.robot);
        latest_s_.reset();
        ++clock_resets_;
    }
    robots_.process(frame);
    // The ball bounces off the robots where they are now.
    robots_.obstacles(t, robot_radius_m_, obstacles_);
    ball_.process(frame, obstacles_);
    latest_s_ = std::max(latest_s_.value_or(t), t);
}

void Tracker::set_geometry(const vision::FieldGeometry& field, const std::optional<vision::BallModels>& models,
                           std::span<const vision::CameraInfo> cameras) {
    ball_.set_geometry(field, models, cameras);
    robot_radius_m_ = field.max_robot_radius_m;
}

Estimates Tracker::estimates() const {
    Estimates e;
    e.t_s = latest_s();
    e.ball = ball_.estimate(e.t_s);
    e.teams = robots_.estimate(e.t_s);
    return e;
}

}  // namespace rd::tracker
