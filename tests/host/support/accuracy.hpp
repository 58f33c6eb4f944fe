#pragma once
// Runs synthetic measurements through the tracker and compares with ground truth.
#include <cstdint>
#include <vector>

#include "rd/tracker/tracker.hpp"
#include "synthetic.hpp"

namespace rd::testkit {

struct Rmse {
    double sum_sq = 0.0;
    std::uint64_t n = 0;
    void add(double err) {
        sum_sq += err * err;
        ++n;
    }
    // Another's errors counted in with these.
    void merge(const Rmse& other) {
        sum_sq += other.sum_sq;
        n += other.n;
    }
    [[nodiscard]] double value() const;
};

struct BallAccuracy {
    Rmse raw_pos_m;  // detections vs truth
    Rmse pos_m;      // tracker vs truth, after every frame
    Rmse vel_mps;
    std::uint64_t frames_without_ball = 0;  // truth has a ball, tracker none
};

// Errors counted only for frames with capture time in [score_from_s, score_until_s).
[[nodiscard]] BallAccuracy ball_accuracy(tracker::Tracker& tracker, const std::vector<Measurement>& ms,
                                         double score_from_s, double score_until_s = 1e9);

}  // namespace rd::testkit
