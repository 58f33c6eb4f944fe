// The simulator's SSL-Vision: what each camera sees, a ball in the air seen on the floor
// along the camera's ray, noise and latency, geometry the decoder reads back.
#include <cmath>

#include "rd/sim/vision_emitter.hpp"
#include "rd/vision/decode.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd::sim;

namespace {

std::vector<TruthRobot> one_robot(double x, double y) {
    TruthRobot r;
    r.team = rd::vision::TeamColor::Blue;
    r.id = 3;
    r.state.pos_m = {x, y};
    r.state.theta_rad = 1.0;
    return {r};
}

rd::vision::DecodedPacket decode(const OutgoingPacket& p) {
    auto d = rd::vision::decode_vision(p.bytes);
    CHECK_TRUE(d.ok());
    return d.value();
}

}  // namespace

TEST_GROUP(VisionEmitter){};

TEST(VisionEmitter, FourCamerasEachSeeTheirQuarterAndGeometryComesFirst) {
    VisionConfig c;
    c.position_noise_m = 0.0;
    c.angle_noise_rad = 0.0;
    VisionEmitter v(division_b(), BallParams{}, c, 1, 1000.0);
    std::vector<OutgoingPacket> out;
    BallState ball;
    ball.pos_m = {2.0, 1.5, 0.0215};
    v.capture(0, ball, one_robot(-2.0, -1.5), out);
    CHECK_EQUAL(5u, out.size());  // geometry + 4 cameras
    const auto g = decode(out[0]);
    CHECK_TRUE(g.geometry.has_value());
    DOUBLES_EQUAL(9.0, g.geometry->length_m, 1e-9);
    DOUBLES_EQUAL(1.0, g.geometry->penalty_area_depth_m, 1e-9);
    CHECK_EQUAL(4u, g.cameras.size());
    CHECK_TRUE(g.ball_models && g.ball_models->straight_two_phase && g.ball_models->chip_fixed_loss);
    int balls = 0;
    int robots = 0;
    for (std::size_t i = 1; i < out.size(); ++i) {
        const auto p = decode(out[i]);
        CHECK_EQUAL(10'000'000, out[i].deliver_ns);  // 10 ms latency
        DOUBLES_EQUAL(1000.0, p.detection->t_capture_s, 1e-9);
        DOUBLES_EQUAL(1000.004, p.detection->t_sent_s, 1e-9);
        for (const auto& b : p.detection->balls) {
            ++balls;
            DOUBLES_EQUAL(2.0, b.pos_m.x(), 1e-3);
        }
        for (const auto& r : p.detection->robots) {
            ++robots;
            DOUBLES_EQUAL(1.0, r.theta_rad, 1e-6);
        }
    }
    CHECK_EQUAL(1, balls);  // each far inside one camera's quarter
    CHECK_EQUAL(1, robots);
    // The next frame after one period, without geometry.
    CHECK_FALSE(v.due(v.frame_period_ns() - 1));
    CHECK_TRUE(v.due(v.frame_period_ns()));
}

TEST(VisionEmitter, ABallInTheAirIsSeenWhereTheCamerasRayMeetsTheFloor) {
    VisionConfig c;
    c.camera_columns = 1;
    c.camera_rows = 1;
    c.position_noise_m = 0.0;
    VisionEmitter v(division_b(), BallParams{}, c, 1, 0.0);
    std::vector<OutgoingPacket> out;
    BallState ball;
    ball.pos_m = {2.0, 1.0, 1.0 + 0.0215};  // 1 m up, the camera at (0, 0, 4)
    v.capture(0, ball, {}, out);
    const auto p = decode(out.back());
    CHECK_EQUAL(1u, p.detection->balls.size());
    // Similar triangles: 4 / (4 - 1) of the way from under the camera.
    DOUBLES_EQUAL(2.0 * 4.0 / 3.0, p.detection->balls[0].pos_m.x(), 1e-3);
    DOUBLES_EQUAL(1.0 * 4.0 / 3.0, p.detection->balls[0].pos_m.y(), 1e-3);
}

TEST(VisionEmitter, NoiseHasTheConfiguredSpreadAndTheSameSeedRepeats) {
    VisionConfig c;
    c.camera_columns = 1;
    c.camera_rows = 1;
    c.position_noise_m = 0.01;
    VisionEmitter a(division_b(), BallParams{}, c, 7, 0.0);
    VisionEmitter b(division_b(), BallParams{}, c, 7, 0.0);
    double sum2 = 0.0;
    const int n = 2000;
    for (int i = 0; i < n; ++i) {
        std::vector<OutgoingPacket> oa;
        std::vector<OutgoingPacket> ob;
        BallState ball;
        a.capture(i * a.frame_period_ns(), ball, {}, oa);
        b.capture(i * b.frame_period_ns(), ball, {}, ob);
        CHECK_TRUE(oa.back().bytes == ob.back().bytes);
        const auto p = decode(oa.back());
        sum2 += p.detection->balls[0].pos_m.squaredNorm();
    }
    DOUBLES_EQUAL(0.01, std::sqrt(sum2 / (2.0 * n)), 0.0007);
}

TEST(VisionEmitter, DroppedFramesAreMissing) {
    VisionConfig c;
    c.frame_drop_probability = 0.5;
    VisionEmitter v(division_b(), BallParams{}, c, 3, 0.0);
    std::size_t frames = 0;
    for (int i = 0; i < 400; ++i) {
        std::vector<OutgoingPacket> out;
        v.capture(i * v.frame_period_ns(), BallState{}, {}, out);
        for (const auto& p : out)
            if (decode(p).detection) ++frames;
    }
    CHECK(frames > 700 && frames < 900);  // 1600 camera frames, half lost
}
