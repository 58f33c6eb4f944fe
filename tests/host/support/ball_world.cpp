#include "ball_world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace rd::testkit {

namespace {

constexpr double kStep_s = 1e-4;
constexpr double kRollingSlip_mps = 1e-6;  // contact slip below this: rolling
constexpr double kSpinDecay_per_s = 1.0;   // vertical spin dies by pivoting friction

// The contact point's velocity on the floor is v + w x (0, 0, -r).
Eigen::Vector2d slip(const BallState& b, double r) {
    return b.vel_mps + Eigen::Vector2d(-r * b.spin_radps.y(), r * b.spin_radps.x());
}

void match_rolling_spin(BallState& b, double r) {
    b.spin_radps.x() = -b.vel_mps.y() / r;
    b.spin_radps.y() = b.vel_mps.x() / r;
}

}  // namespace

std::vector<WorldCamera> world_cameras() {
    std::vector<WorldCamera> cams;
    const double overlap = 0.3;
    const std::array<double, 4> offsets{0.0, 0.0007, -0.0005, 0.0003};
    std::uint32_t id = 0;
    for (int sx = -1; sx <= 1; sx += 2) {
        for (int sy = -1; sy <= 1; sy += 2) {
            WorldCamera c;
            c.id = id;
            c.min_m = {sx < 0 ? -6.5 : -overlap, sy < 0 ? -5.0 : -overlap};
            c.max_m = {sx < 0 ? overlap : 6.5, sy < 0 ? overlap : 5.0};
            c.position_m = {sx * 3.0, sy * 2.25, 4.0};
            c.phase_s = 0.0041 * id;
            c.clock_offset_s = offsets[id];
            cams.push_back(c);
            ++id;
        }
    }
    return cams;
}

void BallWorld::place_rolling(const Eigen::Vector2d& pos_m, const Eigen::Vector2d& vel_mps) {
    ball_.pos_m = pos_m;
    ball_.vel_mps = vel_mps;
    ball_.spin_radps.setZero();
    match_rolling_spin(ball_, physics_.radius_m);
    ball_.rolling = true;
}

double BallWorld::rolling_decel(const Eigen::Vector2d& p) const {
    // Carpet is not uniform: seams and wear, a few per cent over metres.
    const double variation = physics_.carpet_variation * std::sin(1.7 * p.x() + 0.3) * std::sin(1.3 * p.y() - 0.8);
    return physics_.rolling_decel_mps2 * (1.0 + variation);
}

void BallWorld::step(double t_s, double dt) {
    const double r = physics_.radius_m;
    const double k = physics_.inertia_factor;
    BallState& b = ball_;
    const Eigen::Vector2d v0 = b.vel_mps;
    b.spin_radps.z() *= std::exp(-kSpinDecay_per_s * dt);
    if (!b.rolling) {
        const Eigen::Vector2d u = slip(b, r);
        const double slip_speed = u.norm();
        const double friction = physics_.sliding_decel_mps2();
        // The slip shrinks at (1 + 1/k) times the friction deceleration, along a line.
        const double slip_rate = friction * (1.0 + 1.0 / k);
        const double fraction = slip_speed <= slip_rate * dt ? slip_speed / (slip_rate * dt) : 1.0;
        if (slip_speed > kRollingSlip_mps) {
            const Eigen::Vector2d a = -friction * u / slip_speed;
            b.vel_mps += a * dt * fraction;
            b.spin_radps.x() += a.y() / (k * r) * dt * fraction;
            b.spin_radps.y() -= a.x() / (k * r) * dt * fraction;
        }
        if (fraction < 1.0 || slip_speed <= kRollingSlip_mps) {
            b.rolling = true;
            match_rolling_spin(b, r);
            if (b.vel_mps.norm() > 1e-3) events_.push_back({BallEventKind::StartedRolling, t_s});
        }
    } else {
        const double speed = b.vel_mps.norm();
        const double decel = rolling_decel(b.pos_m) + physics_.drag_per_m * speed * speed;
        if (speed <= decel * dt) {
            b.vel_mps.setZero();
        } else {
            b.vel_mps -= b.vel_mps / speed * decel * dt;
        }
        match_rolling_spin(b, r);
    }
    if (!b.rolling) {
        const double speed = b.vel_mps.norm();
        if (speed > 0.0) b.vel_mps -= b.vel_mps / speed * physics_.drag_per_m * speed * speed * dt;
    }
    b.pos_m += 0.5 * (v0 + b.vel_mps) * dt;
}

void BallWorld::bounce(const Eigen::Vector2d& n, const Eigen::Vector2d& surface_vel, double restitution) {
    const double r = physics_.radius_m;
    const double k = physics_.inertia_factor;
    BallState& b = ball_;
    const Eigen::Vector2d v_rel = b.vel_mps - surface_vel;
    const double vn = v_rel.dot(n);
    if (vn >= 0.0) return;
    // Contact at the ball's equator: horizontal slip there is the tangential relative
    // velocity plus the vertical spin's part.
    const Eigen::Vector2d tangent(-n.y(), n.x());
    const double spin_part = r * b.spin_radps.z() * tangent.dot(Eigen::Vector2d(n.y(), -n.x()));
    const double vt = v_rel.dot(tangent) + spin_part;
    const double jn = -(1.0 + restitution) * vn;
    const double jt =
        std::clamp(-vt / (1.0 + 1.0 / k), -physics_.contact_friction * jn, physics_.contact_friction * jn);
    const Eigen::Vector2d j = jn * n + jt * tangent;
    b.vel_mps += j;
    // An impulse at the equator turns the ball about the vertical only: its forward
    // roll is untouched, so after a bounce it slips and slides.
    const Eigen::Vector3d arm(-r * n.x(), -r * n.y(), 0.0);
    b.spin_radps += arm.cross(Eigen::Vector3d(j.x(), j.y(), 0.0)) / (k * r * r);
    b.rolling = false;
}

void BallWorld::collide(double t_s) {
    const double r = physics_.radius_m;
    BallState& b = ball_;
    const auto wall = [&](double coord, double limit, const Eigen::Vector2d& inward) {
        if (std::abs(coord) <= limit - r || b.vel_mps.dot(inward) >= 0.0) return;
        bounce(inward, Eigen::Vector2d::Zero(), physics_.wall_restitution);
        events_.push_back({BallEventKind::WallBounce, t_s});
    };
    wall(b.pos_m.x(), physics_.wall_x_m, Eigen::Vector2d(b.pos_m.x() > 0 ? -1.0 : 1.0, 0.0));
    wall(b.pos_m.y(), physics_.wall_y_m, Eigen::Vector2d(0.0, b.pos_m.y() > 0 ? -1.0 : 1.0));
    for (const WorldRobot& robot : robots_) {
        const Eigen::Vector3d pose = robot.pose(t_s);
        const Eigen::Vector2d centre = pose.head<2>();
        const Eigen::Vector2d d = b.pos_m - centre;
        const double dist = d.norm();
        if (dist >= r + robot.radius_m || dist < 1e-9) continue;
        const Eigen::Vector2d n = d / dist;
        const Eigen::Vector2d robot_vel = (robot.pose(t_s + 1e-4).head<2>() - robot.pose(t_s - 1e-4).head<2>()) / 2e-4;
        if ((b.vel_mps - robot_vel).dot(n) >= 0.0) continue;
        bounce(n, robot_vel, physics_.robot_restitution);
        b.pos_m = centre + n * (r + robot.radius_m);
        events_.push_back({BallEventKind::RobotBounce, t_s});
    }
}

bool BallWorld::occluded(const Eigen::Vector2d& ball, const WorldCamera& cam, double t_s) const {
    const double r = physics_.radius_m;
    for (const WorldRobot& robot : robots_) {
        const Eigen::Vector2d c = robot.pose(t_s).head<2>();
        // The line of sight from the ball's centre up to the robot's top, on the floor.
        const Eigen::Vector2d a = ball;
        const Eigen::Vector2d e =
            ball + (cam.position_m.head<2>() - ball) * (robot.height_m - r) / (cam.position_m.z() - r);
        const Eigen::Vector2d ab = e - a;
        const double s = ab.squaredNorm() > 0.0 ? std::clamp((c - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        if ((a + s * ab - c).norm() < robot.radius_m) return true;
    }
    return false;
}

BallState BallWorld::truth_at(double t_s) const {
    if (trace_.empty()) return ball_;
    const double x = std::max(0.0, t_s / kStep_s);
    const auto i = std::min(static_cast<std::size_t>(x), trace_.size() - 1);
    if (i + 1 >= trace_.size()) return trace_.back();
    const double f = x - static_cast<double>(i);
    BallState s = trace_[i];
    s.pos_m += f * (trace_[i + 1].pos_m - trace_[i].pos_m);
    s.vel_mps += f * (trace_[i + 1].vel_mps - trace_[i].vel_mps);
    return s;
}

std::vector<Measurement> BallWorld::run(double t_end_s, const std::vector<WorldCamera>& cameras,
                                        const WorldSensor& sensor) {
    events_.clear();
    trace_.clear();
    const auto steps = static_cast<std::size_t>(std::ceil(t_end_s / kStep_s)) + 1;
    trace_.reserve(steps);
    std::size_t next_kick = 0;
    std::size_t next_teleport = 0;
    std::sort(kicks_.begin(), kicks_.end(), [](const Kick& a, const Kick& b) { return a.t_s < b.t_s; });
    for (std::size_t i = 0; i < steps; ++i) {
        const double t = static_cast<double>(i) * kStep_s;
        trace_.push_back(ball_);
        if (next_teleport < teleports_.size() && teleports_[next_teleport].t_s <= t) {
            ball_ = BallState{teleports_[next_teleport++].pos_m, {0.0, 0.0}, {0.0, 0.0, 0.0}, true};
            events_.push_back({BallEventKind::Placed, t});
        }
        if (next_kick < kicks_.size() && kicks_[next_kick].t_s <= t) {
            const Kick& k = kicks_[next_kick++];
            ball_.vel_mps = k.velocity_mps;
            ball_.spin_radps.setZero();
            match_rolling_spin(ball_, physics_.radius_m);
            ball_.spin_radps *= k.spin_fraction;
            ball_.rolling = false;
            events_.push_back({BallEventKind::Kick, t});
        }
        step(t, kStep_s);
        collide(t + kStep_s);
    }

    std::mt19937_64 rng(sensor.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::vector<Measurement> out;
    const double period = 1.0 / sensor.rate_hz;
    for (const WorldCamera& cam : cameras) {
        for (std::uint32_t k = 0;; ++k) {
            const double nominal = cam.phase_s + period * k;
            const double t_true = std::max(0.0, nominal + normal(rng) * sensor.exposure_jitter_s);
            if (t_true >= t_end_s) break;
            const bool missed = uniform(rng) < sensor.miss_probability;
            const double latency = sensor.latency_min_s + uniform(rng) * (sensor.latency_max_s - sensor.latency_min_s);
            const Eigen::Vector2d noise(normal(rng), normal(rng));
            const BallState b = truth_at(t_true);
            const auto inside = [&](const Eigen::Vector2d& p) {
                return (p.array() >= cam.min_m.array()).all() && (p.array() <= cam.max_m.array()).all();
            };
            Measurement m;
            m.truth.ball_m = b.pos_m;
            m.truth.ball_vel_mps = b.vel_mps;
            vision::DetectionFrame& f = m.frame;
            f.camera_id = cam.id;
            f.frame_number = k;
            f.t_capture_s = t_true + cam.clock_offset_s + normal(rng) * sensor.stamp_jitter_s;
            f.t_sent_s = f.t_capture_s + latency;
            if (inside(b.pos_m) && !missed && !occluded(b.pos_m, cam, t_true)) {
                f.balls.push_back({b.pos_m + noise * sensor.sigma_m, 0.9});
            }
            for (const WorldRobot& robot : robots_) {
                const Eigen::Vector3d pose = robot.pose(t_true);
                if (!inside(pose.head<2>())) continue;
                vision::RobotObservation o;
                o.team = robot.team;
                o.id = robot.id;
                o.pos_m = pose.head<2>() + Eigen::Vector2d(normal(rng), normal(rng)) * sensor.sigma_m;
                o.theta_rad = std::remainder(pose.z() + normal(rng) * 0.01, 2.0 * std::numbers::pi);
                o.has_theta = true;
                o.confidence = 0.9;
                f.robots.push_back(o);
                m.truth.robots.push_back({robot.team, robot.id, pose.head<2>(), pose.z()});
            }
            out.push_back(std::move(m));
        }
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const Measurement& a, const Measurement& b) { return a.frame.t_sent_s < b.frame.t_sent_s; });
    return out;
}

}  // namespace rd::testkit
