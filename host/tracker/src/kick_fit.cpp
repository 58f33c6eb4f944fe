#include "rd/tracker/kick_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Dense>

namespace rd::tracker {

namespace {

constexpr double kStep_s = 2e-4;         // the kick time's search step: 1 mm at 5 m/s
constexpr int kMaxSteps = 1000;          // ... over at most 0.2 s of rest
constexpr double kAdmissibleChi2 = 4.0;  // kick times within two sigmas of the best fit
constexpr double kSameInstant_s = 1e-3;  // cameras exposing together see one instant

struct Trial {
    double t_kick = 0.0;
    Eigen::Vector2d p0{0.0, 0.0};
    Eigen::Vector2d v0{0.0, 0.0};
    Eigen::Matrix2d n_inv = Eigen::Matrix2d::Zero();  // per axis (both alike)
    double chi2 = 0.0;
};

// The best (p0, v0) for this kick time; nullopt if the detections cannot tell them.
std::optional<Trial> solve(std::span<const SeenBall> all, double t_kick, const Eigen::Vector2d& u, double decel) {
    Eigen::Matrix2d n = Eigen::Matrix2d::Zero();
    Eigen::Matrix<double, 2, 2> b = Eigen::Matrix2d::Zero();  // columns: axes
    for (const SeenBall& s : all) {
        const double tau = std::max(0.0, s.t_s - t_kick);
        const Eigen::Vector2d r(1.0, tau);
        n += r * r.transpose();
        b += r * (s.seen_m + 0.5 * decel * u * tau * tau).transpose();
    }
    if (std::abs(n.determinant()) < 1e-14) return std::nullopt;
    Trial t;
    t.t_kick = t_kick;
    t.n_inv = n.inverse();
    const Eigen::Matrix2d x = t.n_inv * b;
    t.p0 = x.row(0).transpose();
    t.v0 = x.row(1).transpose();
    for (const SeenBall& s : all) {
        const double tau = std::max(0.0, s.t_s - t_kick);
        t.chi2 += (t.p0 + t.v0 * tau - 0.5 * decel * u * tau * tau - s.seen_m).squaredNorm();
    }
    return t;
}

}  // namespace

std::optional<KickFit> fit_kick(std::span<const SeenBall> rest, std::span<const SeenBall> moved, double decel_mps2,
                                double sigma_m, double max_speed_mps) {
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
    const Eigen::Vector2d u = along / along.norm();
    // One instant cannot tell a late fast kick from an early slow one (a push off the dribbler
    // from a shot): every speed up to the fastest would fit it.
    const bool one_instant =
        std::all_of(moved.begin(), moved.end(), [&](const SeenBall& s) { return last.t_s - s.t_s < kSameInstant_s; });
    if (one_instant) return std::nullopt;

    std::vector<Trial> trials;
    const int steps = std::min(kMaxSteps, static_cast<int>((t_first_moved - t_from) / kStep_s));
    for (int i = 0; i <= steps; ++i) {
        auto t = solve(all, t_first_moved - i * kStep_s, u, decel_mps2);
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
    const double lsq_sigma = sigma_m * std::sqrt(pick->n_inv(1, 1));
    f.speed_sigma_mps = std::max(lsq_sigma, 0.25 * (v_hi - v_lo));  // the range spans two sigmas each way
    f.cross_sigma_mps = lsq_sigma;
    f.chi2 = pick->chi2 / (sigma_m * sigma_m);
    f.dof = 2 * static_cast<int>(all.size()) - 5;
    return f;
}

}  // namespace rd::tracker
