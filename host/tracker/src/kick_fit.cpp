#include "rd/tracker/kick_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Dense>

namespace rd::tracker {

namespace {

constexpr double kStep_s = 2e-4;           // the kick time's search step: 1 mm at 5 m/s
constexpr int kMaxSteps = 1000;            // ... over at most 0.2 s of rest
constexpr double kAdmissibleChi2 = 4.0;    // kick times within two sigmas of the best fit
constexpr double kSameInstant_s = 1e-3;    // cameras exposing together see one instant
constexpr double kMaxDirectionMiss = 3.0;  // a given direction off the detections' by more sigmas is not used
constexpr double kMinAlong_mps = 0.5;      // the speed the direction's prior scales with, at least

struct Trial {
    double t_kick = 0.0;
    Eigen::Vector2d p0{0.0, 0.0};
    Eigen::Vector2d v0{0.0, 0.0};
    double var_along = 0.0;  // of v0 along u and across it, in units of the detection noise's variance
    double var_across = 0.0;
    double chi2 = 0.0;
};

// The best (p0, v0) for this kick time, along u and across it; nullopt if the detections
// cannot tell them. across_prior: the weight of the prior of no speed across u (s^2: the
// detection variance over the prior's, per speed along), 0 for none.
std::optional<Trial> solve(std::span<const SeenBall> all, double t_kick, const Eigen::Vector2d& u, double decel,
                           double across_prior) {
    const Eigen::Vector2d w(-u.y(), u.x());
    Eigen::Matrix2d n = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b_along = Eigen::Vector2d::Zero();
    Eigen::Vector2d b_across = Eigen::Vector2d::Zero();
    for (const SeenBall& s : all) {
        const double tau = std::max(0.0, s.t_s - t_kick);
        const Eigen::Vector2d r(1.0, tau);
        n += r * r.transpose();
        b_along += r * (s.seen_m.dot(u) + 0.5 * decel * tau * tau);
        b_across += r * s.seen_m.dot(w);
    }
    if (std::abs(n.determinant()) < 1e-14) return std::nullopt;
    Trial t;
    t.t_kick = t_kick;
    const Eigen::Matrix2d n_inv = n.inverse();
    const Eigen::Vector2d along = n_inv * b_along;
    double lambda = 0.0;
    if (across_prior > 0.0) {
        const double speed = std::max(kMinAlong_mps, along(1));
        lambda = across_prior / (speed * speed);
    }
    Eigen::Matrix2d n_across = n;
    n_across(1, 1) += lambda;
    const Eigen::Matrix2d n_across_inv = n_across.inverse();
    const Eigen::Vector2d across = n_across_inv * b_across;
    t.p0 = along(0) * u + across(0) * w;
    t.v0 = along(1) * u + across(1) * w;
    t.var_along = n_inv(1, 1);
    t.var_across = n_across_inv(1, 1);
    for (const SeenBall& s : all) {
        const double tau = std::max(0.0, s.t_s - t_kick);
        t.chi2 += (t.p0 + t.v0 * tau - 0.5 * decel * u * tau * tau - s.seen_m).squaredNorm();
    }
    t.chi2 += lambda * across(1) * across(1);
    return t;
}

}  // namespace

std::optional<KickFit> fit_kick(std::span<const SeenBall> rest, std::span<const SeenBall> moved, double decel_mps2,
                                double sigma_m, double max_speed_mps, const std::optional<KickDirection>& direction) {
    if (rest.size() < 2 || moved.empty()) return std::nullopt;
    std::vector<SeenBall> all(rest.begin(), rest.end());
    all.insert(all.end(), moved.begin(), moved.end());
    const auto by_time = [](const SeenBall& a, const SeenBall& b) { return a.t_s < b.t_s; };
    const double t_first_moved = std::min_element(moved.begin(), moved.end(), by_time)->t_s;
    const SeenBall& last = *std::max_element(moved.begin(), moved.end(), by_time);
    const double t_from = std::min_element(rest.begin(), rest.end(), by_time)->t_s;
    Eigen::Vector2d rest_mean = Eigen::Vector2d::Zero();
    for (const SeenBall& s : rest) rest_mean += s.seen_m;
    rest_mean /= static_cast<double>(rest.size());
    const Eigen::Vector2d along = last.seen_m - rest_mean;
    if (along.norm() < 1e-9) return std::nullopt;
    Eigen::Vector2d u = along / along.norm();
    // The given direction, unless the detections' is off it by more than their noise and its
    // uncertainty can explain.
    double across_prior = 0.0;
    if (direction && direction->sigma_rad > 0.0) {
        const double miss = std::abs(u.x() * direction->unit.y() - u.y() * direction->unit.x());
        const double sigma = std::hypot(direction->sigma_rad, sigma_m / along.norm());
        if (u.dot(direction->unit) > 0.0 && miss <= kMaxDirectionMiss * sigma) {
            u = direction->unit;
            across_prior = (sigma_m * sigma_m) / (direction->sigma_rad * direction->sigma_rad);
        }
    }
    // One instant cannot tell a late fast kick from an early slow one (a push off the dribbler
    // from a shot): every speed up to the fastest would fit it.
    const bool one_instant =
        std::all_of(moved.begin(), moved.end(), [&](const SeenBall& s) { return last.t_s - s.t_s < kSameInstant_s; });
    if (one_instant) return std::nullopt;

    // The kick came before the last instant but one, which may follow the first moved one: a
    // detection taken for a moved one can still show the ball lying (noise put it behind where
    // it lay; the kick came after it), and a kick time up to then holds it at rest. The last two
    // instants tell the speed.
    double t_latest = t_first_moved;
    for (const SeenBall& s : moved)
        if (last.t_s - s.t_s >= kSameInstant_s) t_latest = std::max(t_latest, s.t_s);
    std::vector<Trial> trials;
    const int steps = std::min(kMaxSteps, static_cast<int>((t_latest - t_from) / kStep_s));
    for (int i = 0; i <= steps; ++i) {
        auto t = solve(all, t_latest - i * kStep_s, u, decel_mps2, across_prior);
        if (!t || t->v0.dot(u) <= 0.0 || t->v0.norm() > max_speed_mps) continue;
        trials.push_back(*t);
    }
    if (trials.empty()) return std::nullopt;
    const auto best =
        std::min_element(trials.begin(), trials.end(), [](const Trial& a, const Trial& b) { return a.chi2 < b.chi2; });
    const double admissible = best->chi2 + kAdmissibleChi2 * sigma_m * sigma_m;
    double v_lo = std::numeric_limits<double>::infinity();
    double v_hi = 0.0;
    for (const Trial& t : trials) {
        if (t.chi2 > admissible) continue;
        v_lo = std::min(v_lo, t.v0.dot(u));
        v_hi = std::max(v_hi, t.v0.dot(u));
    }
    // The middle of the admissible speeds: the two sigmas either side of the best fit.
    const double v_mid = 0.5 * (v_lo + v_hi);
    const Trial* pick = nullptr;
    for (const Trial& t : trials) {
        if (t.chi2 <= admissible &&
            (pick == nullptr || std::abs(t.v0.dot(u) - v_mid) < std::abs(pick->v0.dot(u) - v_mid)))
            pick = &t;
    }
    KickFit f;
    f.t_kick_s = pick->t_kick;
    f.rest_m = pick->p0;
    f.t_s = last.t_s;
    const double tau = std::max(0.0, f.t_s - pick->t_kick);
    const double slowed = std::min(decel_mps2 * tau, pick->v0.norm());
    f.pos_m = pick->p0 + pick->v0 * tau - 0.5 * decel_mps2 * u * tau * tau;
    f.vel_mps = pick->v0 - slowed * u;
    const double lsq_sigma = sigma_m * std::sqrt(pick->var_along);
    f.speed_sigma_mps = std::max(lsq_sigma, 0.25 * (v_hi - v_lo));  // the range spans two sigmas each way
    f.cross_sigma_mps = sigma_m * std::sqrt(pick->var_across);
    f.chi2 = pick->chi2 / (sigma_m * sigma_m);
    f.dof = 2 * static_cast<int>(all.size()) - 5;
    return f;
}

}  // namespace rd::tracker
