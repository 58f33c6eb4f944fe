#pragma once
// The parts of the host configuration file the pipeline and the loop take.
#include "rd/config/host_config.hpp"
#include "rd/loop/host_loop.hpp"

namespace rd::loop {

[[nodiscard]] perception::PipelineConfig pipeline_config(const config::HostConfig& host);
[[nodiscard]] LoopConfig loop_config(const config::HostConfig& host);

}  // namespace rd::loop
