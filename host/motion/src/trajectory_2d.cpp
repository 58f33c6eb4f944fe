#include "rd/motion/trajectory_2d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace rd::motion {
namespace {

constexpr double kSyncTolerance_s = 1e-6;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr int kMaxIterations = 40;
// A bracket this narrow whose ends' log time gaps are both this far from zero holds a jump,
// not a root: for a root the gap's slope in w would have to pass 100.
constexpr double kJumpWidth = 1e-5;
constexpr double kJumpGap = 1e-3;
constexpr double kMaxLogTan = 40;     // tan(alpha) = e^40: one axis has all the limits
constexpr double kGuessSlope = 0.75;  // d(log time ratio)/dw: 0.5 ramps only, 1 cruising
constexpr double kOvershoot = 1.05;   // secant steps go this much past their root, to bracket it

bool at_rest_on_target(double d, double v0, double v1) { return d == 0 && v0 == 0 && v1 == 0; }

struct Share {
    double first, second;  // cos alpha, sin alpha
};

// The split of the limits is searched in w = log(tan alpha): an axis' time grows like
// 1/share (cruising) or 1/sqrt(share) (ramps only), so the log of the two times' ratio is
// close to linear in w, and a secant step lands near the equal-time split at once.
Share share_of(double w) {
    w = std::clamp(w, -kMaxLogTan, kMaxLogTan);
    if (w > 0) {
        const double u = std::exp(-w), sn = 1 / std::sqrt(1 + u * u);
        return {u * sn, sn};
    }
    const double t = std::exp(w), c = 1 / std::sqrt(1 + t * t);
    return {c, t * c};
}

// w of the split whose sine (second axis' share) is s, in [0, 1].
double log_tan_of_sine(double s) {
    if (s <= 0) return -kMaxLogTan;
    if (s >= 1) return kMaxLogTan;
    return std::clamp(std::log(s) - 0.5 * std::log1p(-s * s), -kMaxLogTan, kMaxLogTan);
}

}  // namespace

// The frame, the split and the two axes' times of the best split.
struct Trajectory2D::Split {
    Eigen::Vector2d along{1, 0};
    Eigen::Vector2d d{0, 0}, v0{0, 0}, v1{0, 0};  // in the frame
    Share share{std::numbers::sqrt2 / 2, std::numbers::sqrt2 / 2};
    double w = 0;                  // log(tan alpha)
    double first = 0, second = 0;  // times
    bool first_at_rest = false, second_at_rest = false;
    bool syncable = true;  // the faster axis can take the slower one's time
    [[nodiscard]] double gap() const { return first - second; }
    [[nodiscard]] double log_gap() const { return std::log((first + 1e-3) / (second + 1e-3)); }
    [[nodiscard]] double slower() const { return std::max(first, second); }
};

Trajectory2D::Split Trajectory2D::search(const State2D& from, const Eigen::Vector2d& to_pos,
                                         const Eigen::Vector2d& to_vel, const Limits& limits, double frame_angle,
                                         SplitHint* hint) {
    const double v_max = std::max(limits.v_max_mps, 1e-9);
    Eigen::Vector2d v1w = to_vel;
    if (v1w.norm() > v_max) v1w *= v_max / v1w.norm();
    // The start and end velocities must fit each axis' share of v_max, or |v| would pass
    // v_max while one axis brakes to its share and the other speeds up. When they do not fit
    // this frame they fit the one along the bisector of their directions.
    const bool start_fits = from.vel.norm() <= v_max;
    const auto box = [&](const Eigen::Vector2d& e) {
        const Eigen::Vector2d n(-e.y(), e.x());
        const double bx = std::max(std::abs(v1w.dot(e)), start_fits ? std::abs(from.vel.dot(e)) : 0.0);
        const double by = std::max(std::abs(v1w.dot(n)), start_fits ? std::abs(from.vel.dot(n)) : 0.0);
        return Eigen::Vector2d(bx, by);
    };
    Split s;
    s.along = frame_angle == 0 ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(std::cos(frame_angle), std::sin(frame_angle));
    if (box(s.along).norm() > v_max && from.vel.norm() > 0 && v1w.norm() > 0) {
        const Eigen::Vector2d bisector = from.vel.normalized() + v1w.normalized();
        s.along = bisector.norm() > 1e-9 ? Eigen::Vector2d(bisector.normalized())
                                         : Eigen::Vector2d(Eigen::Vector2d(-from.vel.y(), from.vel.x()).normalized());
    }
    const Eigen::Vector2d left(-s.along.y(), s.along.x());
    const auto local = [&](const Eigen::Vector2d& w) { return Eigen::Vector2d(w.dot(s.along), w.dot(left)); };
    s.d = local(to_pos - from.pos);
    s.v0 = local(from.vel);
    s.v1 = local(v1w);
    s.first_at_rest = at_rest_on_target(s.d.x(), s.v0.x(), s.v1.x());
    s.second_at_rest = at_rest_on_target(s.d.y(), s.v0.y(), s.v1.y());

    // The second axis' share (the sine) must be at least need.y / v_max, the first's (the
    // cosine) at least need.x / v_max.
    const Eigen::Vector2d need = box(s.along) / v_max;
    double lo = log_tan_of_sine(need.y());
    double hi = -log_tan_of_sine(need.x());  // tan(alpha) = 1 / tan(pi/2 - alpha)
    if (lo > hi) lo = hi = 0.5 * (lo + hi);
    const auto times = [&](double w, Split& out) {
        out.w = w;
        out.share = share_of(w);
        const auto [c, sn] = out.share;
        out.first = Profile1D::min_time(0, s.v0.x(), s.d.x(), s.v1.x(), limits.v_max_mps * c, limits.accel_mps2 * c,
                                        limits.decel_mps2 * c);
        out.second = Profile1D::min_time(0, s.v0.y(), s.d.y(), s.v1.y(), limits.v_max_mps * sn, limits.accel_mps2 * sn,
                                         limits.decel_mps2 * sn);
    };
    if (s.second_at_rest || s.first_at_rest) {  // one axis has nothing to do: the other takes all
        s.share = s.first_at_rest ? Share{0, 1} : Share{1, 0};
        s.w = s.first_at_rest ? kMaxLogTan : -kMaxLogTan;
        const auto [c, sn] = s.share;
        s.first = s.first_at_rest ? 0
                                  : Profile1D::min_time(0, s.v0.x(), s.d.x(), s.v1.x(), limits.v_max_mps * c,
                                                        limits.accel_mps2 * c, limits.decel_mps2 * c);
        s.second = s.second_at_rest ? 0
                                    : Profile1D::min_time(0, s.v0.y(), s.d.y(), s.v1.y(), limits.v_max_mps * sn,
                                                          limits.accel_mps2 * sn, limits.decel_mps2 * sn);
        return s;
    }
    // Rest to rest, equal times need tan(alpha) = |d_y| / |d_x| (triangles and trapezoids
    // alike): the first guess, unless the caller knows a better one (a nearby problem's).
    const bool hinted = hint != nullptr && std::isfinite(hint->w) && std::isfinite(hint->slope) && hint->slope > 0;
    const double guess = std::clamp(
        hinted ? hint->w
               : std::log(std::max(std::abs(s.d.y()), 1e-300)) - std::log(std::max(std::abs(s.d.x()), 1e-300)),
        lo, hi);
    double slope = hinted ? hint->slope : kGuessSlope;  // of the log gap in w, the latest secant's
    times(guess, s);
    if (lo < hi && std::abs(s.gap()) > kSyncTolerance_s) {
        // The first axis gets slower as w grows, the second faster. Secant steps (slope
        // guessed between the ramp and the cruise cases) until the gap changes sign, then
        // Illinois regula falsi in the bracket. A 1-D time can jump (a tighter limit that
        // forces an overshoot), so the gap may change sign without passing zero: keep the
        // split whose slower axis is fastest, and let the caller stretch the other axis.
        Split m = s;
        double w_a = guess, g_a = s.log_gap();
        double w_b = std::clamp(guess - kOvershoot * g_a / slope, lo, hi), g_b = 0;
        int i = 0;
        for (; i < kMaxIterations; ++i) {  // find a bracket
            times(w_b, m);
            if (m.slower() < s.slower()) s = m;
            g_b = m.log_gap();
            if (g_b != g_a) slope = (g_b - g_a) / (w_b - w_a);
            if (std::abs(m.gap()) <= kSyncTolerance_s || (g_a < 0) != (g_b < 0) || w_b == lo || w_b == hi) break;
            // Same sign: on along the secant a little past its root, or double the step when
            // the secant points back.
            const double step = w_b - w_a;
            double next = slope > 0 ? w_b - kOvershoot * g_b / slope : w_b + 2 * step;
            if (!((next - w_b) * step > 0)) next = w_b + 2 * step;
            w_a = w_b, g_a = g_b;
            w_b = std::clamp(next, lo, hi);
        }
        if (std::abs(s.gap()) > kSyncTolerance_s && (g_a < 0) != (g_b < 0)) {
            double alo = w_a, glo = g_a, ahi = w_b, ghi = g_b;
            if (alo > ahi) std::swap(alo, ahi), std::swap(glo, ghi);
            double true_lo = glo, true_hi = ghi;  // glo / ghi are halved by the Illinois steps
            int side = 0;
            for (; i < kMaxIterations && glo < 0 && ghi > 0 && ahi - alo > 1e-12; ++i) {
                // A jump (the gap changes sign without passing zero): the best split is at
                // the jump, and closing in on it further gains next to nothing.
                if (ahi - alo < kJumpWidth && std::min(-true_lo, true_hi) > kJumpGap) break;
                double w = (alo * ghi - ahi * glo) / (ghi - glo);
                if (!(w > alo && w < ahi) || i % 8 == 7) w = 0.5 * (alo + ahi);
                times(w, m);
                if (m.slower() < s.slower()) s = m;
                if (std::abs(m.gap()) <= kSyncTolerance_s) break;
                const double g = m.log_gap();
                slope = (ghi - glo > 0 && ahi > alo) ? (true_hi - true_lo) / (ahi - alo) : slope;
                if (g < 0) {
                    alo = w, glo = g, true_lo = g;
                    if (side == -1) ghi *= 0.5;
                    side = -1;
                } else {
                    ahi = w, ghi = g, true_hi = g;
                    if (side == 1) glo *= 0.5;
                    side = 1;
                }
            }
        }
    }
    if (hint != nullptr) *hint = {s.w, slope};
    // The faster axis is stretched to the slower one's time; say whether it can be.
    if (std::abs(s.gap()) > kSyncTolerance_s) {
        const bool first_faster = s.gap() < 0;
        const int k = first_faster ? 0 : 1;
        const double share = first_faster ? s.share.first : s.share.second;
        s.syncable = Profile1D::can_take(s.v0[k], s.d[k], s.v1[k], limits.v_max_mps * share, limits.accel_mps2 * share,
                                         limits.decel_mps2 * share, s.slower());
    }
    return s;
}

double Trajectory2D::min_duration(const State2D& from, const Eigen::Vector2d& to_pos, const Eigen::Vector2d& to_vel,
                                  const Limits& limits, double frame_angle) {
    const Split s = search(from, to_pos, to_vel, limits, frame_angle);
    return s.syncable ? s.slower() : std::numeric_limits<double>::infinity();
}

Trajectory2D::Reach Trajectory2D::reach(const State2D& from, const Eigen::Vector2d& to_pos,
                                        const Eigen::Vector2d& to_vel, const Limits& limits, double frame_angle,
                                        double duration, SplitHint* split_hint) {
    const Split s = search(from, to_pos, to_vel, limits, frame_angle, split_hint);
    Reach out;
    out.min_duration = s.syncable ? s.slower() : std::numeric_limits<double>::infinity();
    if (out.min_duration > duration + kSyncTolerance_s) return out;
    if (out.min_duration >= duration - kSyncTolerance_s) {
        out.exact = true;
        return out;
    }
    const auto axis = [&](int k, double share) {
        return Profile1D::can_take(s.v0[k], s.d[k], s.v1[k], limits.v_max_mps * share, limits.accel_mps2 * share,
                                   limits.decel_mps2 * share, duration);
    };
    out.exact = axis(0, s.share.first) && axis(1, s.share.second);
    return out;
}

Trajectory2D Trajectory2D::plan(const State2D& from, const Eigen::Vector2d& to_pos, const Eigen::Vector2d& to_vel,
                                const Limits& limits) {
    return plan_in_frame(from, to_pos, to_vel, limits, 0.0);
}

Trajectory2D Trajectory2D::plan_in_frame(const State2D& from, const Eigen::Vector2d& to_pos,
                                         const Eigen::Vector2d& to_vel, const Limits& limits, double frame_angle) {
    return from_split(from.pos, search(from, to_pos, to_vel, limits, frame_angle), limits);
}

Trajectory2D Trajectory2D::from_split(const Eigen::Vector2d& origin, const Split& s, const Limits& limits) {
    const double c = s.share.first, sn = s.share.second;
    const auto axis = [&](int k, double share) {
        return Profile1D::plan(0, s.v0[k], s.d[k], s.v1[k], limits.v_max_mps * share, limits.accel_mps2 * share,
                               limits.decel_mps2 * share);
    };
    Profile1D first = axis(0, c), second = axis(1, sn);
    // When no split lets the slower axis catch up, the faster one takes the slower's time.
    if (std::abs(s.gap()) > kSyncTolerance_s && !s.first_at_rest && !s.second_at_rest) {
        const bool first_faster = s.gap() < 0;
        const int k = first_faster ? 0 : 1;
        const double share = first_faster ? c : sn;
        Profile1D stretched;
        if (Profile1D::plan_with_duration(0, s.v0[k], s.d[k], s.v1[k], limits.v_max_mps * share,
                                          limits.accel_mps2 * share, limits.decel_mps2 * share, s.slower(),
                                          stretched)) {
            (first_faster ? first : second) = stretched;
        }
    }
    Trajectory2D t = from_axes(origin, s.along, first, second);
    t.share_ = {c, sn};
    t.synchronized_ = t.synchronized_ || s.first_at_rest || s.second_at_rest;
    return t;
}

bool Trajectory2D::plan_with_duration(const State2D& from, const Eigen::Vector2d& to_pos, const Eigen::Vector2d& to_vel,
                                      const Limits& limits, double frame_angle, double duration, Trajectory2D& out) {
    const Split s = search(from, to_pos, to_vel, limits, frame_angle);
    if (!s.syncable || s.slower() > duration + kSyncTolerance_s) return false;
    if (s.slower() >= duration - kSyncTolerance_s) {
        out = from_split(from.pos, s, limits);
        return out.synchronized_;
    }
    const auto axis = [&](int k, double share, Profile1D& profile) {
        return Profile1D::plan_with_duration(0, s.v0[k], s.d[k], s.v1[k], limits.v_max_mps * share,
                                             limits.accel_mps2 * share, limits.decel_mps2 * share, duration, profile);
    };
    Profile1D first, second;
    if (!axis(0, s.share.first, first) || !axis(1, s.share.second, second)) return false;
    out = from_axes(from.pos, s.along, first, second);
    out.share_ = {s.share.first, s.share.second};
    return out.synchronized_;
}

Trajectory2D Trajectory2D::from_axes(const Eigen::Vector2d& origin, const Eigen::Vector2d& along,
                                     const Profile1D& first, const Profile1D& second) {
    Trajectory2D t;
    t.origin_ = origin;
    t.along_ = along;
    t.first_ = first;
    t.second_ = second;
    t.duration_ = std::max(first.duration(), second.duration());
    t.synchronized_ = std::abs(first.duration() - second.duration()) <= kSyncTolerance_s;
    return t;
}

State2D Trajectory2D::at(double t) const {
    const Eigen::Vector2d left(-along_.y(), along_.x());
    const State1D a = first_.at(t), b = second_.at(t);
    return {origin_ + along_ * a.pos + left * b.pos, along_ * a.vel + left * b.vel};
}

State2D Trajectory2D::at(double t, Cursor& cursor) const {
    const Eigen::Vector2d left(-along_.y(), along_.x());
    const State1D a = first_.at(t, cursor.first), b = second_.at(t, cursor.second);
    return {origin_ + along_ * a.pos + left * b.pos, along_ * a.vel + left * b.vel};
}

std::array<Eigen::Vector2d, 2> Trajectory2D::extent() const {
    const Eigen::Vector2d left(-along_.y(), along_.x());
    const std::array<double, 2> a = first_.extent(), b = second_.extent();
    std::array<Eigen::Vector2d, 2> out{Eigen::Vector2d::Constant(kInfinity), Eigen::Vector2d::Constant(-kInfinity)};
    for (const double x : a) {
        for (const double y : b) {
            const Eigen::Vector2d corner = origin_ + along_ * x + left * y;
            out[0] = out[0].cwiseMin(corner);
            out[1] = out[1].cwiseMax(corner);
        }
    }
    return out;
}

Eigen::Vector2d Trajectory2D::accel_at(double t) const {
    const Eigen::Vector2d left(-along_.y(), along_.x());
    return along_ * first_.accel_at(t) + left * second_.accel_at(t);
}

}  // namespace rd::motion

namespace rd::motion {

std::vector<std::array<double, 5>> sample_every(const Trajectory2D& trajectory, double T, double period_s) {
    std::vector<std::array<double, 5>> out;
    Trajectory2D::Cursor cursor;
    const auto push = [&](double t) {
        const State2D s = trajectory.at(t, cursor);
        out.push_back({t, s.pos.x(), s.pos.y(), s.vel.x(), s.vel.y()});
    };
    const auto steps = static_cast<std::size_t>(std::max(0.0, std::ceil(T / period_s - 1e-9)));
    out.reserve(steps + 1);
    for (std::size_t k = 0; k < steps; ++k) push(static_cast<double>(k) * period_s);
    push(T);
    return out;
}

}  // namespace rd::motion
