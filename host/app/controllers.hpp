#pragma once
// The controllers `--soccer --controller NAME` runs:
//   engine  the soccer module (host/soccer's Engine on the play book of [soccer] playbook)
//   chase   a scripted stand-in, not soccer: every robot drives at the ball and kicks
#include <memory>
#include <string>
#include <string_view>

#include "rd/config/host_config.hpp"
#include "rd/soccer/decision.hpp"

namespace rd::app {

// Null, with `error` set (every error of the play book, one a line), when it cannot be made.
[[nodiscard]] std::unique_ptr<soccer::Controller> make_controller(std::string_view name, const config::HostConfig& host,
                                                                  std::string& error);

}  // namespace rd::app
