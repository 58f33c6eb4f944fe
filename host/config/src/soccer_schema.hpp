#pragma once
// The soccer module's tuning sections ([soccer.selection], [soccer.roles], ...).
#include <vector>

#include "rd/config/host_config.hpp"
#include "rd/config/schema.hpp"

namespace rd::config {

[[nodiscard]] std::vector<Section<HostConfig>> soccer_tuning_sections();

}  // namespace rd::config
