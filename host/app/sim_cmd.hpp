#pragma once
// `rd sim`: a whole match on this machine (the built-in simulator, host/sim).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rd/config/host_config.hpp"
#include "view_setup.hpp"

namespace rd::app {

struct SimOptions {
    double duration_s = 300.0;
    bool headless = false;
    std::optional<double> speed;  // default: 0 with --headless, else 1
    std::uint64_t seed = 1;
    int threads = 2;  // 2: the two teams' host loops side by side (the same match as on 1)
    std::string opponent = "scripted";
    std::string placement = "controller";  // controller | team
    std::optional<std::string> team;
    std::string json;
    std::string record;
    std::string field = "division-b";
    std::optional<int> robots;
    std::optional<std::string> playbook;
    int camera_columns = 2;
    int camera_rows = 2;
    double vision_rate_hz = 60.0;
    double vision_noise_m = 0.002;
    double vision_latency_s = 0.010;
    double vision_drop = 0.0;
    double radio_loss = 0.0;
    std::vector<std::string> publish_vision;
    std::vector<std::string> publish_referee;
    std::vector<std::string> cut_links;  // ID@SECONDS, our team
    double progress_every_s = 10.0;
    bool quiet = false;
    // Other teams' software: the control ports (grSim 20011, simulation protocol 10300-10302).
    bool control_ports = false;  // on by itself with --opponent external
    std::uint16_t grsim_port = 20011;
    std::uint16_t control_port = 10300;
    std::uint16_t blue_control_port = 10301;
    std::uint16_t yellow_control_port = 10302;
    std::uint16_t blue_status_port = 30011;  // grSim's robot status, to the grSim sender's address
    std::uint16_t yellow_status_port = 30012;
    ViewFlags view;  // without --headless the view is on; --view-address HOST:PORT
};

CLI::App* add_sim_command(CLI::App& app, SimOptions& options);
int run_sim(const SimOptions& options, config::HostConfig host);

}  // namespace rd::app
