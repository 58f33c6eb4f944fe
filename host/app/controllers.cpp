#include "controllers.hpp"

#include <algorithm>

#include "rd/loop/chase_controller.hpp"
#include "rd/soccer/engine.hpp"

namespace rd::app {

namespace {

// The engine with the play book it plays from (which must outlive it).
class EngineController final : public soccer::Controller {
   public:
    EngineController(soccer::Playbook book, std::size_t max_robots) : book_(std::move(book)), engine_(book_, {}) {
        engine_.set_max_robots(max_robots);
    }
    [[nodiscard]] soccer::Decision tick(const world::Snapshot& snapshot) override { return engine_.tick(snapshot); }

   private:
    soccer::Playbook book_;
    soccer::Engine engine_;
};

}  // namespace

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
        return std::make_unique<EngineController>(std::move(book), static_cast<std::size_t>(host.soccer.max_robots));
    }
    error = "no controller named '" + std::string(name) + "' (engine, chase)";
    return nullptr;
}

}  // namespace rd::app
