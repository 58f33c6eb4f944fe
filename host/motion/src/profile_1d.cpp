#include "rd/motion/profile_1d.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rd::motion {
namespace {

constexpr double kTinyLimit = 1e-9;
constexpr double kEps = 1e-12;

// The rate of a velocity change that moves the speed away from zero is accel, towards
// zero decel; a change across zero is two such changes.
double rate(double from, double to, double accel, double decel) {
    const bool speeding_up = (to > from) ? (from >= 0) : (from <= 0);
    return speeding_up ? accel : decel;
}

struct FamilyPlan {
    bool valid = false;
    double peak = 0;    // velocity at the end of the first ramp
    double cruise = 0;  // time held at the peak
    double time = std::numeric_limits<double>::infinity();
};

// Time of the first ramp, v0 up to the peak p (or down to it from above v_max).
double first_ramp_time(double v0, double p, double inv_accel, double inv_decel) {
    if (v0 > p) return (v0 - p) * inv_decel;
    if (v0 >= 0) return (p - v0) * inv_accel;
    if (p <= 0) return (p - v0) * inv_decel;
    return -v0 * inv_decel + p * inv_accel;
}

// Time of the second ramp, the peak p down to v1 <= p.
double second_ramp_time(double p, double v1, double inv_accel, double inv_decel) {
    if (v1 >= 0) return (p - v1) * inv_decel;
    if (p >= 0) return p * inv_decel - v1 * inv_accel;
    return (p - v1) * inv_accel;
}

// Profiles whose first ramp goes up (peak >= max(v0, v1)), the second down to v1.
// Their distance is C + k * peak^2 (both ramps, either sign of the peak: a ramp's distance is
// its end speed squared over twice its rate, less its start's, and each ramp's rate changes
// where its velocity crosses zero, which leaves k the same), and their time grows with the
// peak, so the smallest peak that covers d is the fastest of the family.
// ia, id: 1 / accel, 1 / decel.
FamilyPlan plan_peak_up(double v0, double v1, double d, double v_max, double ia, double id) {
    FamilyPlan plan;
    const double c1 = 0.5 * v1 * v1 * (v1 >= 0 ? id : ia);  // what the second ramp loses to v1
    if (v0 > v_max) {                                       // brake to v_max first, cruise, then go to v1
        const double base = 0.5 * v0 * v0 * id - c1;
        if (d < base - kEps * (1 + std::abs(base))) return plan;
        plan.peak = v_max;
        plan.cruise = std::max(0.0, (d - base) / v_max);
    } else {
        const double m = std::max(v0, v1);
        const double k = 0.5 * (ia + id);
        const double c = -0.5 * v0 * v0 * (v0 >= 0 ? ia : id) - c1;
        const double square = (d - c) * (2.0 / (ia + id));
        if (square < -kEps * (1 + m * m)) return plan;
        const double r = std::sqrt(std::max(0.0, square));
        if (-r >= m - 1e-9 * (1 + std::abs(m))) {
            plan.peak = std::max(-r, m);
        } else if (r >= m - 1e-9 * (1 + std::abs(m))) {
            plan.peak = std::max(r, m);
        } else {
            return plan;
        }
        if (plan.peak > v_max) {
            plan.peak = v_max;
            plan.cruise = std::max(0.0, (d - (k * v_max * v_max + c)) / v_max);
        }
    }
    plan.valid = true;
    plan.time = first_ramp_time(v0, plan.peak, ia, id) + plan.cruise + second_ramp_time(plan.peak, v1, ia, id);
    return plan;
}

// Ramp to a cruise velocity c, hold it, ramp to v1, all in exactly `duration`. The ramps'
// time R(c) is piecewise linear in c and their distance D(c) piecewise quadratic, with breaks
// where c passes 0, v0 or v1. The distance covered, D(c) + c (duration - R(c)), grows with c
// (its derivative is duration - R(c), as dD/dc = c dR/dc), so the c that covers d is found
// on the piece where it crosses, exactly (a quadratic there).
struct CruiseFit {
    bool ok = false;
    double cruise = 0, hold = 0;
};

CruiseFit fit_cruise(double v0, double d, double v1, double v_max, double accel, double decel, double duration) {
    const auto ramps = [&](double c) { return ramp_time(v0, c, accel, decel) + ramp_time(c, v1, accel, decel); };
    const auto residual = [&](double c) {
        return ramp_distance(v0, c, accel, decel) + ramp_distance(c, v1, accel, decel) + c * (duration - ramps(c)) - d;
    };
    // The pieces' ends: the limits, 0, v0 and v1 where they lie inside.
    std::array<double, 5> cuts{-v_max, 0.0, std::clamp(v0, -v_max, v_max), v1, v_max};
    std::sort(cuts.begin(), cuts.end());
    // R is least between v0 and v1 and grows outward (convex): the cruise velocities whose
    // ramps fit in the duration form [lo, hi].
    const double inner_low = std::clamp(std::min(v0, v1), -v_max, v_max);
    const double inner_high = std::clamp(std::max(v0, v1), -v_max, v_max);
    if (ramps(inner_low) > duration + 1e-12) return {};
    const auto edge = [&](double inside, int step) {  // step -1: toward -v_max, +1: toward +v_max
        double prev = inside, r_prev = ramps(inside);
        for (int k = step < 0 ? 4 : 0; k >= 0 && k < 5; k += step) {
            const double c = cuts[static_cast<std::size_t>(k)];
            if ((step < 0 && c >= prev) || (step > 0 && c <= prev)) continue;
            const double r = ramps(c);
            if (r > duration) return prev + (c - prev) * (duration - r_prev) / (r - r_prev);  // linear on a piece
            prev = c, r_prev = r;
        }
        return prev;
    };
    const double lo = edge(inner_low, -1), hi = edge(inner_high, +1);
    double a = lo, f_a = residual(lo);
    const double f_hi = residual(hi);
    const double slack = 1e-12 * (1 + std::abs(d));
    if (f_a > slack || f_hi < -slack) return {};
    double b = hi, f_b = f_hi;
    for (const double c : cuts) {  // the piece where the residual crosses zero
        if (c <= a || c >= hi) continue;
        const double f = residual(c);
        if (f >= 0) {
            b = c, f_b = f;
            break;
        }
        a = c, f_a = f;
    }
    double c = a;
    if (f_a < 0 && f_b > 0) {
        // The quadratic through the piece's ends and middle, in u = c - a.
        const double m = 0.5 * (a + b), f_m = residual(m);
        const double h = b - a, d1 = (f_m - f_a) / (0.5 * h), d2 = ((f_b - f_m) / (0.5 * h) - d1) / h;
        const double qa = d2, qb = d1 - d2 * 0.5 * h, qc = f_a;
        double u = -qc / qb;
        if (std::abs(qa) * h > 1e-9 * std::abs(qb)) {
            const double disc = std::sqrt(std::max(0.0, qb * qb - 4 * qa * qc));
            const double q = -0.5 * (qb + std::copysign(disc, qb));
            const double u1 = q / qa, u2 = qc / q;
            u = (u1 >= -1e-12 * h && u1 <= h * (1 + 1e-12)) ? u1 : u2;
        }
        c = std::clamp(a + u, a, b);
        // One Newton step on the exact residual (its slope is duration - R(c)).
        const double slope = duration - ramps(c);
        if (slope > 1e-9) c = std::clamp(c - residual(c) / slope, a, b);
    } else if (f_b <= 0) {
        c = b;
    }
    if (std::abs(residual(c)) > 1e-6) return {};
    return {true, c, std::max(0.0, duration - ramps(c))};
}

}  // namespace

double ramp_time(double a, double b, double accel, double decel) {
    if ((a < 0 && b > 0) || (a > 0 && b < 0)) return std::abs(a) / decel + std::abs(b) / accel;
    return std::abs(b - a) / rate(a, b, accel, decel);
}

double ramp_distance(double a, double b, double accel, double decel) {
    if ((a < 0 && b > 0) || (a > 0 && b < 0)) {
        return 0.5 * a * (std::abs(a) / decel) + 0.5 * b * (std::abs(b) / accel);
    }
    return 0.5 * (a + b) * std::abs(b - a) / rate(a, b, accel, decel);
}

double Profile1D::min_time(double x0, double v0, double x1, double v1, double v_max, double accel, double decel) {
    v_max = std::max(v_max, kTinyLimit);
    accel = std::max(accel, kTinyLimit);
    decel = std::max(decel, kTinyLimit);
    v1 = std::clamp(v1, -v_max, v_max);
    const double d = x1 - x0;
    const FamilyPlan up = plan_peak_up(v0, v1, d, v_max, 1.0 / accel, 1.0 / decel);
    const FamilyPlan down = plan_peak_up(-v0, -v1, -d, v_max, 1.0 / accel, 1.0 / decel);
    return std::min(up.time, down.time);
}

Profile1D Profile1D::plan(double x0, double v0, double x1, double v1, double v_max, double accel, double decel) {
    v_max = std::max(v_max, kTinyLimit);
    accel = std::max(accel, kTinyLimit);
    decel = std::max(decel, kTinyLimit);
    v1 = std::clamp(v1, -v_max, v_max);
    const double d = x1 - x0;

    const FamilyPlan up = plan_peak_up(v0, v1, d, v_max, 1.0 / accel, 1.0 / decel);
    FamilyPlan down = plan_peak_up(-v0, -v1, -d, v_max, 1.0 / accel, 1.0 / decel);  // the mirror image
    down.peak = -down.peak;
    const FamilyPlan& best = (up.valid && (!down.valid || up.time <= down.time)) ? up : down;

    if (!best.valid) return build(x0, v0, v0, 0, v0, accel, decel);
    Profile1D profile = build(x0, v0, best.peak, best.cruise, v1, accel, decel);
    // Rounding in the segment times leaves the end a few ulps away; the target is exact.
    profile.end_ = {x1, v1};
    return profile;
}

Profile1D Profile1D::build(double x0, double v0, double peak, double cruise, double v1, double accel, double decel) {
    Profile1D profile;
    profile.start_ = {x0, v0};
    const auto push_ramp = [&](double a, double b) {
        if ((a < 0 && b > 0) || (a > 0 && b < 0)) {
            profile.push(std::abs(a) / decel, a > 0 ? -decel : decel);
            profile.push(std::abs(b) / accel, b > 0 ? accel : -accel);
        } else if (b != a) {
            const double r = rate(a, b, accel, decel);
            profile.push(std::abs(b - a) / r, b > a ? r : -r);
        }
    };
    push_ramp(v0, peak);
    profile.push(cruise, 0.0);
    push_ramp(peak, v1);
    profile.finish();
    return profile;
}

bool Profile1D::plan_with_duration(double x0, double v0, double x1, double v1, double v_max, double accel, double decel,
                                   double duration, Profile1D& out) {
    v_max = std::max(v_max, kTinyLimit);
    accel = std::max(accel, kTinyLimit);
    decel = std::max(decel, kTinyLimit);
    v1 = std::clamp(v1, -v_max, v_max);
    if (x1 == x0 && v0 == 0 && v1 == 0) {  // wait where it is
        out = from_segments(x0, 0, nullptr, 0);
        out.push(duration, 0.0);
        out.finish();
        return true;
    }
    const CruiseFit fit = fit_cruise(v0, x1 - x0, v1, v_max, accel, decel, duration);
    if (!fit.ok) return false;
    out = build(x0, v0, fit.cruise, fit.hold, v1, accel, decel);
    out.end_ = {x1, v1};
    return std::abs(out.duration_ - duration) < 1e-6;
}

bool Profile1D::can_take(double v0, double d, double v1, double v_max, double accel, double decel, double duration) {
    v_max = std::max(v_max, kTinyLimit);
    accel = std::max(accel, kTinyLimit);
    decel = std::max(decel, kTinyLimit);
    v1 = std::clamp(v1, -v_max, v_max);
    if (d == 0 && v0 == 0 && v1 == 0) return true;
    return fit_cruise(v0, d, v1, v_max, accel, decel, duration).ok;
}

Profile1D Profile1D::from_segments(double x0, double v0, const Segment* segments, std::size_t count) {
    Profile1D profile;
    profile.start_ = {x0, v0};
    for (std::size_t i = 0; i < count && i < kMaxSegments; ++i) {
        profile.push(std::max(0.0, segments[i].duration_s), segments[i].accel_mps2);
    }
    profile.finish();
    return profile;
}

void Profile1D::push(double duration, double accel) {
    if (!(duration > 0) || count_ == kMaxSegments) return;
    segments_[count_++] = {duration, accel};
}

void Profile1D::finish() {
    State1D s = start_;
    double t = 0;
    for (std::size_t i = 0; i < count_; ++i) {
        segment_start_[i] = s;
        segment_t0_[i] = t;
        const auto& seg = segments_[i];
        s.pos += s.vel * seg.duration_s + 0.5 * seg.accel_mps2 * seg.duration_s * seg.duration_s;
        s.vel += seg.accel_mps2 * seg.duration_s;
        t += seg.duration_s;
    }
    end_ = s;
    duration_ = t;
}

State1D Profile1D::at(double t) const {
    if (t <= 0) return start_;
    if (t >= duration_) return {end_.pos + end_.vel * (t - duration_), end_.vel};
    std::size_t i = count_ - 1;
    while (i > 0 && segment_t0_[i] > t) --i;
    const double dt = t - segment_t0_[i];
    const double a = segments_[i].accel_mps2;
    const State1D& s = segment_start_[i];
    return {s.pos + s.vel * dt + 0.5 * a * dt * dt, s.vel + a * dt};
}

State1D Profile1D::at(double t, std::size_t& segment) const {
    if (t <= 0) return start_;
    if (t >= duration_) return {end_.pos + end_.vel * (t - duration_), end_.vel};
    while (segment + 1 < count_ && segment_t0_[segment + 1] <= t) ++segment;
    const double dt = t - segment_t0_[segment];
    const double a = segments_[segment].accel_mps2;
    const State1D& s = segment_start_[segment];
    return {s.pos + s.vel * dt + 0.5 * a * dt * dt, s.vel + a * dt};
}

std::array<double, 2> Profile1D::extent() const {
    std::array<double, 2> out{start_.pos, start_.pos};
    const auto take = [&](double x) { out = {std::min(out[0], x), std::max(out[1], x)}; };
    for (std::size_t i = 0; i < count_; ++i) {
        const State1D& s = segment_start_[i];
        const double a = segments_[i].accel_mps2, d = segments_[i].duration_s;
        // The velocity crosses zero inside the segment: a turning point.
        if (a != 0 && s.vel * (s.vel + a * d) < 0) take(s.pos - 0.5 * s.vel * s.vel / a);
        take(s.pos + s.vel * d + 0.5 * a * d * d);
    }
    take(end_.pos);
    return out;
}

double Profile1D::accel_at(double t) const {
    if (t < 0 || t >= duration_ || count_ == 0) return 0;
    std::size_t i = count_ - 1;
    while (i > 0 && segment_t0_[i] > t) --i;
    return segments_[i].accel_mps2;
}

}  // namespace rd::motion
