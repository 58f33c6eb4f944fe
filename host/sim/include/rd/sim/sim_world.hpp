#pragma once
// The simulated field with its robots: Bullet's bodies (physics.hpp) and, per team, the
// robots of issue 6 (boards/sim: the firmware on its physical model) on that team's own
// radio channel behind a host modem. One millisecond at a time:
//   1. every robot is told its body's velocity and where the ball is (its IR beams);
//   2. each team's fleet ticks (the air, then every robot's hardware and firmware tick);
//   3. the wheels' pushes, the dribblers' holds and the kicks go into the physics;
//   4. the physics steps.
// The host reaches a team's robots through host_port(team): the serial port of that
// team's host modem (the Futaba protocol, as on the real field).
#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "rd/sim/physics.hpp"
#include "rd/vision/types.hpp"
#include "sim_fleet.hpp"

namespace rd::sim {

using vision::TeamColor;

struct WorldConfig {
    FieldConfig field{};
    BallParams ball{};
    std::uint64_t seed = 1;
    std::array<std::uint8_t, 2> radio_team_id{2, 1};  // by TeamColor: yellow, blue
    std::uint32_t baud = 115200;
    double radio_loss = 0.0;  // probability a packet is lost on the air
};

struct KickRecord {
    std::int64_t at_ns = 0;
    TeamColor team = TeamColor::Yellow;
    std::uint8_t robot_id = 0;
    bool chip = false;
    double speed_mps = 0.0;
    Eigen::Vector3d velocity_mps{0.0, 0.0, 0.0};
};

class SimWorld {
   public:
    explicit SimWorld(const WorldConfig& config);
    SimWorld(const SimWorld&) = delete;
    SimWorld& operator=(const SimWorld&) = delete;

    void power_on();
    void step_ms();

    [[nodiscard]] std::int64_t now_ns() const { return now_ns_; }
    [[nodiscard]] std::size_t robots_per_team() const { return config_.field.robots_per_team; }
    [[nodiscard]] simboard::DtePort& host_port(TeamColor team) { return *host_modem_[index(team)]; }
    [[nodiscard]] simboard::SimRobot& robot(TeamColor team, std::size_t id) { return *robots_[index(team)][id]; }
    [[nodiscard]] const simboard::SimRobot& robot(TeamColor team, std::size_t id) const {
        return *robots_[index(team)][id];
    }
    [[nodiscard]] PlanarState robot_state(TeamColor team, std::size_t id) const {
        return physics_.robot(body(team, id));
    }
    void place_robot(TeamColor team, std::size_t id, const Eigen::Vector2d& pos_m, double theta_rad) {
        physics_.place_robot(body(team, id), pos_m, theta_rad);
    }
    // World frame.
    void set_robot_velocity(TeamColor team, std::size_t id, const Eigen::Vector2d& vel_mps, double omega_radps) {
        physics_.set_robot_velocity(body(team, id), vel_mps, omega_radps);
    }
    // Cuts robot `id`'s radio link (its modem out of range) or restores it.
    void set_link_cut(TeamColor team, std::size_t id, bool cut);
    // The ball put somewhere by an operator (the view, a grSim replacement, a simulation
    // protocol teleport), not by the game: the game controller takes where it lies as the
    // spot of the set play to come, as a referee would, instead of putting it back.
    void teleport_ball(const Eigen::Vector3d& pos_m, const Eigen::Vector3d& vel_mps, bool rolling = false) {
        physics_.place_ball(pos_m, vel_mps, rolling);
        teleported_ball_ = true;
    }
    [[nodiscard]] bool take_ball_teleported() { return std::exchange(teleported_ball_, false); }
    [[nodiscard]] Physics& physics() { return physics_; }
    [[nodiscard]] const Physics& physics() const { return physics_; }
    // The kicks with a ball since the last call, into `out` (what it held is dropped).
    void take_kicks(std::vector<KickRecord>& out);
    // Robot whose dribbler holds the ball now, if any.
    [[nodiscard]] bool holding(TeamColor team, std::size_t id) const { return holding_[body(team, id)] != 0; }
    [[nodiscard]] const WorldConfig& config() const { return config_; }

   private:
    [[nodiscard]] static std::size_t index(TeamColor t) { return static_cast<std::size_t>(t); }
    [[nodiscard]] std::size_t body(TeamColor t, std::size_t id) const {
        return index(t) * config_.field.robots_per_team + id;
    }
    void sense(TeamColor team, std::size_t id);
    void act(TeamColor team, std::size_t id);

    WorldConfig config_;
    Physics physics_;
    std::array<std::unique_ptr<simboard::SimFleet>, 2> fleets_;
    std::array<simboard::FutabaModemModel*, 2> host_modem_{};
    std::array<std::vector<simboard::SimRobot*>, 2> robots_;
    std::array<std::vector<simboard::BodyVelocity>, 2> bodies_;
    std::vector<std::uint8_t> holding_;
    std::vector<KickRecord> kicks_;
    bool teleported_ball_ = false;
    std::int64_t now_ns_ = 0;
};

}  // namespace rd::sim
