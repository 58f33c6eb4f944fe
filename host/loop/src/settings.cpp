#include "rd/loop/settings.hpp"

namespace rd::loop {

perception::PipelineConfig pipeline_config(const config::HostConfig& host) {
    perception::PipelineConfig c;
    c.tracker = host.tracker;
    c.our_color = host.team.color;
    c.our_goal_on_positive_x = host.team.our_goal_on_positive_x;
    return c;
}

LoopConfig loop_config(const config::HostConfig& host) {
    LoopConfig c;
    c.radio_team_id = host.radio.team_id;
    c.tick_period_s = host.loop.tick_period_s;
    return c;
}

}  // namespace rd::loop
