#include "kick_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace rd::testkit {

namespace {

constexpr double kCoarseStep_s = 5e-4;  // the kick instant's grid: first everywhere,
constexpr double kStep_s = 1e-4;        // ... then around the best of those
constexpr double kAround_s = 0.01;      // (where the kick lies within a millisecond or two)
constexpr double kRestSpan_s = 0.1;     // detections of the ball lying still before the kick

struct Trial {
    double t_kick = 0.0;
    Eigen::Vector2d vel_mps;  // at t_s
    double chi2 = 0.0;
    double det = 0.0;  // of the normal equations: the flat priors' marginal weight
};

std::optional<Trial> solve(std::span<const TimedDetection> d, double t_kick, double t_s, const Eigen::Vector2d& u,
                           double decel) {
    Eigen::Matrix2d n = Eigen::Matrix2d::Zero();
    Eigen::Matrix2d b = Eigen::Matrix2d::Zero();
    for (const TimedDetection& s : d) {
        const double tau = std::max(0.0, s.t_s - t_kick);
        const Eigen::Vector2d r(1.0, tau);
        n += r * r.transpose();
        b += r * (s.z_m + 0.5 * decel * u * tau * tau).transpose();
    }
    const double det = n.determinant();
    if (det < 1e-14) return std::nullopt;
    const Eigen::Matrix2d x = n.inverse() * b;
    const Eigen::Vector2d p0 = x.row(0).transpose();
    const Eigen::Vector2d v0 = x.row(1).transpose();
    if (v0.dot(u) <= 0.0 || v0.norm() > kMaxKickSpeed_mps) return std::nullopt;
    Trial t;
    t.t_kick = t_kick;
    for (const TimedDetection& s : d) {
        const double tau = std::max(0.0, s.t_s - t_kick);
        t.chi2 += (p0 + v0 * tau - 0.5 * decel * u * tau * tau - s.z_m).squaredNorm();
    }
    t.vel_mps = v0 - decel * (t_s - t_kick) * u;
    t.det = det;
    return t;
}

}  // namespace

std::optional<Eigen::Vector2d> reference_kick_velocity(std::span<const TimedDetection> d, double t_s, double decel_mps2,
                                                       double sigma_m) {
    if (d.size() < 3) return std::nullopt;
    const auto by_time = [](const TimedDetection& a, const TimedDetection& b) { return a.t_s < b.t_s; };
    const TimedDetection first = *std::min_element(d.begin(), d.end(), by_time);
    const TimedDetection last = *std::max_element(d.begin(), d.end(), by_time);
    if (last.z_m == first.z_m) return std::nullopt;
    // The line: from the first detection to the last, then along the best fit's velocity.
    Eigen::Vector2d u = (last.z_m - first.z_m).normalized();
    std::vector<Trial> trials;
    const auto search = [&](double from, double to, double step) {
        trials.clear();
        for (double t_kick = from; t_kick <= to; t_kick += step) {
            if (const auto t = solve(d, t_kick, t_s, u, decel_mps2)) trials.push_back(*t);
        }
        return std::min_element(trials.begin(), trials.end(),
                                [](const Trial& a, const Trial& b) { return a.chi2 < b.chi2; });
    };
    const auto coarse = search(first.t_s, last.t_s, kCoarseStep_s);
    if (trials.empty() || coarse->vel_mps.norm() <= 0.0) return std::nullopt;
    u = coarse->vel_mps.normalized();
    const double t_best = coarse->t_kick;
    search(std::max(first.t_s, t_best - kAround_s), std::min(last.t_s, t_best + kAround_s), kStep_s);
    if (trials.empty()) return std::nullopt;
    double chi2_min = std::numeric_limits<double>::infinity();
    for (const Trial& t : trials) chi2_min = std::min(chi2_min, t.chi2);
    double weights = 0.0;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const Trial& t : trials) {
        const double w = std::exp(-(t.chi2 - chi2_min) / (2.0 * sigma_m * sigma_m)) / t.det;
        weights += w;
        sum += w * t.vel_mps;
    }
    return sum / weights;
}

ReferenceScore score_kick_against_reference(tracker::Tracker& tracker, const std::vector<Measurement>& frames,
                                            const BallWorld& world, const FrameWindow& window, double sigma_m) {
    double t_kick = 0.0;
    for (const BallEvent& e : world.events()) {
        if (e.kind == BallEventKind::Kick) {
            t_kick = e.t_s;
            break;
        }
    }
    ReferenceScore s;
    std::vector<TimedDetection> seen;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const Measurement& m = frames[i];
        tracker.process(m.frame);
        for (const auto& b : m.frame.balls) {
            if (m.frame.t_capture_s >= t_kick - kRestSpan_s) seen.push_back({m.frame.t_capture_s, b.pos_m});
        }
        const double t = tracker.latest_s();
        if (!window(i, t)) continue;
        const auto est = tracker.estimates().ball;
        const auto ref = reference_kick_velocity(seen, t, world.physics().sliding_decel_mps2(), sigma_m);
        if (!est || !ref) continue;
        const Eigen::Vector2d truth = world.truth_at(t).vel_mps;
        const double mine = (est->vel_mps - truth).norm();
        const double best = (*ref - truth).norm();
        s.tracker_mps.add(mine);
        s.reference_mps.add(best);
        s.excess_mps.add(mine - best);
        ++s.n;
    }
    return s;
}

}  // namespace rd::testkit
