#include "rd/tracker/ball_flight.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace rd::tracker {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// The camera's height above the plane a ground ball's centre is in.
double plane_height(const Eigen::Vector3d& camera_m, double r) { return std::max(0.1, camera_m.z() - r); }

}  // namespace

Eigen::Vector3d Hop::pos_at(double t_s) const {
    const double t = t_s - t0_s;
    return pos_m + vel_mps * t - Eigen::Vector3d(0.0, 0.0, 0.5 * kGravity_mps2 * t * t);
}

Eigen::Vector3d Hop::vel_at(double t_s) const {
    return vel_mps - Eigen::Vector3d(0.0, 0.0, kGravity_mps2 * (t_s - t0_s));
}

double Hop::landing_s() const {
    const double vz = vel_mps.z();
    const double h = std::max(0.0, pos_m.z());
    return t0_s + (vz + std::sqrt(vz * vz + 2.0 * kGravity_mps2 * h)) / kGravity_mps2;
}

Hop Hop::bounced(const HopDamping& d, bool first) const {
    const double t = landing_s();
    Hop next;
    next.t0_s = t;
    next.pos_m << pos_at(t).head<2>(), 0.0;
    const Eigen::Vector3d v = vel_at(t);
    const double keep = first ? d.xy_first : d.xy_other;
    next.vel_mps << v.head<2>() * keep, -d.z * v.z();
    return next;
}

Eigen::Vector2d seen_from(const Hop& hop, double t_s, const Eigen::Vector3d& camera_m, double ball_radius_m) {
    const Eigen::Vector3d p = hop.pos_at(t_s);
    const double hc = plane_height(camera_m, ball_radius_m);
    const double h = std::clamp(p.z(), 0.0, 0.9 * hc);
    return camera_m.head<2>() + (p.head<2>() - camera_m.head<2>()) * hc / (hc - h);
}

std::optional<HopFit> fit_hop(std::span<const SeenBall> seen, double t0_s, double ball_radius_m, double sigma_m,
                              const Hop* prior, const Vec6* prior_sigmas) {
    if (seen.size() < 4 && prior == nullptr) return std::nullopt;
    Mat6 n = Mat6::Zero();
    Vec6 b = Vec6::Zero();
    const double w = 1.0 / (sigma_m * sigma_m);
    // Rows: [x0 y0 h0 vx vy vz] . row = seen + a * g t^2 / 2, a = (seen - c) / H.
    const auto rows = [&](const SeenBall& s, auto&& each) {
        const double t = s.t_s - t0_s;
        const Eigen::Vector2d a = (s.seen_m - s.camera_m.head<2>()) / plane_height(s.camera_m, ball_radius_m);
        for (int axis = 0; axis < 2; ++axis) {
            Vec6 r = Vec6::Zero();
            r(axis) = 1.0;
            r(2) = a(axis);
            r(3 + axis) = t;
            r(5) = a(axis) * t;
            each(r, s.seen_m(axis) + a(axis) * 0.5 * kGravity_mps2 * t * t);
        }
    };
    for (const SeenBall& s : seen) {
        rows(s, [&](const Vec6& r, double y) {
            n += w * r * r.transpose();
            b += w * r * y;
        });
    }
    Vec6 x0 = Vec6::Zero();
    if (prior != nullptr && prior_sigmas != nullptr) {
        const Hop at = [&] {
            Hop h;
            h.t0_s = t0_s;
            h.pos_m = prior->pos_at(t0_s);
            h.vel_mps = prior->vel_at(t0_s);
            return h;
        }();
        x0 << at.pos_m, at.vel_mps;
        const Vec6 info = prior_sigmas->cwiseAbs2().cwiseInverse();
        n += info.asDiagonal();
        b += info.cwiseProduct(x0);
    }
    const Eigen::LDLT<Mat6> ldlt(n);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return std::nullopt;
    const Vec6 x = ldlt.solve(b);
    if (!x.allFinite()) return std::nullopt;
    HopFit fit;
    fit.hop.t0_s = t0_s;
    fit.hop.pos_m = x.head<3>();
    fit.hop.vel_mps = x.tail<3>();
    for (const SeenBall& s : seen) {
        rows(s, [&](const Vec6& r, double y) { fit.chi2 += w * std::pow(r.dot(x) - y, 2); });
    }
    fit.dof = static_cast<int>(2 * seen.size()) - (prior != nullptr ? 0 : 6);
    return fit;
}

std::optional<GroundFit> fit_ground(std::span<const SeenBall> seen, double decel_mps2, double sigma_m) {
    if (seen.size() < 3) return std::nullopt;
    const double t0 = seen.front().t_s;
    const Eigen::Vector2d along = seen.back().seen_m - seen.front().seen_m;
    const Eigen::Vector2d u = along.norm() > 0.0 ? (along / along.norm()).eval() : Eigen::Vector2d::Zero().eval();
    // Per axis: z + decel u t^2 / 2 = x0 + v t.
    GroundFit out;
    out.t_s = seen.back().t_s;
    out.dof = 2 * static_cast<int>(seen.size()) - 4;
    const double tl = out.t_s - t0;
    for (int axis = 0; axis < 2; ++axis) {
        Eigen::Matrix2d n = Eigen::Matrix2d::Zero();
        Eigen::Vector2d b = Eigen::Vector2d::Zero();
        for (const SeenBall& s : seen) {
            const double t = s.t_s - t0;
            const Eigen::Vector2d r(1.0, t);
            n += r * r.transpose();
            b += r * (s.seen_m(axis) + 0.5 * decel_mps2 * u(axis) * t * t);
        }
        if (std::abs(n.determinant()) < 1e-12) return std::nullopt;  // all at one instant
        const Eigen::Vector2d x = n.inverse() * b;
        for (const SeenBall& s : seen) {
            const double t = s.t_s - t0;
            out.chi2 += std::pow(x(0) + x(1) * t - s.seen_m(axis) - 0.5 * decel_mps2 * u(axis) * t * t, 2);
        }
        out.pos_m(axis) = x(0) + x(1) * tl - 0.5 * decel_mps2 * u(axis) * tl * tl;
        out.vel_mps(axis) = x(1) - decel_mps2 * u(axis) * tl;
    }
    out.chi2 /= sigma_m * sigma_m;
    return out;
}

}  // namespace rd::tracker
