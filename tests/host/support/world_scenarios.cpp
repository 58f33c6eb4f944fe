#include "world_scenarios.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rd::testkit {

namespace {

constexpr double kBallRadius = 0.0215;
constexpr double kRobotRadius = 0.09;

WorldScene make(const SceneOptions& o) {
    WorldScene s;
    BallPhysics physics;
    physics.rolling_decel_mps2 = o.rolling_decel_mps2;
    s.world = std::make_unique<BallWorld>(physics);
    s.field.from_vision = true;
    s.field.boundary_width_m = physics.wall_y_m - s.field.width_m / 2.0;
    s.field.boundary_width_goal_line_m = physics.wall_x_m - s.field.length_m / 2.0;
    // A solid sphere's switch at 5/7 and mu g: what the simulators send, not the truth's values.
    s.nominal_model.straight_two_phase =
        vision::BallModelTwoPhase{physics.slide_friction * 9.81, o.rolling_decel_mps2, 5.0 / 7.0};
    return s;
}

void run(WorldScene& s, const SceneOptions& o, double t_end) {
    WorldSensor sensor = o.sensor;
    sensor.seed = o.seed;
    s.frames = s.world->run(t_end, world_cameras(), sensor);
}

WorldRobot standing(std::uint8_t id, const Eigen::Vector2d& at, double heading) {
    WorldRobot r;
    r.team = vision::TeamColor::Blue;
    r.id = id;
    r.pose = [at, heading](double) { return Eigen::Vector3d(at.x(), at.y(), heading); };
    return r;
}

}  // namespace

WorldScene rolling_scene(const SceneOptions& o) {
    WorldScene s = make(o);
    s.world->place_rolling({-4.5, -3.0}, Eigen::Vector2d(0.85, 0.53).normalized() * 2.0);
    run(s, o, std::min(8.0, 2.0 / o.rolling_decel_mps2 + 0.5));
    return s;
}

WorldScene kick_scene(const SceneOptions& o, double speed_mps, double spin_fraction, double kick_delay_s) {
    WorldScene s = make(o);
    s.world->add_robot(standing(1, {-2.0, 0.0}, 0.0));
    s.world->place_rolling({-2.0 + kRobotRadius + kBallRadius + 0.002, 0.0}, {0.0, 0.0});
    s.world->add_kick({1.0 + kick_delay_s, {speed_mps, 0.0}, spin_fraction});
    run(s, o, 4.0);
    return s;
}

WorldScene wall_scene(const SceneOptions& o, double angle_deg) {
    WorldScene s = make(o);
    const double a = angle_deg * std::numbers::pi / 180.0;
    const Eigen::Vector2d v = Eigen::Vector2d(std::cos(a), std::sin(a)) * 2.5;
    // 0.8 s before the wall (about 2 m out), beside the goal (the truth has no goals).
    s.world->place_rolling(Eigen::Vector2d(6.3 - kBallRadius, 2.5) - v * 0.8, v);
    run(s, o, 3.0);
    return s;
}

WorldScene robot_bounce_scene(const SceneOptions& o, bool robot_moving, double offset_m) {
    WorldScene s = make(o);
    WorldRobot r = standing(2, {1.5, offset_m}, std::numbers::pi);
    if (robot_moving) {
        r.pose = [offset_m](double t) {
            return Eigen::Vector3d(2.5 - 1.0 * std::min(t, 1.5), offset_m, std::numbers::pi);
        };
    }
    s.world->add_robot(r);
    s.world->place_rolling({-1.5, 0.0}, {2.5, 0.0});
    run(s, o, 3.0);
    return s;
}

WorldScene vanish_scene(const SceneOptions& o) {
    WorldScene s = make(o);
    s.world->add_robot(standing(3, {1.0, 1.5}, 0.0));
    s.world->place_rolling({0.0, 0.5}, {0.0, 0.0});
    s.world->add_teleport(1.0, {1.0, 1.5});  // under the robot: unseen
    s.world->add_teleport(1.8, {1.6, 1.0});
    run(s, o, 3.0);
    return s;
}

tracker::Tracker make_tracker(const WorldScene& s, bool with_model) {
    tracker::TrackerConfig config;
    config.robot.center_to_dribbler_m = kRobotRadius;
    tracker::Tracker t(config);
    t.set_geometry(s.field, with_model ? std::optional<vision::BallModels>(s.nominal_model) : std::nullopt);
    return t;
}

std::vector<RobotScene> robot_scenes(std::uint64_t seed) {
    std::vector<RobotScene> out;
    const auto add = [&](std::string name, std::function<Eigen::Vector3d(double)> pose) {
        RobotScene r;
        r.name = std::move(name);
        r.robot.team = vision::TeamColor::Blue;
        r.robot.id = 4;
        r.robot.pose = std::move(pose);
        BallWorld world{BallPhysics{}};
        world.place_rolling({-5.5, -4.0}, {0.0, 0.0});
        world.add_robot(r.robot);
        WorldSensor sensor;
        sensor.seed = seed;
        r.frames = world.run(5.0, world_cameras(), sensor);
        out.push_back(std::move(r));
    };
    add("circling 1 m at 1.5 m/s, heading along the tangent", [](double t) {
        const double a = 1.5 * t;
        return Eigen::Vector3d(std::cos(a), std::sin(a), a + std::numbers::pi / 2.0);
    });
    add("straight at 2 m/s", [](double t) { return Eigen::Vector3d(-4.0 + 2.0 * t, 1.0, 0.0); });
    add("straight at 1.5 m/s while spinning at 3 rad/s",
        [](double t) { return Eigen::Vector3d(-3.5 + 1.5 * t, -1.0, 3.0 * t); });
    add("straight, a quarter turn of 0.5 m at 1.5 m/s, straight", [](double t) {
        // 1.5 m along +x, the turn (0.52 s), then along +y.
        constexpr double kSpeed = 1.5;
        constexpr double kR = 0.5;
        const double t_turn = 1.0;
        const double turn_time = (std::numbers::pi / 2.0) * kR / kSpeed;
        const Eigen::Vector2d start(-3.0, -2.0);
        if (t < t_turn) return Eigen::Vector3d(start.x() + kSpeed * t, start.y(), 0.0);
        const Eigen::Vector2d centre = start + Eigen::Vector2d(kSpeed * t_turn, kR);
        if (t < t_turn + turn_time) {
            const double a = kSpeed * (t - t_turn) / kR;
            return Eigen::Vector3d(centre.x() + kR * std::sin(a), centre.y() - kR * std::cos(a), a);
        }
        return Eigen::Vector3d(centre.x() + kR, centre.y() + kSpeed * (t - t_turn - turn_time), std::numbers::pi / 2.0);
    });
    add("accelerating to 3 m/s and braking at 3 m/s^2", [](double t) {
        // 1 s at rest, 1 s up to 3 m/s, 0.5 s at 3 m/s, 1 s down to rest.
        const auto x = [](double u) {
            if (u < 1.0) return 0.0;
            if (u < 2.0) return 1.5 * (u - 1.0) * (u - 1.0);
            if (u < 2.5) return 1.5 + 3.0 * (u - 2.0);
            if (u < 3.5) return 3.0 + 3.0 * (u - 2.5) - 1.5 * (u - 2.5) * (u - 2.5);
            return 4.5;
        };
        return Eigen::Vector3d(-3.0 + x(t), 0.5, 0.0);
    });
    return out;
}

}  // namespace rd::testkit
