#pragma once
// The controllers `--soccer --controller NAME` runs:
//   engine  the soccer module (host/soccer's Engine on the play book of [soccer] playbook)
//   chase   a scripted stand-in, not soccer: every robot drives at the ball and kicks
#include <memory>
#include <string>
#include <string_view>

#include "rd/config/host_config.hpp"
#include "rd/soccer/decision.hpp"
#include "rd/soccer/engine.hpp"

namespace rd::app {

// The soccer module's configuration from the host's: [soccer.*] tuning, [robot] abilities,
// [loop] tick period, [soccer] max_robots.
[[nodiscard]] soccer::SoccerConfig soccer_config(const config::HostConfig& host);

// Null, with `error` set when it cannot be made: every error of the play book, one a
// line, or a [soccer] play the book does not have.
[[nodiscard]] std::unique_ptr<soccer::Controller> make_controller(std::string_view name, const config::HostConfig& host,
                                                                  std::string& error);

}  // namespace rd::app
