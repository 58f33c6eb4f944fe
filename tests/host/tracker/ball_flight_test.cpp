// The chip's flight as cameras see it: projection, the linear fit, hops.
#include <cmath>
#include <vector>

#include "rd/tracker/ball_flight.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd::tracker;

namespace {

constexpr double kR = 0.0215;

Hop chip() {
    Hop h;
    h.t0_s = 1.0;
    h.pos_m = {-1.0, 0.5, 0.0};
    h.vel_mps = {2.5, 1.0, 3.0};
    return h;
}

// Exact detections of the hop from two cameras, alternately.
std::vector<SeenBall> seen_of(const Hop& h, double from_s, double to_s) {
    const Eigen::Vector3d cams[] = {{-2.25, -1.5, 4.0}, {2.25, 1.5, 4.0}};
    std::vector<SeenBall> out;
    int i = 0;
    for (double t = from_s; t < to_s; t += 1.0 / 120.0, ++i) {
        const Eigen::Vector3d& c = cams[i % 2];
        out.push_back({t, seen_from(h, t, c, kR), c});
    }
    return out;
}

}  // namespace

TEST_GROUP(BallFlight){};

// Seen from a camera 4 m up, a ball 1 m up and 2 m beside it appears 2 m * 1 / (4 - r - 1) further out.
TEST(BallFlight, ABallInTheAirIsSeenFurtherFromTheCamera) {
    Hop h;
    h.pos_m = {2.0, 0.0, 1.0};
    const Eigen::Vector2d s = seen_from(h, 0.0, {0.0, 0.0, 4.0}, kR);
    DOUBLES_EQUAL(2.0 * (4.0 - kR) / (3.0 - kR), s.x(), 1e-9);
    DOUBLES_EQUAL(0.0, s.y(), 1e-9);
    h.pos_m.z() = 0.0;
    DOUBLES_EQUAL(2.0, seen_from(h, 0.0, {0.0, 0.0, 4.0}, kR).x(), 1e-12);
}

TEST(BallFlight, LandingAndTheNextHop) {
    const Hop h = chip();
    DOUBLES_EQUAL(1.0 + 2.0 * 3.0 / kGravity_mps2, h.landing_s(), 1e-12);
    DOUBLES_EQUAL(-1.0 + 2.5 * 6.0 / kGravity_mps2, h.landing_m().x(), 1e-12);
    const Hop next = h.bounced(HopDamping{0.7, 0.95, 0.6}, true);
    DOUBLES_EQUAL(h.landing_s(), next.t0_s, 1e-12);
    DOUBLES_EQUAL(0.0, next.pos_m.z(), 1e-12);
    DOUBLES_EQUAL(0.6 * 3.0, next.vel_mps.z(), 1e-9);
    DOUBLES_EQUAL(0.7 * 2.5, next.vel_mps.x(), 1e-12);
    DOUBLES_EQUAL(0.95 * 0.7 * 2.5, next.bounced(HopDamping{0.7, 0.95, 0.6}, false).vel_mps.x(), 1e-12);
}

// Exact detections give the hop back exactly, and a ball on the floor explains them badly.
TEST(BallFlight, FitRecoversTheFlightFromTwoCameras) {
    const Hop h = chip();
    const auto seen = seen_of(h, 1.01, 1.1);
    const auto fit = fit_hop(seen, 1.01, kR, 0.003);
    CHECK_TRUE(fit.has_value());
    const Eigen::Vector3d p = h.pos_at(1.01);
    const Eigen::Vector3d v = h.vel_at(1.01);
    CHECK(fit->chi2 < 1e-6);
    DOUBLES_EQUAL(p.x(), fit->hop.pos_m.x(), 1e-6);
    DOUBLES_EQUAL(p.z(), fit->hop.pos_m.z(), 1e-6);
    DOUBLES_EQUAL(v.z(), fit->hop.vel_mps.z(), 1e-5);
    DOUBLES_EQUAL(h.landing_m().x(), fit->hop.landing_m().x(), 1e-5);
    const auto ground = fit_ground(seen, 3.0, 0.003);
    CHECK_TRUE(ground.has_value());
    CHECK(ground->chi2 > 100.0);
}

// A ball on the floor decelerating as the ground model says: a flight explains it no better
// (from one camera a deceleration can pass for a height: only the comparison tells).
TEST(BallFlight, AGroundBallIsExplainedAsWellOnTheFloor) {
    Hop h;
    h.t0_s = 0.0;
    h.pos_m = {0.0, 0.0, 0.0};
    h.vel_mps = {3.0, 0.0, 0.0};
    std::vector<SeenBall> seen;
    for (double t = 0.0; t < 0.1; t += 1.0 / 120.0) {
        seen.push_back({t, {3.0 * t - 1.5 * t * t, 0.0}, {1.0, 1.0, 4.0}});
    }
    const auto ground = fit_ground(seen, 3.0, 0.003);
    CHECK_TRUE(ground.has_value());
    CHECK(ground->chi2 < 1e-6);
    const double t = seen.back().t_s;
    DOUBLES_EQUAL(3.0 * t - 1.5 * t * t, ground->pos_m.x(), 1e-9);
    DOUBLES_EQUAL(3.0 - 3.0 * t, ground->vel_mps.x(), 1e-9);
    const auto fit = fit_hop(seen, 0.0, kR, 0.003);
    CHECK_TRUE(fit.has_value());
    CHECK(ground->chi2 <= fit->chi2 + 1e-6);
}

// Too few detections and no prior: no fit; with a prior, one detection moves it.
TEST(BallFlight, APriorCarriesAHopWithFewDetections) {
    const Hop h = chip();
    const auto seen = seen_of(h, 1.01, 1.03);
    CHECK_FALSE(fit_hop(std::span(seen).first(3), 1.0, kR, 0.003).has_value());
    Hop prior = h;
    prior.vel_mps.x() += 0.3;
    Eigen::Matrix<double, 6, 1> sigmas;
    sigmas << 0.03, 0.03, 0.005, 0.4, 0.4, 0.4;
    const auto fit = fit_hop(std::span(seen).first(3), 1.0, kR, 0.003, &prior, &sigmas);
    CHECK_TRUE(fit.has_value());
    CHECK(std::abs(fit->hop.vel_mps.x() - h.vel_mps.x()) < 0.3);
}
