#include "rd/motion/profile_1d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rd::motion {
namespace {

constexpr double kTinyLimit = 1e-9;
constexpr double kEps = 1e-12;

struct FamilyPlan {
    bool valid = false;
    double peak = 0;    // velocity at the end of the first ramp
    double cruise = 0;  // time held at the peak
    double time = std::numeric_limits<double>::infinity();
};

// What both families (the one below and its mirror image) work with: k of the distance
// formula and the distance of the ramp v0 -> v1 (the mirror's is its negative, exactly).
struct FamilyTerms {
    double k = 0;
    double ramp = 0;
};

FamilyTerms family_terms(double v0, double v1, double accel, double decel) {
    return {0.5 * (1.0 / accel + 1.0 / decel), ramp_distance(v0, v1, accel, decel)};
}

// Profiles whose first ramp goes up (peak >= max(v0, v1)), the second down to v1.
// Their distance is C + k * peak^2 (both ramps, either sign of the peak) and their time grows
// with the peak, so the smallest peak that covers d is the fastest of the family. Always
// inlined: min_time(), the planners' innermost call, then computes only the time.
[[gnu::always_inline]] inline FamilyPlan plan_peak_up(double v0, double v1, double d, double v_max, double accel,
                                                      double decel, const FamilyTerms& terms) {
    FamilyPlan plan;
    if (v0 > v_max) {  // brake to v_max first, cruise, then go to v1
        const double base = ramp_distance(v0, v_max, accel, decel) + ramp_distance(v_max, v1, accel, decel);
        if (d < base - kEps * (1 + std::abs(base))) return plan;
        plan.peak = v_max;
        plan.cruise = std::max(0.0, (d - base) / v_max);
    } else {
        const double m = std::max(v0, v1);
        const double k = terms.k;
        // The ramps v0 -> m -> v1 with m one of the ends: the ramp v0 -> v1 (a zero's sign,
        // the only difference, goes no further than the sqrt below).
        const double c = terms.ramp - k * m * m;
        const double square = (d - c) / k;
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
            const double base = ramp_distance(v0, v_max, accel, decel) + ramp_distance(v_max, v1, accel, decel);
            plan.cruise = std::max(0.0, (d - base) / v_max);
        }
    }
    plan.valid = true;
    plan.time = ramp_time(v0, plan.peak, accel, decel) + plan.cruise + ramp_time(plan.peak, v1, accel, decel);
    return plan;
}

}  // namespace

double Profile1D::min_time(double x0, double v0, double x1, double v1, double v_max, double accel, double decel) {
    v_max = std::max(v_max, kTinyLimit);
    accel = std::max(accel, kTinyLimit);
    decel = std::max(decel, kTinyLimit);
    v1 = std::clamp(v1, -v_max, v_max);
    const double d = x1 - x0;
    const FamilyTerms terms = family_terms(v0, v1, accel, decel);
    const FamilyPlan up = plan_peak_up(v0, v1, d, v_max, accel, decel, terms);
    const FamilyPlan down = plan_peak_up(-v0, -v1, -d, v_max, accel, decel, {terms.k, -terms.ramp});
    return std::min(up.time, down.time);
}

Profile1D Profile1D::plan(double x0, double v0, double x1, double v1, double v_max, double accel, double decel) {
    v_max = std::max(v_max, kTinyLimit);
    accel = std::max(accel, kTinyLimit);
    decel = std::max(decel, kTinyLimit);
    v1 = std::clamp(v1, -v_max, v_max);
    const double d = x1 - x0;

    const FamilyTerms terms = family_terms(v0, v1, accel, decel);
    const FamilyPlan up = plan_peak_up(v0, v1, d, v_max, accel, decel, terms);
    FamilyPlan down = plan_peak_up(-v0, -v1, -d, v_max, accel, decel, {terms.k, -terms.ramp});  // the mirror image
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
            const double r = ramp_rate(a, b, accel, decel);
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
    const Profile1D fastest = plan(x0, v0, x1, v1, v_max, accel, decel);
    if (duration < fastest.duration() - 1e-9) return false;
    const double d = x1 - x0;
    const auto ramps = [&](double c) { return ramp_time(v0, c, accel, decel) + ramp_time(c, v1, accel, decel); };
    const auto residual = [&](double c) {
        return ramp_distance(v0, c, accel, decel) + ramp_distance(c, v1, accel, decel) + c * (duration - ramps(c)) - d;
    };
    // The cruise velocities whose ramps fit in the duration form [low, high] around [v1, v0];
    // the distance covered goes from its least to its most over it.
    const double inner_low = std::min(std::min(v0, v_max), v1), inner_high = std::max(std::min(v0, v_max), v1);
    if (ramps(inner_low) > duration + 1e-12) return false;
    const auto edge = [&](double inside, double outside) {
        if (ramps(outside) <= duration) return outside;
        for (int i = 0; i < 40; ++i) {
            const double mid = 0.5 * (inside + outside);
            (ramps(mid) > duration ? outside : inside) = mid;
        }
        return inside;
    };
    double lo = edge(inner_low, -v_max), hi = edge(inner_high, v_max);
    double r_lo = residual(lo);
    if ((r_lo > 0) == (residual(hi) > 0)) return false;
    for (int i = 0; i < 60 && hi - lo > 1e-12; ++i) {
        const double mid = 0.5 * (lo + hi);
        const double r = residual(mid);
        if ((r > 0) == (r_lo > 0)) {
            lo = mid, r_lo = r;
        } else {
            hi = mid;
        }
    }
    const double c = 0.5 * (lo + hi);
    out = build(x0, v0, c, std::max(0.0, duration - ramps(c)), v1, accel, decel);
    out.end_ = {x1, v1};
    return std::abs(out.duration_ - duration) < 1e-6 && std::abs(residual(c)) < 1e-6;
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

double Profile1D::accel_at(double t) const {
    if (t < 0 || t >= duration_ || count_ == 0) return 0;
    std::size_t i = count_ - 1;
    while (i > 0 && segment_t0_[i] > t) --i;
    return segments_[i].accel_mps2;
}

}  // namespace rd::motion
