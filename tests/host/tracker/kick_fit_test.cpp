// A kick from rest fitted to the detections of the ball lying and of it moving off.
#include <cmath>
#include <random>
#include <vector>

#include "rd/tracker/kick_fit.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd::tracker;

namespace {

constexpr double kSigma = 0.003;
constexpr double kDecel = 3.4;
const Eigen::Vector2d kRest{1.0, 2.0};
const Eigen::Vector2d kDir = Eigen::Vector2d(0.6, 0.8);
constexpr double kKick_s = 0.1037;

Eigen::Vector2d truth(double t, double speed) {
    const double tau = std::max(0.0, t - kKick_s);
    return kRest + kDir * (speed * tau - 0.5 * kDecel * tau * tau);
}

std::vector<SeenBall> seen(const std::vector<double>& times, double speed, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, kSigma);
    std::vector<SeenBall> out;
    for (const double t : times)
        out.push_back({t, truth(t, speed) + Eigen::Vector2d(noise(rng), noise(rng)), Eigen::Vector3d::Zero()});
    return out;
}

const std::vector<double> kRestTimes{0.0, 0.0167, 0.0334, 0.05, 0.0667, 0.0834, 0.1};

}  // namespace

TEST_GROUP(KickFit){};

// Three detections over 9 ms after the kick: with the rest before them the kick's instant
// comes out, and the speed better than from the line through the three alone (which at
// 3 mm noise is +-0.5 m/s). Over 30 noise draws (RMS).
TEST(KickFit, TheRestBeforeTheKickAnchorsIt) {
    double fit_sq = 0.0;
    double line_sq = 0.0;
    double kick_sq = 0.0;
    double sigma_sum = 0.0;
    constexpr int kDraws = 30;
    for (std::uint64_t seed = 1; seed <= kDraws; ++seed) {
        const auto rest = seen(kRestTimes, 5.0, seed);
        const auto moved = seen({0.1080, 0.1125, 0.1170}, 5.0, seed + 100);
        const auto f = fit_kick(rest, moved, kDecel, kSigma, 6.5);
        CHECK(f.has_value());
        DOUBLES_EQUAL(0.1170, f->t_s, 1e-12);
        CHECK((f->pos_m - truth(0.1170, 5.0)).norm() < 0.007);
        CHECK((f->rest_m - kRest).norm() < 0.004);
        CHECK(f->chi2 <= 3.0 * f->dof);
        const Eigen::Vector2d v = kDir * (5.0 - kDecel * (0.1170 - kKick_s));
        const auto line = fit_ground(moved, kDecel, kSigma);
        CHECK(line.has_value());
        fit_sq += (f->vel_mps - v).squaredNorm();
        line_sq += (line->vel_mps - v).squaredNorm();
        kick_sq += std::pow(f->t_kick_s - kKick_s, 2);
        sigma_sum += f->speed_sigma_mps;
    }
    const double fit_rms = std::sqrt(fit_sq / kDraws);
    CHECK(fit_rms <= 0.5);
    CHECK(fit_rms <= 0.85 * std::sqrt(line_sq / kDraws));
    CHECK(std::sqrt(kick_sq / kDraws) <= 0.0015);
    // The uncertainty it reports is the error it makes.
    const double sigma = sigma_sum / kDraws;
    CHECK(fit_rms >= 0.5 * sigma);
    CHECK(fit_rms <= 2.0 * sigma);
}

// One instant after the kick (one detection, or cameras exposing together) cannot tell a
// late fast kick from an early slow one: no fit; a second instant gives it.
TEST(KickFit, OneInstantIsNoFit) {
    const auto rest = seen(kRestTimes, 3.0, 7);
    CHECK_FALSE(fit_kick(rest, seen({0.1080}, 3.0, 8), kDecel, kSigma, 6.5).has_value());
    CHECK_FALSE(fit_kick(rest, seen({0.1080, 0.1082, 0.1085}, 3.0, 8), kDecel, kSigma, 6.5).has_value());
    const auto f = fit_kick(rest, seen({0.1080, 0.1245}, 3.0, 8), kDecel, kSigma, 6.5);
    CHECK(f.has_value());
    CHECK((f->vel_mps - kDir * (3.0 - kDecel * (0.1245 - kKick_s))).norm() < 0.5);
}

// No kick from rest without the rest, or without a detection of the moving ball; a "rest"
// that was rolling does not fit one.
TEST(KickFit, NoRestNoKick) {
    const auto moved = seen({0.1080, 0.1125}, 5.0, 3);
    CHECK_FALSE(fit_kick(seen({0.1}, 5.0, 2), moved, kDecel, kSigma, 6.5).has_value());
    CHECK_FALSE(fit_kick(seen(kRestTimes, 5.0, 2), {}, kDecel, kSigma, 6.5).has_value());
    std::vector<SeenBall> rolling;
    for (const double t : kRestTimes) rolling.push_back({t, kRest + kDir * 0.5 * (t - 0.1), Eigen::Vector3d::Zero()});
    const auto f = fit_kick(rolling, moved, kDecel, kSigma, 6.5);
    CHECK(!f || f->chi2 > 4.0 * f->dof);
}

// Along the kicker's heading: the speed across it is known far better than two or three
// detections near the rest point tell it (over 30 noise draws, RMS across the true line);
// a heading the detections contradict (a ball pushed off sideways) is not used.
TEST(KickFit, AlongTheKickersHeading) {
    double free_sq = 0.0;
    double heading_sq = 0.0;
    const Eigen::Vector2d across(-kDir.y(), kDir.x());
    constexpr int kDraws = 30;
    for (std::uint64_t seed = 1; seed <= kDraws; ++seed) {
        const auto rest = seen(kRestTimes, 4.0, seed);
        const auto moved = seen({0.1080, 0.1125, 0.1247}, 4.0, seed + 100);
        const auto free = fit_kick(rest, moved, kDecel, kSigma, 6.5);
        const auto along = fit_kick(rest, moved, kDecel, kSigma, 6.5, KickDirection{kDir, 0.02});
        CHECK(free.has_value());
        CHECK(along.has_value());
        free_sq += std::pow(free->vel_mps.dot(across), 2);
        heading_sq += std::pow(along->vel_mps.dot(across), 2);
        CHECK(along->cross_sigma_mps < free->cross_sigma_mps);
        const auto sideways = fit_kick(rest, moved, kDecel, kSigma, 6.5, KickDirection{across, 0.02});
        CHECK(sideways.has_value());
        CHECK((sideways->vel_mps - free->vel_mps).norm() < 1e-9);
    }
    CHECK(std::sqrt(heading_sq / kDraws) <= 0.5 * std::sqrt(free_sq / kDraws));
    CHECK(std::sqrt(heading_sq / kDraws) <= 0.1);
}

// The kick came after a detection taken for a moved one: noise put it 8 mm behind where the
// ball lay (the ball still lying, as the next detections show: kicked 5 ms later). The fit
// holds it at rest instead of starting the kick before it (an early kick, and too slow).
TEST(KickFit, ADetectionTakenForMovedMayStillShowTheBallLying) {
    constexpr double kLate_s = 0.1217;
    const auto late = [](double t) {
        const double tau = std::max(0.0, t - kLate_s);
        return kRest + kDir * (3.0 * tau - 0.5 * kDecel * tau * tau);
    };
    std::vector<SeenBall> rest;
    for (const double t : kRestTimes) rest.push_back({t, late(t), Eigen::Vector3d::Zero()});
    const std::vector<SeenBall> moved{{0.1167, late(0.1167) - kDir * 0.008, Eigen::Vector3d::Zero()},
                                      {0.1334, late(0.1334), Eigen::Vector3d::Zero()},
                                      {0.1501, late(0.1501), Eigen::Vector3d::Zero()}};
    const auto f = fit_kick(rest, moved, kDecel, kSigma, 6.5);
    CHECK(f.has_value());
    CHECK(f->t_kick_s > 0.1167);
    DOUBLES_EQUAL(3.0 - kDecel * (0.1501 - kLate_s), f->vel_mps.dot(kDir), 0.15);
}
