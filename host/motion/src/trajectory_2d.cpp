#include "rd/motion/trajectory_2d.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rd::motion {
namespace {

constexpr double kSyncTolerance_s = 1e-6;
constexpr int kMaxIterations = 40;

bool at_rest_on_target(double d, double v0, double v1) { return d == 0 && v0 == 0 && v1 == 0; }

}  // namespace

double Trajectory2D::Split::log_gap() const { return std::log((first + 1e-3) / (second + 1e-3)); }

// search() one split at a time (a state machine), so that two searches can run side by
// side: each step ends in long divisions and square roots that the other's can overlap.
class Trajectory2D::SplitSearch {
   public:
    SplitSearch(const State2D& from, const Eigen::Vector2d& to_pos, const Eigen::Vector2d& to_vel, const Limits& limits,
                double frame_angle)
        : limits_(limits) {
        const double v_max = std::max(limits.v_max_mps, 1e-9);
        Eigen::Vector2d v1w = to_vel;
        if (v1w.norm() > v_max) v1w *= v_max / v1w.norm();
        // The start and end velocities must fit each axis' share of v_max, or |v| would pass
        // v_max while one axis brakes to its share and the other speeds up. When they do not
        // fit this frame they fit the one along the bisector of their directions.
        const bool start_fits = from.vel.norm() <= v_max;
        const auto box = [&](double angle) {
            const Eigen::Vector2d e(std::cos(angle), std::sin(angle)), n(-e.y(), e.x());
            const double bx = std::max(std::abs(v1w.dot(e)), start_fits ? std::abs(from.vel.dot(e)) : 0.0);
            const double by = std::max(std::abs(v1w.dot(n)), start_fits ? std::abs(from.vel.dot(n)) : 0.0);
            return Eigen::Vector2d(bx, by);
        };
        if (box(frame_angle).norm() > v_max && from.vel.norm() > 0 && v1w.norm() > 0) {
            const Eigen::Vector2d bisector = from.vel.normalized() + v1w.normalized();
            frame_angle = bisector.norm() > 1e-9 ? std::atan2(bisector.y(), bisector.x())
                                                 : std::atan2(from.vel.x(), -from.vel.y());
        }
        s_.along = {std::cos(frame_angle), std::sin(frame_angle)};
        const Eigen::Vector2d left(-s_.along.y(), s_.along.x());
        const auto local = [&](const Eigen::Vector2d& w) { return Eigen::Vector2d(w.dot(s_.along), w.dot(left)); };
        s_.d = local(to_pos - from.pos);
        s_.v0 = local(from.vel);
        s_.v1 = local(v1w);
        s_.first_at_rest = at_rest_on_target(s_.d.x(), s_.v0.x(), s_.v1.x());
        s_.second_at_rest = at_rest_on_target(s_.d.y(), s_.v0.y(), s_.v1.y());

        const Eigen::Vector2d need = box(frame_angle);
        lo_ = std::asin(std::min(1.0, need.y() / v_max));
        hi_ = std::acos(std::min(1.0, need.x() / v_max));
        if (lo_ > hi_) lo_ = hi_ = 0.5 * (lo_ + hi_);
        if (s_.second_at_rest) lo_ = hi_ = 0;
        if (s_.first_at_rest) lo_ = hi_ = std::numbers::pi / 2;
        // Rest to rest, equal times need tan(alpha) = |d_y| / |d_x| (triangles and
        // trapezoids alike): the first guess, and the bracket from there.
        guess_ = std::clamp(std::atan2(std::abs(s_.d.y()), std::abs(s_.d.x())), lo_, hi_);
    }

    [[nodiscard]] bool done() const { return phase_ == Phase::Done; }
    [[nodiscard]] const Split& result() const { return s_; }

    // The first axis gets slower as alpha grows, the second faster: regula falsi (Illinois)
    // on the time gap, bisecting when it stalls. A 1-D time can jump (a tighter limit that
    // forces an overshoot), so the gap may change sign without passing zero: keep the split
    // whose slower axis is fastest, and let the caller stretch the other axis to it.
    void step() {
        switch (phase_) {
            case Phase::Guess:
                times(guess_, s_);
                if (lo_ < hi_ && std::abs(s_.gap()) > kSyncTolerance_s) {
                    m_ = s_;
                    alo_ = guess_, glo_ = s_.log_gap(), ahi_ = guess_, ghi_ = s_.log_gap();
                    end_ = s_.gap() < 0 ? hi_ : lo_;
                    phase_ = Phase::End;
                } else {
                    phase_ = Phase::Done;
                }
                return;
            case Phase::End:
                times(end_, m_);
                if (m_.slower() < s_.slower()) s_ = m_;
                (end_ == hi_ ? ahi_ : alo_) = end_;
                (end_ == hi_ ? ghi_ : glo_) = m_.log_gap();
                phase_ = Phase::Bracket;
                stop_unless_bracketed();
                return;
            case Phase::Bracket: {
                double alpha = (alo_ * ghi_ - ahi_ * glo_) / (ghi_ - glo_);
                if (!(alpha > alo_ && alpha < ahi_) || iteration_ % 8 == 7) alpha = 0.5 * (alo_ + ahi_);
                times(alpha, m_);
                if (m_.slower() < s_.slower()) s_ = m_;
                if (std::abs(m_.gap()) <= kSyncTolerance_s) {
                    phase_ = Phase::Done;
                    return;
                }
                const double g = m_.log_gap();
                if (g < 0) {
                    alo_ = alpha, glo_ = g;
                    if (side_ == -1) ghi_ *= 0.5;
                    side_ = -1;
                } else {
                    ahi_ = alpha, ghi_ = g;
                    if (side_ == 1) glo_ *= 0.5;
                    side_ = 1;
                }
                ++iteration_;
                stop_unless_bracketed();
                return;
            }
            case Phase::Done: return;
        }
    }

   private:
    enum class Phase { Guess, End, Bracket, Done };

    void times(double alpha, Split& out) const {
        const double c = std::cos(alpha), sn = std::sin(alpha);
        out.alpha = alpha;
        out.first = Profile1D::min_time(0, s_.v0.x(), s_.d.x(), s_.v1.x(), limits_.v_max_mps * c,
                                        limits_.accel_mps2 * c, limits_.decel_mps2 * c);
        out.second = Profile1D::min_time(0, s_.v0.y(), s_.d.y(), s_.v1.y(), limits_.v_max_mps * sn,
                                         limits_.accel_mps2 * sn, limits_.decel_mps2 * sn);
    }
    void stop_unless_bracketed() {
        if (!(iteration_ < kMaxIterations && glo_ < 0 && ghi_ > 0 && ahi_ - alo_ > 1e-10)) phase_ = Phase::Done;
    }

    const Limits& limits_;
    Split s_, m_;
    double lo_ = 0, hi_ = 0, guess_ = 0, end_ = 0;
    double alo_ = 0, glo_ = 0, ahi_ = 0, ghi_ = 0;
    int side_ = 0, iteration_ = 0;
    Phase phase_ = Phase::Guess;
};

Trajectory2D::Split Trajectory2D::search(const State2D& from, const Eigen::Vector2d& to_pos,
                                         const Eigen::Vector2d& to_vel, const Limits& limits, double frame_angle) {
    SplitSearch search(from, to_pos, to_vel, limits, frame_angle);
    while (!search.done()) search.step();
    return search.result();
}

std::array<Trajectory2D::Split, 2> Trajectory2D::search_both(const State2D& from, const Eigen::Vector2d& to_pos,
                                                             const Eigen::Vector2d& to_vel, const Limits& limits,
                                                             double frame_a, double frame_b) {
    SplitSearch a(from, to_pos, to_vel, limits, frame_a), b(from, to_pos, to_vel, limits, frame_b);
    while (!a.done() || !b.done()) {
        a.step();
        b.step();
    }
    return {a.result(), b.result()};
}

double Trajectory2D::min_duration(const State2D& from, const Eigen::Vector2d& to_pos, const Eigen::Vector2d& to_vel,
                                  const Limits& limits, double frame_angle) {
    return search(from, to_pos, to_vel, limits, frame_angle).slower();
}

Trajectory2D Trajectory2D::plan(const State2D& from, const Eigen::Vector2d& to_pos, const Eigen::Vector2d& to_vel,
                                const Limits& limits) {
    return plan_in_frame(from, to_pos, to_vel, limits, 0.0);
}

Trajectory2D Trajectory2D::plan_in_frame(const State2D& from, const Eigen::Vector2d& to_pos,
                                         const Eigen::Vector2d& to_vel, const Limits& limits, double frame_angle) {
    return plan_split(search(from, to_pos, to_vel, limits, frame_angle), from, limits);
}

Trajectory2D Trajectory2D::plan_split(const Split& s, const State2D& from, const Limits& limits) {
    const double c = std::cos(s.alpha), sn = std::sin(s.alpha);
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
    Trajectory2D t = from_axes(from.pos, s.along, first, second);
    t.alpha_ = s.alpha;
    t.synchronized_ = t.synchronized_ || s.first_at_rest || s.second_at_rest;
    return t;
}

bool Trajectory2D::plan_with_duration(const State2D& from, const Eigen::Vector2d& to_pos, const Eigen::Vector2d& to_vel,
                                      const Limits& limits, double frame_angle, double duration, Trajectory2D& out) {
    return plan_with_duration(from, to_pos, to_vel, limits, search(from, to_pos, to_vel, limits, frame_angle), duration,
                              out);
}

bool Trajectory2D::plan_with_duration(const State2D& from, const Eigen::Vector2d& to_pos, const Eigen::Vector2d& to_vel,
                                      const Limits& limits, const Split& split, double duration, Trajectory2D& out) {
    // The synchronised plan lasts split.slower() (to rounding in its segment sums, relative):
    // when that is clearly too long, no stretch can help, and planning it would be wasted.
    const double slower = split.slower();
    if (std::isfinite(slower) && slower > duration + kSyncTolerance_s + 1e-9 * (1 + slower)) return false;
    const Trajectory2D fastest = plan_split(split, from, limits);
    if (!fastest.synchronized_ || fastest.duration_ > duration + kSyncTolerance_s) return false;
    if (fastest.duration_ >= duration - kSyncTolerance_s) {
        out = fastest;
        return true;
    }
    const Eigen::Vector2d& e = fastest.along_;
    const Eigen::Vector2d n(-e.y(), e.x());
    const Eigen::Vector2d d = to_pos - from.pos;
    Eigen::Vector2d v1 = to_vel;
    if (v1.norm() > limits.v_max_mps) v1 *= limits.v_max_mps / v1.norm();
    const double c = std::cos(fastest.alpha_), s = std::sin(fastest.alpha_);
    Profile1D first, second;
    if (!Profile1D::plan_with_duration(0, from.vel.dot(e), d.dot(e), v1.dot(e), limits.v_max_mps * c,
                                       limits.accel_mps2 * c, limits.decel_mps2 * c, duration, first) ||
        !Profile1D::plan_with_duration(0, from.vel.dot(n), d.dot(n), v1.dot(n), limits.v_max_mps * s,
                                       limits.accel_mps2 * s, limits.decel_mps2 * s, duration, second)) {
        return false;
    }
    out = from_axes(from.pos, e, first, second);
    out.alpha_ = fastest.alpha_;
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

Eigen::Vector2d Trajectory2D::accel_at(double t) const {
    const Eigen::Vector2d left(-along_.y(), along_.x());
    return along_ * first_.accel_at(t) + left * second_.accel_at(t);
}

}  // namespace rd::motion

namespace rd::motion {

std::vector<std::array<double, 5>> sample_every(const Trajectory2D& trajectory, double T, double period_s) {
    std::vector<std::array<double, 5>> out;
    const auto push = [&](double t) {
        const State2D s = trajectory.at(t);
        out.push_back({t, s.pos.x(), s.pos.y(), s.vel.x(), s.vel.y()});
    };
    const auto steps = static_cast<std::size_t>(std::max(0.0, std::ceil(T / period_s - 1e-9)));
    out.reserve(steps + 1);
    for (std::size_t k = 0; k < steps; ++k) push(static_cast<double>(k) * period_s);
    push(T);
    return out;
}

}  // namespace rd::motion
