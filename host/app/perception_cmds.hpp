#pragma once
// `rd replay` and `rd perceive`: the host loop from a log file, or live from SSL-Vision
// and the game controller (optionally recording an SSL log, our commands and telemetry
// included), with the controller when --soccer is given, over the radio with --radio.
#include <cstdint>
#include <optional>
#include <string>

#include "rd/config/host_config.hpp"

namespace rd::app {

// Command-line values that override the configuration file when given.
struct TeamOptions {
    std::optional<std::string> color;  // "yellow" | "blue"
    bool goal_positive_x = false;      // set: our goal at +x until the referee says
};

struct SoccerOptions {
    bool enabled = false;                 // --soccer: run the controller, send commands
    std::string controller = "engine";    // see controllers.hpp
    std::optional<std::string> playbook;  // overrides [soccer] playbook
    std::optional<std::string> play;      // overrides [soccer] play
};

struct ReplayOptions {
    std::string file;
    bool realtime = false;  // pace records by their receive times
    bool print = false;     // one line per snapshot
    bool json = false;      // one JSON line per snapshot (every field)
    // Seconds after the first record: start at from_s (--seek and --from), stop before
    // to_s. Found through the log's index when it has one (plain files).
    std::optional<double> from_s;
    std::optional<double> to_s;
    TeamOptions team;
    SoccerOptions soccer;
};

struct PerceiveOptions {
    std::optional<std::string> vision_group;
    std::optional<std::uint16_t> vision_port;
    std::optional<std::string> referee_group;
    std::optional<std::uint16_t> referee_port;
    std::optional<std::string> interface_ip;
    std::string record;       // SSL log to write (gzip if it ends in .gz); empty: none
    double duration_s = 0.0;  // 0: until interrupted
    std::string radio;        // --radio URI: batches to the robots, their telemetry back; empty: in process
    TeamOptions team;
    SoccerOptions soccer;
};

void apply(const SoccerOptions& soccer, config::HostConfig& host);
void apply(const TeamOptions& team, config::HostConfig& host);
void apply(const PerceiveOptions& options, config::HostConfig& host);

// Exit codes: 0 ok (also for a log cut short: what it holds is replayed and summarised),
// 1 input error (message on stderr; a damaged log is summarised up to the damage),
// 2 no such controller, 3 (replay) the controller's commands differ from the batches
// recorded in the log.
int run_replay(const ReplayOptions& options, config::HostConfig host);
int run_perceive(const PerceiveOptions& options, config::HostConfig host);

}  // namespace rd::app
