#include "rd/tracker/robot_filter.hpp"

#include <algorithm>
#include <cmath>

namespace rd::tracker {

namespace {

using State = RobotModelFilter::State;
using Cov = RobotModelFilter::Cov;

constexpr double kInitialSpeedSigma_mps = 2.0;
constexpr double kInitialOmegaSigma_radps = 5.0;
constexpr double kInitialTurnSigma_radps = 1.0;
constexpr double kMinProbability = 1e-4;

// Differences with the heading wrapped.
State difference(const State& a, const State& b) {
    State d = a - b;
    d(2) = wrap_angle(d(2));
    return d;
}

}  // namespace

RobotFilter::RobotFilter(const Eigen::Vector2d& pos_m, double theta_rad, double t_s, const RobotConfig& config)
    : t_s_(t_s) {
    State x;
    x << pos_m, wrap_angle(theta_rad), 0.0, 0.0, 0.0, 0.0;
    const double sp = config.meas_sigma_m * config.meas_sigma_m;
    const double sa = config.meas_sigma_rad * config.meas_sigma_rad;
    const double sv = kInitialSpeedSigma_mps * kInitialSpeedSigma_mps;
    const double sw = kInitialOmegaSigma_radps * kInitialOmegaSigma_radps;
    const double st = kInitialTurnSigma_radps * kInitialTurnSigma_radps;
    const Cov p = (State() << sp, sp, sa, sv, sv, sw, st).finished().asDiagonal();
    models_ = {RobotModelFilter(RobotMotion::ConstantVelocity, x, p, t_s),
               RobotModelFilter(RobotMotion::CoordinatedTurn, x, p, t_s)};
    x_ = x;
}

void RobotFilter::mix(double dt, const RobotConfig& config) {
    // Each model may have become the other since the last step.
    const double stay = std::exp(-dt / std::max(config.model_dwell_s, 1e-3));
    const std::array<std::array<double, 2>, 2> trans{{{stay, 1.0 - stay}, {1.0 - stay, stay}}};
    std::array<double, 2> c{};
    for (int j = 0; j < 2; ++j) {
        c[static_cast<std::size_t>(j)] =
            trans[0][static_cast<std::size_t>(j)] * mu_[0] + trans[1][static_cast<std::size_t>(j)] * mu_[1];
    }
    std::array<State, 2> xs;
    std::array<Cov, 2> ps;
    for (std::size_t j = 0; j < 2; ++j) {
        const double w0 = trans[0][j] * mu_[0] / c[j];
        const double w1 = trans[1][j] * mu_[1] / c[j];
        // Mix around model j's own state so the heading wraps consistently.
        const State& ref = models_[j].state();
        const State d0 = difference(models_[0].state(), ref);
        const State d1 = difference(models_[1].state(), ref);
        State x = ref + w0 * d0 + w1 * d1;
        x(2) = wrap_angle(x(2));
        const State e0 = difference(models_[0].state(), x);
        const State e1 = difference(models_[1].state(), x);
        ps[j] =
            w0 * (models_[0].covariance() + e0 * e0.transpose()) + w1 * (models_[1].covariance() + e1 * e1.transpose());
        xs[j] = x;
    }
    for (std::size_t j = 0; j < 2; ++j) models_[j].reset(xs[j], ps[j]);
    mu_ = c;
}

void RobotFilter::combine() {
    const State d = difference(models_[1].state(), models_[0].state());
    x_ = models_[0].state() + mu_[1] * d;
    x_(2) = wrap_angle(x_(2));
}

void RobotFilter::predict(double t_s, const RobotConfig& config) {
    const double dt = t_s - t_s_;
    if (dt <= 0.0) return;
    mix(dt, config);
    for (auto& m : models_) m.predict(t_s, config);
    t_s_ = t_s;
    combine();
}

double RobotFilter::distance_m(const Eigen::Vector2d& z_m, double t_meas_s) const {
    const double lag = t_meas_s - t_s_;
    return (z_m - (pos_m() + vel_mps() * lag)).norm();
}

void RobotFilter::update(const Eigen::Vector2d& z_m, double theta_rad, bool has_theta, double t_meas_s,
                         const RobotConfig& config) {
    std::array<double, 2> ll{};
    for (std::size_t j = 0; j < 2; ++j) ll[j] = models_[j].update(z_m, theta_rad, has_theta, t_meas_s, config);
    // Probabilities from log-likelihoods, kept off zero so a model can come back.
    const double top = std::max(ll[0], ll[1]);
    std::array<double, 2> w{};
    for (std::size_t j = 0; j < 2; ++j) w[j] = mu_[j] * std::exp(ll[j] - top);
    const double sum = w[0] + w[1];
    for (std::size_t j = 0; j < 2; ++j) mu_[j] = std::clamp(w[j] / sum, kMinProbability, 1.0 - kMinProbability);
    combine();
}

}  // namespace rd::tracker
