// Latency compensation: the world moved forward to when the next command acts.
#include <cmath>
#include <numbers>

#include "rd/tracker/command_history.hpp"
#include "rd/tracker/prediction.hpp"
#include "rd/tracker/robot_filter.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;
using vision::TeamColor;

namespace {

tracker::Estimates still_world() {
    tracker::Estimates e;
    e.t_s = 10.0;
    tracker::BallEstimate ball;
    ball.vel_mps = {2.0, 0.0};
    ball.spin_vel_mps = ball.vel_mps;  // rolling
    ball.last_seen_s = 10.0;
    ball.roll_decel_mps2 = 0.4;
    e.ball = ball;
    e.team(TeamColor::Yellow)[1] = tracker::RobotEstimate{{1.0, 0.0}, std::numbers::pi / 2.0, {0.0, 0.0}, 0.0, 10.0};
    e.team(TeamColor::Blue)[1] = tracker::RobotEstimate{{-1.0, 0.0}, 0.0, {1.0, 0.0}, 0.0, 10.0};
    return e;
}

}  // namespace

TEST_GROUP(CommandHistory){};

TEST(CommandHistory, LatestAtOrBefore) {
    tracker::CommandHistory h;
    CHECK(h.record(2, {1.0, 0.1, 0.0, 0.0}));
    CHECK(h.record(2, {2.0, 0.2, 0.0, 0.0}));
    CHECK_FALSE(h.at(2, 0.5).has_value());
    DOUBLES_EQUAL(0.1, h.at(2, 1.5)->vx_mps, 0.0);
    DOUBLES_EQUAL(0.2, h.at(2, 2.0)->vx_mps, 0.0);
    CHECK_FALSE(h.at(3, 2.0).has_value());
}

TEST(CommandHistory, RefusesOutOfOrderBadIdAndNonFinite) {
    tracker::CommandHistory h;
    CHECK(h.record(0, {2.0, 0.0, 0.0, 0.0}));
    CHECK_FALSE(h.record(0, {1.0, 0.0, 0.0, 0.0}));
    CHECK_FALSE(h.record(16, {3.0, 0.0, 0.0, 0.0}));
    CHECK_FALSE(h.record(0, {3.0, NAN, 0.0, 0.0}));
}

TEST(CommandHistory, BoundedPerRobot) {
    tracker::CommandHistory h;
    for (std::size_t k = 0; k < 2 * tracker::CommandHistory::kMaxPerRobot; ++k) {
        CHECK(h.record(1, {static_cast<double>(k), static_cast<double>(k), 0.0, 0.0}));
    }
    // The oldest fell off: nothing is known before the first kept command.
    CHECK_FALSE(h.at(1, 0.5).has_value());
    CHECK(h.at(1, static_cast<double>(tracker::CommandHistory::kMaxPerRobot)).has_value());
}

TEST_GROUP(Prediction){};

TEST(Prediction, OurRobotFollowsSentCommandsAfterTheLatency) {
    tracker::TrackerConfig config;
    config.latency.command_latency_s = 0.03;
    tracker::CommandHistory h;
    // Sent 20 ms before the frame: acts from 10.01 on. Robot faces +y, so forward is +y.
    CHECK(h.record(1, {9.98, 1.0, 0.0, 0.0}));
    const auto out = tracker::predict_ahead(still_world(), 10.05, TeamColor::Yellow, h, config);
    DOUBLES_EQUAL(10.05, out.t_s, 1e-12);
    const auto& r = *out.team(TeamColor::Yellow)[1];
    DOUBLES_EQUAL(1.0, r.pos_m.x(), 1e-9);
    DOUBLES_EQUAL(0.04, r.pos_m.y(), 1e-6);  // 1 m/s for the 40 ms after 10.01
    // Opponents keep their velocity; the ball rolls with the deceleration estimated for it.
    DOUBLES_EQUAL(-0.95, out.team(TeamColor::Blue)[1]->pos_m.x(), 1e-9);
    const double a = 0.4;
    DOUBLES_EQUAL(2.0 * 0.05 - 0.5 * a * 0.05 * 0.05, out.ball->pos_m.x(), 1e-9);
    CHECK_FALSE(out.ball->sliding());
}

TEST(Prediction, TurningCommandCurvesThePath) {
    tracker::TrackerConfig config;
    config.latency.command_latency_s = 0.0;
    config.latency.command_step_s = 0.001;
    tracker::CommandHistory h;
    CHECK(h.record(1, {10.0, 1.0, 0.0, 10.0}));
    const auto out = tracker::predict_ahead(still_world(), 10.1, TeamColor::Yellow, h, config);
    const auto& r = *out.team(TeamColor::Yellow)[1];
    DOUBLES_EQUAL(tracker::wrap_angle(std::numbers::pi / 2.0 + 1.0), r.theta_rad, 1e-9);
    // An arc of radius 0.1 m through 1 rad: chord 2 r sin(0.5).
    DOUBLES_EQUAL(2.0 * 0.1 * std::sin(0.5), (r.pos_m - Eigen::Vector2d(1.0, 0.0)).norm(), 1e-3);
}

// A ball just kicked (no spin yet) slides at its sliding deceleration first.
TEST(Prediction, KickedBallSlidesBeforeItRolls) {
    tracker::TrackerConfig config;
    tracker::CommandHistory h;
    auto e = still_world();
    e.ball->vel_mps = {4.0, 0.0};
    e.ball->spin_vel_mps = {0.0, 0.0};
    e.ball->slide_decel_mps2 = 3.0;
    const auto out = tracker::predict_ahead(e, 10.05, TeamColor::Yellow, h, config);
    DOUBLES_EQUAL(4.0 - 3.0 * 0.05, out.ball->vel_mps.x(), 1e-9);
    CHECK(out.ball->sliding());
}

TEST(Prediction, HorizonIsCappedAndNeverNegative) {
    tracker::TrackerConfig config;
    tracker::CommandHistory h;
    const auto past = tracker::predict_ahead(still_world(), 9.0, TeamColor::Yellow, h, config);
    DOUBLES_EQUAL(10.0, past.t_s, 0.0);
    const auto far = tracker::predict_ahead(still_world(), 100.0, TeamColor::Yellow, h, config);
    DOUBLES_EQUAL(10.0 + config.latency.max_horizon_s, far.t_s, 1e-12);
}

// A chip about to land, predicted past its touchdown onto the next hop: the landing it
// carries is that hop's (ahead of the prediction), not the touchdown already behind it.
TEST(Prediction, AChipPredictedPastItsTouchdownLandsAtTheNextHopsEnd) {
    tracker::TrackerConfig config;
    tracker::CommandHistory h;
    auto e = still_world();
    e.ball->in_flight = true;
    e.ball->height_m = 0.05;
    e.ball->vz_mps = -1.0;
    e.ball->landing_s = 10.0415;  // as the tracker has it now: ~42 ms away
    e.ball->landing_m = Eigen::Vector2d(0.083, 0.0);
    const auto out = tracker::predict_ahead(e, 10.1, TeamColor::Yellow, h, config);
    CHECK(out.ball->height_m > 0.0);  // up again
    CHECK(out.ball->landing_s > out.t_s);
    CHECK(out.ball->landing_m->x() > out.ball->pos_m.x());  // still ahead of it
    // Down at 41.5 ms, bounced at 0.6 of its vertical speed: 2 vz / g later, at 0.95 of its speed.
    const double t1 = (-1.0 + std::sqrt(1.0 + 2.0 * 9.81 * 0.05)) / 9.81;
    const double vz = 0.6 * (1.0 + 9.81 * t1);
    DOUBLES_EQUAL(10.0 + t1 + 2.0 * vz / 9.81, out.ball->landing_s, 2e-3);
    DOUBLES_EQUAL(2.0 * t1 + 2.0 * 0.95 * 2.0 * vz / 9.81, out.ball->landing_m->x(), 5e-3);
}
