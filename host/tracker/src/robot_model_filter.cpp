#include "rd/tracker/robot_model_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

namespace rd::tracker {

namespace {

constexpr double kMaxTurn_radps = 10.0;

template <int Rows>
Eigen::Matrix<double, Rows, 7> measurement_model(double lag_s) {
    // z = pose + rate * lag: measurements slightly older than the filter time.
    Eigen::Matrix<double, Rows, 7> h = Eigen::Matrix<double, Rows, 7>::Zero();
    for (int i = 0; i < Rows; ++i) {
        h(i, i) = 1.0;
        h(i, i + 3) = lag_s;
    }
    return h;
}

// The state dt later. Coordinated turn: the velocity turns at x(6) while the speed holds.
RobotModelFilter::State move(const RobotModelFilter::State& x, double dt, RobotMotion motion) {
    RobotModelFilter::State out = x;
    out(2) += x(5) * dt;
    const Eigen::Vector2d v = x.segment<2>(3);
    const double w = motion == RobotMotion::CoordinatedTurn ? x(6) : 0.0;
    const double a = w * dt;
    // sin(a)/w and (1 - cos(a))/w, with their limits at w = 0.
    const double s = std::abs(a) < 1e-6 ? dt * (1.0 - a * a / 6.0) : std::sin(a) / w;
    const double c = std::abs(a) < 1e-6 ? dt * (a / 2.0) : (1.0 - std::cos(a)) / w;
    out(0) += s * v.x() - c * v.y();
    out(1) += c * v.x() + s * v.y();
    out(3) = std::cos(a) * v.x() - std::sin(a) * v.y();
    out(4) = std::sin(a) * v.x() + std::cos(a) * v.y();
    return out;
}

// d(state after dt)/d(state before), analytically.
RobotModelFilter::Cov jacobian(const RobotModelFilter::State& x, double dt, RobotMotion motion) {
    RobotModelFilter::Cov f = RobotModelFilter::Cov::Identity();
    f(2, 5) = dt;
    if (motion == RobotMotion::ConstantVelocity) {
        f(0, 3) = dt;
        f(1, 4) = dt;
        return f;
    }
    const double w = x(6);
    const double a = w * dt;
    const double sa = std::sin(a);
    const double ca = std::cos(a);
    const bool small = std::abs(a) < 1e-4;
    const double s = small ? dt * (1.0 - a * a / 6.0) : sa / w;
    const double c = small ? dt * (a / 2.0) : (1.0 - ca) / w;
    const double ds = small ? -w * dt * dt * dt / 3.0 : dt * ca / w - sa / (w * w);
    const double dc = small ? dt * dt / 2.0 : dt * sa / w - (1.0 - ca) / (w * w);
    const Eigen::Vector2d v = x.segment<2>(3);
    f(0, 3) = s;
    f(0, 4) = -c;
    f(1, 3) = c;
    f(1, 4) = s;
    f(0, 6) = ds * v.x() - dc * v.y();
    f(1, 6) = dc * v.x() + ds * v.y();
    f(3, 3) = ca;
    f(3, 4) = -sa;
    f(4, 3) = sa;
    f(4, 4) = ca;
    f(3, 6) = dt * (-sa * v.x() - ca * v.y());
    f(4, 6) = dt * (ca * v.x() - sa * v.y());
    return f;
}

template <int Rows>
double log_likelihood(const Eigen::Matrix<double, Rows, 1>& y, const Eigen::Matrix<double, Rows, Rows>& s) {
    return -0.5 * (y.dot(s.ldlt().solve(y)) + std::log(s.determinant()) + Rows * std::log(2.0 * std::numbers::pi));
}

}  // namespace

double wrap_angle(double rad) {
    constexpr double two_pi = 2.0 * std::numbers::pi;
    double r = std::fmod(rad + std::numbers::pi, two_pi);
    if (r < 0.0) r += two_pi;
    return r - std::numbers::pi;
}

void RobotModelFilter::predict(double t_s, const RobotConfig& config) {
    const double dt = t_s - t_s_;
    if (dt <= 0.0) return;
    const Cov f = jacobian(x_, dt, motion_);
    x_ = move(x_, dt, motion_);
    x_(2) = wrap_angle(x_(2));
    x_(6) = std::clamp(x_(6), -kMaxTurn_radps, kMaxTurn_radps);
    const double ql = config.accel_noise_mps2 * config.accel_noise_mps2;
    const double qa = config.angular_accel_noise_radps2 * config.angular_accel_noise_radps2;
    const Eigen::Vector3d q(ql, ql, qa);
    Cov qm = Cov::Zero();
    for (int i = 0; i < 3; ++i) {
        const auto qi = static_cast<Eigen::Index>(i);
        qm(qi, qi) = q(qi) * dt * dt * dt * dt / 4.0;
        qm(qi, qi + 3) = q(qi) * dt * dt * dt / 2.0;
        qm(qi + 3, qi) = qm(qi, qi + 3);
        qm(qi + 3, qi + 3) = q(qi) * dt * dt;
    }
    qm(6, 6) = config.turn_noise_radps2 * config.turn_noise_radps2 * dt;
    p_ = f * p_ * f.transpose() + qm;
    t_s_ = t_s;
}

void RobotModelFilter::settle(const Cov& kh) {
    // (I - KH) P, kept symmetric: a third of the Joseph form's work, for 32 robots x 2
    // models per frame; the measurement noise keeps it well conditioned.
    p_ -= kh * p_;
    p_ = 0.5 * (p_ + p_.transpose()).eval();
}

double RobotModelFilter::update(const Eigen::Vector2d& z_m, double theta_rad, bool has_theta, double t_meas_s,
                                const RobotConfig& config) {
    const double lag = std::min(0.0, t_meas_s - t_s_);
    const double sp = config.meas_sigma_m * config.meas_sigma_m;
    double ll = 0.0;
    if (has_theta) {
        const auto h = measurement_model<3>(lag);
        Eigen::Vector3d y = Eigen::Vector3d(z_m.x(), z_m.y(), theta_rad) - h * x_;
        y(2) = wrap_angle(y(2));
        const Eigen::Vector3d rd(sp, sp, config.meas_sigma_rad * config.meas_sigma_rad);
        const Eigen::Matrix3d r = rd.asDiagonal();
        const Eigen::Matrix3d s = h * p_ * h.transpose() + r;
        ll = log_likelihood<3>(y, s);
        const Eigen::Matrix<double, 7, 3> k = p_ * h.transpose() * s.inverse();
        x_ += k * y;
        settle(k * h);
    } else {
        const auto h = measurement_model<2>(lag);
        const Eigen::Vector2d y = z_m - h * x_;
        const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * sp;
        const Eigen::Matrix2d s = h * p_ * h.transpose() + r;
        ll = log_likelihood<2>(y, s);
        const Eigen::Matrix<double, 7, 2> k = p_ * h.transpose() * s.inverse();
        x_ += k * y;
        settle(k * h);
    }
    x_(2) = wrap_angle(x_(2));
    x_(6) = std::clamp(x_(6), -kMaxTurn_radps, kMaxTurn_radps);
    return ll;
}

}  // namespace rd::tracker
