#include "rd/tracker/ball_motion.hpp"

#include <algorithm>
#include <cmath>

namespace rd::tracker {

namespace {

constexpr double kMaxStep_s = 0.002;
constexpr double kRollingSlip_mps = 0.01;  // slip below this is rolling

// Spin-up per unit of friction deceleration: 1/k for I = k m r^2, and k = 1/k_switch - 1.
double spin_gain(const BallParams& p) {
    const double k_switch = std::clamp(p.k_switch, 0.05, 0.99);
    return k_switch / (1.0 - k_switch);
}

void slide(BallKinematics& b, double h, const BallParams& p, MotionReport* report) {
    const Eigen::Vector2d u = b.vel_mps - b.spin_vel_mps;
    const double slip = u.norm();
    const double c = spin_gain(p);
    const double a = std::max(0.0, p.slide_decel_mps2);
    const double t_switch = a > 0.0 ? slip / (a * (1.0 + c)) : h;
    const double s = std::min(h, t_switch);
    const Eigen::Vector2d dir = slip > 0.0 ? (u / slip).eval() : Eigen::Vector2d::Zero().eval();
    const Eigen::Vector2d v0 = b.vel_mps;
    b.vel_mps -= a * s * dir;
    b.spin_vel_mps += a * c * s * dir;
    b.pos_m += 0.5 * (v0 + b.vel_mps) * s;
    if (s < h) {
        b.spin_vel_mps = b.vel_mps;
        if (report != nullptr) report->started_rolling = true;
        const BallMotion m = roll_ball(b.pos_m, b.vel_mps, h - s, p.roll_decel_mps2);
        b.pos_m = m.pos_m;
        b.vel_mps = m.vel_mps;
        b.spin_vel_mps = b.vel_mps;
    }
}

// Reflects the velocity's part against the normal n (pointing back into the free
// space), relative to a surface moving at surface_vel.
void reflect(BallKinematics& b, const Eigen::Vector2d& n, const Eigen::Vector2d& surface_vel, double e) {
    const double vn = (b.vel_mps - surface_vel).dot(n);
    if (vn >= 0.0) return;
    b.vel_mps -= (1.0 + e) * vn * n;
}

bool walls_bounce(BallKinematics& b, const Walls& w, const BallParams& p, MotionReport& report) {
    if (w.x_m <= 0.0) return false;
    bool bounced = false;
    const double r = p.radius_m;
    const auto wall = [&](int axis, double limit) {
        const double coord = b.pos_m(axis);
        if (std::abs(coord) <= limit - r) return;
        const double side = coord > 0.0 ? 1.0 : -1.0;
        if (b.vel_mps(axis) * side <= 0.0) return;
        const double over = std::abs(coord) - (limit - r);
        b.pos_m(axis) = side * (limit - r - p.wall_restitution * over);
        report.bounce_normal = Eigen::Vector2d::Zero();
        report.bounce_normal(axis) = -side;
        report.bounce_in_mps = std::abs(b.vel_mps(axis));
        b.vel_mps(axis) = -p.wall_restitution * b.vel_mps(axis);
        bounced = true;
    };
    const bool in_goal = std::abs(b.pos_m.y()) < w.goal_half_width_m && std::abs(b.pos_m.x()) > w.goal_line_x_m;
    wall(0, in_goal && w.goal_back_x_m > 0.0 ? w.goal_back_x_m : w.x_m);
    wall(1, w.y_m);
    return bounced;
}

bool robots_bounce(BallKinematics& b, double t_s, std::span<const Obstacle> obstacles, const BallParams& p,
                   MotionReport& report) {
    bool bounced = false;
    for (const Obstacle& o : obstacles) {
        const Eigen::Vector2d at = o.pos_m + o.vel_mps * (t_s - o.t_s);
        if ((b.pos_m - at).norm() < 1e-9) continue;
        const OutlineGap contact = outline_gap(o, at, b.pos_m);
        if (contact.gap_m >= p.radius_m) continue;
        const Eigen::Vector2d n = contact.normal;
        const double in = -(b.vel_mps - o.vel_mps).dot(n);
        if (in <= 0.0) continue;
        reflect(b, n, o.vel_mps, p.robot_restitution);
        b.pos_m += n * (p.radius_m - contact.gap_m);
        report.bounce_normal = n;
        report.bounce_in_mps = in;
        bounced = true;
    }
    return bounced;
}

}  // namespace

OutlineGap outline_gap(const Obstacle& robot, const Eigen::Vector2d& robot_at, const Eigen::Vector2d& point_m) {
    const Eigen::Vector2d d = point_m - robot_at;
    const double dist = d.norm();
    const OutlineGap round{dist - robot.radius_m, dist > 0.0 ? (d / dist).eval() : Eigen::Vector2d::UnitX().eval()};
    if (!robot.heading_rad || !robot.front_m || *robot.front_m >= robot.radius_m) return round;
    const double front = std::max(0.0, *robot.front_m);
    const Eigen::Vector2d facing(std::cos(*robot.heading_rad), std::sin(*robot.heading_rad));
    const OutlineGap flat{d.dot(facing) - front, facing};
    // Inside both the circle and the front's half-plane: out the shallower way.
    if (round.gap_m <= 0.0 && flat.gap_m <= 0.0) return round.gap_m > flat.gap_m ? round : flat;
    const Eigen::Vector2d side(-facing.y(), facing.x());
    const double across = d.dot(side);
    const double half_chord = std::sqrt(robot.radius_m * robot.radius_m - front * front);
    if (flat.gap_m > 0.0 && std::abs(across) <= half_chord) return flat;
    // Nearest the arc, unless that point of the circle is cut away: then the front's corner.
    if (round.normal.dot(facing) * robot.radius_m <= front) return round;
    const Eigen::Vector2d corner = facing * front + side * std::copysign(half_chord, across);
    const Eigen::Vector2d off = d - corner;
    return {off.norm(), off.normalized()};
}

bool BallKinematics::sliding() const { return (vel_mps - spin_vel_mps).norm() > kRollingSlip_mps; }

BallMotion roll_ball(const Eigen::Vector2d& pos_m, const Eigen::Vector2d& vel_mps, double dt_s, double decel_mps2) {
    const double speed = vel_mps.norm();
    if (speed <= 0.0 || dt_s <= 0.0) return {pos_m, dt_s > 0.0 ? Eigen::Vector2d::Zero().eval() : vel_mps};
    const Eigen::Vector2d dir = vel_mps / speed;
    const double t_move = decel_mps2 > 0.0 ? std::min(dt_s, speed / decel_mps2) : dt_s;
    const double travelled = speed * t_move - 0.5 * decel_mps2 * t_move * t_move;
    const double speed_after = std::max(0.0, speed - decel_mps2 * dt_s);
    return {pos_m + dir * travelled, dir * speed_after};
}

BallKinematics propagate(const BallKinematics& start, double t0_s, double dt_s, const BallParams& params,
                         const Walls& walls, std::span<const Obstacle> obstacles, MotionReport* report) {
    BallKinematics b = start;
    if (!(dt_s > 0.0)) return b;
    // Bounded: dt is capped by the callers (track timeouts), and each step is 2 ms.
    const int steps = std::max(1, static_cast<int>(std::ceil(std::min(dt_s, 10.0) / kMaxStep_s)));
    const double h = std::min(dt_s, 10.0) / steps;
    for (int i = 0; i < steps; ++i) {
        if (b.sliding()) {
            slide(b, h, params, report);
        } else {
            const BallMotion m = roll_ball(b.pos_m, b.vel_mps, h, params.roll_decel_mps2);
            b.pos_m = m.pos_m;
            b.vel_mps = m.vel_mps;
            b.spin_vel_mps = b.vel_mps;
        }
        // The spin is left as it was: after a bounce the ball slides.
        MotionReport bounce;
        const bool off_wall = walls_bounce(b, walls, params, bounce);
        const bool off_robot = robots_bounce(b, t0_s + (i + 1) * h, obstacles, params, bounce);
        if ((off_wall || off_robot) && report != nullptr) {
            report->bounced = true;
            report->bounce_normal = bounce.bounce_normal;
            report->bounce_in_mps = bounce.bounce_in_mps;
        }
    }
    return b;
}

}  // namespace rd::tracker
