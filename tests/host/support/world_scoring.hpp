#pragma once
// Scores the tracker against BallWorld's truth: after every frame, the tracker's
// estimate at its own latest time against where the ball (or robot) really was then.
// Raw error: each detection against the truth at its frame's true exposure.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "accuracy.hpp"
#include "ball_world.hpp"
#include "rd/tracker/tracker.hpp"

namespace rd::testkit {

struct Worst {
    double value = 0.0;
    void add(double v) { value = std::max(value, v); }
};

struct BallScore {
    Rmse raw_m;
    Rmse pos_m;
    Rmse vel_mps;
    Worst worst_pos_m;
    Worst worst_vel_mps;
    std::uint64_t frames_without_ball = 0;
};

// Which instants count (true time).
using Window = std::function<bool(double t_s)>;
// ... and which frames: the estimate after frames[frame] was processed, at t_s.
using FrameWindow = std::function<bool(std::size_t frame, double t_s)>;

// Steady rolling: the truth rolls at >= 0.1 m/s, at least settle_s after the last event
// (kick, bounce, start of rolling, placement) and after the start of the run.
[[nodiscard]] Window rolling_window(const BallWorld& world, double settle_s = 0.25);
// The span_s after each event of this kind.
[[nodiscard]] Window after_events(const BallWorld& world, BallEventKind kind, double span_s = 0.1);

// Runs the frames through the tracker and scores the instants in the window.
[[nodiscard]] BallScore score_ball(tracker::Tracker& tracker, const std::vector<Measurement>& frames,
                                   const BallWorld& world, const Window& window);
[[nodiscard]] BallScore score_ball(tracker::Tracker& tracker, const std::vector<Measurement>& frames,
                                   const BallWorld& world, const FrameWindow& window);

// How long after t_s (an event) the velocity error last exceeded threshold_mps, within
// span_s: from then on the estimate holds.
[[nodiscard]] double settle_time(tracker::Tracker& tracker, const std::vector<Measurement>& frames,
                                 const BallWorld& world, double t_s, double threshold_mps, double span_s = 0.1);

// From the frame that brings the n-th detection showing each event of this kind (the
// ball off_m off the path it was on), in the order the frames arrive, to span_s after the
// event: the tracker cannot know of an event before a camera's frame shows it to it, nor
// its velocity from one detection. Frames of other cameras with later capture times that
// arrive before it do not count (the estimate then is the one before the event). At 3 mm
// noise a ball truly 1 cm off is seen 4-16 mm off (2 sigma), and one at rest is seen 1 cm
// off every second or two (two cameras at 60 Hz): no tracker can take such a detection for
// a kick without taking noise for kicks. A ball 2 cm off (6.7 sigma) is seen at least 14 mm
// off, which noise never does.
constexpr double kShowsEvent_m = 0.01;
constexpr double kShowsEventBeyondNoise_m = 0.02;
[[nodiscard]] FrameWindow after_detections(const BallWorld& world, const std::vector<Measurement>& frames,
                                           BallEventKind kind, int n, double span_s = 0.1,
                                           double off_m = kShowsEvent_m);
// The same from the first detection showing the event at least apart_s (capture time) after
// the first one that showed it: a velocity needs detections apart (two 4 ms apart, as two
// cameras' can be, tell it to +-1 m/s at 3 mm noise; 12 ms apart to +-0.35 m/s).
[[nodiscard]] FrameWindow after_detections_apart(const BallWorld& world, const std::vector<Measurement>& frames,
                                                 BallEventKind kind, double apart_s, double span_s = 0.1,
                                                 double off_m = kShowsEvent_m);

// The Cramer-Rao bound of the velocity that detections at these capture times allow at
// sigma_m noise, when where and when the ball set off are unknown (a kick at an unknown
// instant, a bounce): the slope of a line through them, sigma / sqrt(sum (t - mean t)^2).
// It depends on the times alone, not on what the noise drew. Infinite below two instants.
[[nodiscard]] double line_velocity_bound(std::span<const double> t_s, double sigma_m);
// From the frame with which the detections exposed since each event of this kind (their
// ball moving as it does after it) bound the velocity to bound_mps, to span_s after the event.
[[nodiscard]] FrameWindow after_velocity_bound(const BallWorld& world, const std::vector<Measurement>& frames,
                                               BallEventKind kind, double sigma_m, double bound_mps,
                                               double span_s = 0.1);
// The bound the detections exposed since the first event of this kind allow with the frames
// up to and including frames[frame].
[[nodiscard]] double velocity_bound_at(const BallWorld& world, const std::vector<Measurement>& frames,
                                       BallEventKind kind, std::size_t frame, double sigma_m);

// The detection of the ball after t_s (1 = the first) after which the estimate is
// within tolerance_m of the truth; 0 if none of the next 60 does.
[[nodiscard]] int frames_to_find(tracker::Tracker& tracker, const std::vector<Measurement>& frames,
                                 const BallWorld& world, double t_s, double tolerance_m);

struct RobotScore {
    Rmse raw_m;
    Rmse pos_m;
    Rmse vel_mps;
    Rmse theta_rad;
    Rmse omega_radps;
};

// One robot's track after from_s against its pose function.
[[nodiscard]] RobotScore score_robot(tracker::Tracker& tracker, const std::vector<Measurement>& frames,
                                     const WorldRobot& robot, double from_s);

}  // namespace rd::testkit
