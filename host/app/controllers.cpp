#include "controllers.hpp"

#include <algorithm>

#include "rd/loop/chase_controller.hpp"
#include "rd/soccer/engine.hpp"

namespace rd::app {

namespace {

// The engine with the play book it plays from (which must outlive it).
class EngineController final : public soccer::Controller {
   public:
    EngineController(soccer::Playbook book, const soccer::SoccerConfig& config)
        : book_(std::move(book)), engine_(book_, config) {}
    [[nodiscard]] soccer::Decision tick(const world::Snapshot& snapshot) override { return engine_.tick(snapshot); }
    [[nodiscard]] soccer::Engine& engine() { return engine_; }

   private:
    soccer::Playbook book_;
    soccer::Engine engine_;
};

}  // namespace

soccer::SoccerConfig soccer_config(const config::HostConfig& host) {
    soccer::SoccerConfig c;
    c.selection = host.soccer_tuning.selection;
    c.assignment = host.soccer_tuning.roles;
    c.skills = host.soccer_tuning.skills;
    c.rules = host.soccer_tuning.rules;
    c.possession = host.soccer_tuning.possession;
    c.robot.limits = {host.robot.v_max_mps, host.robot.accel_mps2, host.robot.decel_mps2};
    c.robot.angular = {host.robot.omega_max_radps, host.robot.alpha_radps2};
    c.robot.max_kick_speed_mps = host.robot.kick_max_mps;
    c.robot.max_chip_speed_mps = host.robot.chip_max_mps;
    c.robot.max_dribbler_radps = host.robot.dribbler_max_radps;
    if (host.loop.tick_period_s > 0.0) c.robot.period_s = host.loop.tick_period_s;
    c.max_robots = static_cast<std::size_t>(host.soccer.max_robots);
    return c;
}

std::unique_ptr<soccer::Controller> make_controller(std::string_view name, const config::HostConfig& host,
                                                    std::string& error) {
    if (name == "chase") {
        loop::ChaseConfig c;
        c.v_max_mps = std::min(c.v_max_mps, host.robot.v_max_mps);
        c.omega_max_radps = std::min(c.omega_max_radps, host.robot.omega_max_radps);
        c.kick_speed_mps = std::min(c.kick_speed_mps, host.robot.kick_max_mps);
        return std::make_unique<loop::ChaseController>(c);
    }
    if (name == "engine") {
        soccer::Playbook book = soccer::load_playbook(host.soccer.playbook);
        // A play file with a mistake is not played quietly without: say so and stop.
        for (const auto& e : book.errors) error += (error.empty() ? "" : "\n") + e.to_string();
        if (!error.empty()) return nullptr;
        auto controller = std::make_unique<EngineController>(std::move(book), soccer_config(host));
        if (!host.soccer.play.empty()) {
            if (auto locked = controller->engine().force_play(host.soccer.play); !locked) {
                error = locked.message();
                return nullptr;
            }
        }
        return controller;
    }
    error = "no controller named '" + std::string(name) + "' (engine, chase)";
    return nullptr;
}

}  // namespace rd::app
