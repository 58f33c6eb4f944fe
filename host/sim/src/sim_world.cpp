#include "rd/sim/sim_world.hpp"

#include <algorithm>
#include <cmath>

namespace rd::sim {

namespace {

Eigen::Vector2d rotate(const Eigen::Vector2d& v, double c, double s) {
    return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace

SimWorld::SimWorld(const WorldConfig& config)
    : config_(config), physics_(config.field, 2 * config.field.robots_per_team, RobotBody{}, config.ball) {
    for (const TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
        const std::size_t t = index(team);
        simboard::AirParams air;
        air.seed = config.seed * 7919u + t;
        air.loss_probability = static_cast<float>(config.radio_loss);
        fleets_[t] = std::make_unique<simboard::SimFleet>(air);
        simboard::ModemParams host{};
        host.address = 0;
        host.baud = config.baud;
        host_modem_[t] = &fleets_[t]->add_host_modem(host);
        for (std::size_t id = 0; id < config.field.robots_per_team; ++id) {
            simboard::SimRobotConfig c{};
            c.team_id = config.radio_team_id[t];
            c.robot_id = static_cast<std::uint8_t>(id);
            c.modem.address = static_cast<std::uint16_t>(1 + id);
            c.modem.baud = config.baud;
            c.host_address = 0;
            c.seed = config.seed * 1000u + t * 100u + id;
            robots_[t].push_back(&fleets_[t]->add_robot(c));
        }
        bodies_[t].resize(config.field.robots_per_team);
    }
    holding_.assign(2 * config.field.robots_per_team, 0);
    kicks_.reserve(16);
}

void SimWorld::power_on() {
    for (auto& f : fleets_) f->power_on();
}

void SimWorld::set_link_cut(TeamColor team, std::size_t id, bool cut) {
    fleets_[index(team)]->air().set_out_of_range(robot(team, id).modem(), cut);
}

void SimWorld::sense(TeamColor team, std::size_t id) {
    const PlanarState& s = physics_.robot(body(team, id));
    const double c = physics_.robot_heading(body(team, id)).x();
    const double sn = physics_.robot_heading(body(team, id)).y();
    bodies_[index(team)][id] = {static_cast<float>(c * s.vel_mps.x() + sn * s.vel_mps.y()),
                                static_cast<float>(-sn * s.vel_mps.x() + c * s.vel_mps.y()),
                                static_cast<float>(s.omega_radps)};
    const BallState ball = physics_.ball();
    const Eigen::Vector2d d = ball.pos_m.head<2>() - s.pos_m;
    simboard::BallPlacement placement;
    // The IR beams sit low: a ball in the air above them is not seen.
    placement.present = ball.pos_m.z() < physics_.ball_params().radius_m + 0.02;
    placement.x_m = static_cast<float>(c * d.x() + sn * d.y());
    placement.y_m = static_cast<float>(-sn * d.x() + c * d.y());
    robots_[index(team)][id]->place_ball(placement);
}

void SimWorld::act(TeamColor team, std::size_t id) {
    simboard::SimRobot& r = *robots_[index(team)][id];
    const PlanarState& s = physics_.robot(body(team, id));
    const double c = physics_.robot_heading(body(team, id)).x();  // the body has not moved since it was sensed
    const double sn = physics_.robot_heading(body(team, id)).y();
    const simboard::DriveForces& f = r.drive_forces();
    physics_.push_robot(body(team, id), rotate({f.fx_N, f.fy_N}, c, sn), f.torque_Nm);
    const bool holding = r.dribbler().holding;
    holding_[body(team, id)] = holding ? 1 : 0;
    if (holding) {
        const simboard::BallPlacement mouth = simboard::ball_in_mouth(std::clamp(r.ball().y_m, -0.02f, 0.02f));
        physics_.hold_ball(body(team, id), s.pos_m + rotate({mouth.x_m, mouth.y_m}, c, sn));
    }
    for (const simboard::KickEvent& k : r.kicks()) {
        if (!k.ball || k.speed_mps <= 0.0f) continue;
        const double along = k.speed_mps * std::cos(k.angle_rad);
        const Eigen::Vector2d v = rotate({along, 0.0}, c, sn) + s.vel_mps;
        const Eigen::Vector3d launch(v.x(), v.y(), k.speed_mps * std::sin(k.angle_rad));
        physics_.kick_ball(launch);
        kicks_.push_back({now_ns_, team, static_cast<std::uint8_t>(id), k.angle_rad > 0.01f, k.speed_mps, launch});
    }
    r.clear_kicks();
}

void SimWorld::step_ms() {
    now_ns_ += simboard::kTickNs;
    for (const TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
        for (std::size_t id = 0; id < robots_per_team(); ++id) sense(team, id);
        fleets_[index(team)]->tick(bodies_[index(team)]);
        for (std::size_t id = 0; id < robots_per_team(); ++id) act(team, id);
    }
    physics_.step(1e-3);
}

void SimWorld::take_kicks(std::vector<KickRecord>& out) {
    out.clear();
    out.swap(kicks_);  // each keeps its buffer: no allocation a millisecond
}

}  // namespace rd::sim
