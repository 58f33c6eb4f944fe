// A chip in the built-in simulator, through the whole perception chain (the simulator's
// SSL-Vision bytes into the pipeline, as rd receives them) to the world snapshot: its
// height and landing point reach the snapshot, mirrored into the team frame.
#include <algorithm>
#include <cmath>
#include <optional>

#include "rd/perception/pipeline.hpp"
#include "sim_ball_scenes.hpp"

// Last: CppUTest redefines new for leak detection.
#include <CppUTest/TestHarness.h>

using namespace rd;
using namespace rd::testkit;

TEST_GROUP(SimSnapshot){};

// Blue chips toward +x at 5 m/s, 45 deg (0.72 s in the air); we are blue defending +x, so
// the snapshot is the vision frame turned by pi. Against where Bullet's ball first touches
// down: the snapshots' landing point within 6 cm from 0.35 s after the kick on, within 3 cm
// in the last third of the flight; half-way, the landing time within 20 ms and the height
// within 3 cm of the truth. Down and rolling: no landing, no height.
TEST(SimSnapshot, ChipLandingPointReachesTheSnapshotMirrored) {
    const double a = 3.14159265358979323846 / 4.0;
    const double t_kick = 1.0;
    const SimBallScene s =
        sim_kick_scene({0.35, 0.003, 71, 0.05}, {5.0 * std::cos(a), 0.0, 5.0 * std::sin(a)}, t_kick, 4.0);
    CHECK(!s.touchdowns.empty());
    const Touchdown& land = s.touchdowns.front();
    const double last_third = t_kick + 2.0 / 3.0 * (land.t_s - t_kick);
    perception::PipelineConfig config;
    config.our_color = vision::TeamColor::Blue;
    config.our_goal_on_positive_x = true;
    perception::Pipeline pipeline(config);
    std::optional<world::Snapshot> mid;
    std::optional<world::Snapshot> rolling;
    int flying = 0;
    double worst_m = 0.0;
    double worst_late_m = 0.0;
    for (const sim::OutgoingPacket& p : s.packets) {
        const auto snap = pipeline.on_vision(p.deliver_ns, p.bytes);
        if (!snap || !snap->ball) continue;
        CHECK(snap->flipped);
        if (snap->ball->landing_m && snap->t_s >= t_kick + 0.35 && snap->t_s < land.t_s) {
            ++flying;
            const double error = (-*snap->ball->landing_m - land.pos_m).norm();  // back to the vision frame
            worst_m = std::max(worst_m, error);
            if (snap->t_s >= last_third) worst_late_m = std::max(worst_late_m, error);
        }
        if (!mid && snap->t_s >= 0.5 * (t_kick + land.t_s)) mid = *snap;
        if (snap->t_s > s.touchdowns.back().t_s + 0.3) rolling = *snap;
    }
    CHECK(flying > 60);  // the frames of 0.37 s (overlapping cameras: several per instant)
    CHECK(worst_m <= 0.06);
    CHECK(worst_late_m <= 0.03);
    CHECK_TRUE(mid.has_value());
    CHECK_TRUE(mid->ball->landing_m.has_value());
    CHECK(mid->ball->landing_m->x() < mid->ball->pos_m.x());  // ahead of it: toward -x in our frame
    DOUBLES_EQUAL(land.t_s, *mid->ball->landing_s, 0.02);
    const double r = s.geometry.geometry->ball_radius_m;
    const double true_height = s.truth_at(mid->t_s).pos_m.z() - r;
    CHECK(true_height > 0.2);
    DOUBLES_EQUAL(true_height, mid->ball->height_m, 0.03);
    CHECK_TRUE(rolling.has_value());
    CHECK_FALSE(rolling->ball->landing_m.has_value());
    CHECK_FALSE(rolling->ball->landing_s.has_value());
    DOUBLES_EQUAL(0.0, rolling->ball->height_m, 0.0);
}
