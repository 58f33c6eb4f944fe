#include "rd/tracker/ball_filter.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Dense>

namespace rd::tracker {

namespace {

using Meas = Eigen::Matrix<double, 2, 6>;

constexpr double kMinRollDecel = 0.02;
constexpr double kMaxRollDecel = 3.0;
constexpr double kMinSlideDecel = 0.5;
constexpr double kMaxSlideDecel = 10.0;
constexpr double kNearMargin_m = 0.2;

// z = p + v * (t_meas - t_filter): exact for the constant-velocity part.
Meas measurement_model(double lag_s) {
    Meas h = Meas::Zero();
    h.leftCols<2>().setIdentity();
    h.block<2, 2>(0, 2) = Eigen::Matrix2d::Identity() * lag_s;
    return h;
}

BallParams params_of(const BallFilter::State& x, const BallWorldModel& w) {
    BallParams p;
    p.roll_decel_mps2 = x(4);
    p.slide_decel_mps2 = x(5);
    p.k_switch = w.k_switch;
    p.wall_restitution = w.wall_restitution;
    p.robot_restitution = w.robot_restitution;
    p.radius_m = w.radius_m;
    return p;
}

struct Step {
    BallFilter::State x;
    Eigen::Vector2d spin;
    MotionReport report;
};

Step motion(const BallFilter::State& x, const Eigen::Vector2d& spin, double t0, double dt, const BallWorldModel& w) {
    Step s;
    const BallKinematics b =
        propagate({x.head<2>(), x.segment<2>(2), spin}, t0, dt, params_of(x, w), w.walls, w.robots, &s.report);
    s.x = x;
    s.x.head<2>() = b.pos_m;
    s.x.segment<2>(2) = b.vel_mps;
    s.spin = b.spin_vel_mps;
    return s;
}

}  // namespace

BallFilter::BallFilter(const BallKinematics& b, const Eigen::Vector4d& sigmas, double roll_decel, double slide_decel,
                       const Eigen::Vector2d& decel_sigmas, double t_s)
    : spin_vel_(b.spin_vel_mps), t_s_(t_s) {
    x_ << b.pos_m, b.vel_mps, roll_decel, slide_decel;
    p_.setZero();
    p_.diagonal() << sigmas.cwiseAbs2(), decel_sigmas.cwiseAbs2();
}

BallWorldModel BallFilter::nearby(const BallWorldModel& world, double dt) const {
    // Only robots the ball could reach in dt matter (the Jacobian runs the motion 7 times).
    BallWorldModel near = world;
    near_.clear();
    const double reach = vel_mps().norm() * dt + world.radius_m;
    for (const Obstacle& o : world.robots) {
        const Eigen::Vector2d at = o.pos_m + o.vel_mps * (t_s_ - o.t_s);
        if ((at - pos_m()).norm() <= reach + o.radius_m + o.vel_mps.norm() * dt + kNearMargin_m) near_.push_back(o);
    }
    near.robots = near_;
    return near;
}

BallKinematics BallFilter::extrapolate(double t_s, const BallWorldModel& world) const {
    if (t_s <= t_s_) return kinematics();
    return propagate(kinematics(), t_s_, t_s - t_s_, params_of(x_, world), world.walls, world.robots);
}

void BallFilter::predict(double t_s, const BallConfig& config, const BallWorldModel& all) {
    const double dt = t_s - t_s_;
    if (dt <= 0.0) return;
    const BallWorldModel world = nearby(all, dt);
    const Step base = motion(x_, spin_vel_, t_s_, dt, world);
    // Numerical Jacobian of the motion: bounces and phase switches included.
    Cov f;
    // Steps large enough to see past the stop of a ball at rest (its Jacobian is flat there).
    constexpr std::array<double, 6> eps{1e-3, 1e-3, 0.05, 0.05, 0.05, 0.05};
    const bool rolling = !sliding();
    for (int j = 0; j < 6; ++j) {
        State xj = x_;
        xj(j) += eps[static_cast<std::size_t>(j)];
        // A rolling ball with another velocity is still rolling: its spin goes along.
        const Eigen::Vector2d spin = rolling ? xj.segment<2>(2).eval() : spin_vel_;
        f.col(j) = (motion(xj, spin, t_s_, dt, world).x - base.x) / eps[static_cast<std::size_t>(j)];
    }
    const bool sliding_now = sliding() || base.report.bounced;
    const double qa = std::pow(sliding_now ? config.slide_accel_noise_mps2 : config.accel_noise_mps2, 2);
    Cov q = Cov::Zero();
    q.topLeftCorner<2, 2>() = Eigen::Matrix2d::Identity() * (qa * dt * dt * dt / 3.0);
    q.block<2, 2>(0, 2) = Eigen::Matrix2d::Identity() * (qa * dt * dt / 2.0);
    q.block<2, 2>(2, 0) = q.block<2, 2>(0, 2);
    q.block<2, 2>(2, 2) = Eigen::Matrix2d::Identity() * (qa * dt);
    q(4, 4) = config.roll_decel_walk_mps2 * config.roll_decel_walk_mps2 * dt;
    q(5, 5) = config.slide_decel_walk_mps2 * config.slide_decel_walk_mps2 * dt;
    if (base.report.bounced) {
        // Restitution is a guess: the speed off the contact is uncertain along its normal by
        // the restitution's uncertainty times the speed it came in at; across it (contact
        // friction, spin) by less. An isotropic spread would let one noisy detection turn it.
        const double sn = config.restitution_sigma * base.report.bounce_in_mps;
        const double st = config.bounce_speed_sigma * base.x.segment<2>(2).norm();
        const Eigen::Vector2d n = base.report.bounce_normal;
        const Eigen::Matrix2d nn = n * n.transpose();
        q.block<2, 2>(2, 2) += nn * (sn * sn) + (Eigen::Matrix2d::Identity() - nn) * (st * st);
    }
    x_ = base.x;
    spin_vel_ = base.spin;
    p_ = f * p_ * f.transpose() + q;
    x_(4) = std::clamp(x_(4), kMinRollDecel, kMaxRollDecel);
    x_(5) = std::clamp(x_(5), kMinSlideDecel, kMaxSlideDecel);
    t_s_ = t_s;
}

Eigen::Matrix2d BallFilter::measurement_noise(const BallConfig& config) const {
    // Stamps of different cameras disagree by about a millisecond: at speed that is
    // position noise along the motion.
    const Eigen::Vector2d v = vel_mps();
    const double sv = config.timing_sigma_s;
    return Eigen::Matrix2d::Identity() * (config.meas_sigma_m * config.meas_sigma_m) + v * v.transpose() * (sv * sv);
}

double BallFilter::innovation_m(const Eigen::Vector2d& z_m, double t_meas_s) const {
    return (z_m - measurement_model(t_meas_s - t_s_) * x_).norm();
}

double BallFilter::gate_m(double t_meas_s, const BallConfig& config) const {
    return std::max(config.gate_min_m, sigmas_m(t_meas_s, config, config.gate_sigma));
}

double BallFilter::sigmas_m(double t_meas_s, const BallConfig& config, double sigmas) const {
    const Meas h = measurement_model(t_meas_s - t_s_);
    const Eigen::Matrix2d s = h * p_ * h.transpose() + measurement_noise(config);
    // Largest standard deviation of the innovation (eigenvalue of a 2x2 SPD matrix).
    const double tr = s.trace();
    const double det = s.determinant();
    const double max_eig = 0.5 * tr + std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
    return sigmas * std::sqrt(max_eig);
}

void BallFilter::update(const Eigen::Vector2d& z_m, double t_meas_s, const BallConfig& config) {
    const bool was_rolling = !sliding();
    const Meas h = measurement_model(std::min(0.0, t_meas_s - t_s_));
    const Eigen::Matrix2d r = measurement_noise(config);
    const Eigen::Matrix2d s = h * p_ * h.transpose() + r;
    const Eigen::Matrix<double, 6, 2> k = p_ * h.transpose() * s.inverse();
    x_ += k * (z_m - h * x_);
    // Joseph form keeps P symmetric and positive under rounding.
    const Cov ikh = Cov::Identity() - k * h;
    p_ = ikh * p_ * ikh.transpose() + k * r * k.transpose();
    x_(4) = std::clamp(x_(4), kMinRollDecel, kMaxRollDecel);
    x_(5) = std::clamp(x_(5), kMinSlideDecel, kMaxSlideDecel);
    // A rolling ball stays rolling when its velocity is corrected: its spin follows.
    if (was_rolling) spin_vel_ = vel_mps();
}

}  // namespace rd::tracker
