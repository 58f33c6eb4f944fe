// rd: the RoboDragons host program.
#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "perception_cmds.hpp"
#include "plan_cmd.hpp"
#include "playbook_cmds.hpp"
#include "radio_cmds.hpp"
#include "rd/config/load.hpp"
#include "robot_cmd.hpp"
#include "sim_cmd.hpp"
#include "tournament_cmd.hpp"

namespace {

// The host configuration: built-in defaults, or the file given with --config.
std::optional<rd::config::HostConfig> host_config(const std::string& path) {
    if (path.empty()) return rd::config::HostConfig{};
    auto loaded = rd::config::load_host_config_file(path);
    if (loaded.ok()) return loaded.config;
    for (const auto& e : loaded.errors) fmt::print(stderr, "{}\n", e);
    fmt::print(stderr, "rd: {} error{} in {}\n", loaded.errors.size(), loaded.errors.size() == 1 ? "" : "s", path);
    return std::nullopt;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"rd - RoboDragons SSL host"};
    app.require_subcommand(1);
    std::string config_file;
    app.add_option("--config", config_file,
                   "Host configuration file (TOML; host/config/rd.toml documents every key). Default: built-in values");
    app.fallthrough();  // --config may come after the subcommand too

    rd::app::RadioCommands radio;
    rd::app::add_radio_commands(app, radio);

    const auto add_team = [](CLI::App* cmd, rd::app::TeamOptions& team) {
        cmd->add_option("--team", team.color, "Our team colour (overrides [team] color)")
            ->check(CLI::IsMember({"yellow", "blue"}));
        cmd->add_flag("--goal-positive-x", team.goal_positive_x, "Our goal is at +x (until the referee says)");
    };
    const auto add_soccer = [](CLI::App* cmd, rd::app::SoccerOptions& soccer) {
        cmd->add_flag("--soccer", soccer.enabled, "Run the controller on every tick and send its commands");
        cmd->add_option("--controller", soccer.controller,
                        "With --soccer: engine (the soccer module, default) or chase (a scripted stand-in, not soccer)")
            ->check(CLI::IsMember({"engine", "chase"}));
        cmd->add_option("--playbook", soccer.playbook, "The play book's folder (overrides [soccer] playbook)");
        cmd->add_option("--play", soccer.play,
                        "With --soccer: lock this play by name instead of choosing by requirement (overrides "
                        "[soccer] play)");
    };

    const auto add_view = [](CLI::App* cmd, rd::app::ViewFlags& view) {
        CLI::Option* flag = cmd->add_flag("--view", view.enabled,
                                          "Serve the web view (the field, plays, robots, settings); prints its URL");
        cmd->add_option("--view-address", view.address,
                        "With --view: HOST:PORT to listen on (default [view] address, 127.0.0.1:8080)")
            ->needs(flag);
        return flag;
    };

    rd::app::ReplayOptions replay;
    CLI::App* replay_cmd = app.add_subcommand("replay", "Run a recorded SSL log through the host loop");
    replay_cmd->add_option("FILE", replay.file, "SSL log file (gzip or plain)")->required();
    replay_cmd->add_flag("--realtime", replay.realtime,
                         "Pace records by their receive times (default: as fast as possible)");
    replay_cmd->add_flag("--print", replay.print, "Print one line per world snapshot");
    replay_cmd->add_flag("--json", replay.json, "Print every world snapshot as one JSON line (every field)");
    auto* seek =
        replay_cmd->add_option("--seek", replay.from_s, "Start SECONDS after the first record (uses the index)")
            ->check(CLI::NonNegativeNumber);
    replay_cmd->add_option("--from", replay.from_s, "Same as --seek")->check(CLI::NonNegativeNumber)->excludes(seek);
    replay_cmd->add_option("--to", replay.to_s, "Stop SECONDS after the first record")->check(CLI::NonNegativeNumber);
    add_team(replay_cmd, replay.team);
    add_soccer(replay_cmd, replay.soccer);
    CLI::Option* replay_view = add_view(replay_cmd, replay.view);
    replay_cmd->add_flag("--paused", replay.view.paused, "With --view: hold at the start until the page says play")
        ->needs(replay_view);

    rd::app::PerceiveOptions live;
    CLI::App* perceive =
        app.add_subcommand("perceive", "Receive SSL-Vision and the game controller live; optionally record");
    perceive->add_option("--vision-group", live.vision_group, "SSL-Vision multicast group");
    perceive->add_option("--vision-port", live.vision_port, "SSL-Vision port (simulators: 10020)");
    perceive->add_option("--referee-group", live.referee_group, "Game controller multicast group");
    perceive->add_option("--referee-port", live.referee_port, "Game controller port");
    perceive->add_option("--interface", live.interface_ip, "IPv4 address of the interface to join on");
    perceive->add_option("--record", live.record,
                         "Write every packet received, our command batches and telemetry too, to this SSL log "
                         "(gzip if it ends in .gz; indexed on exit)");
    perceive->add_option("--duration", live.duration_s, "Stop after this many seconds (0: Ctrl-C)")
        ->check(CLI::NonNegativeNumber);
    perceive->add_option("--radio", live.radio,
                         "Send the command batches to the robots and take their telemetry: tty:PATH[?baud=N], "
                         "usb:VID:PID[:SERIAL], udp:HOST:PORT, sim:ID[,ID...] (as rd bench; default: in process); or "
                         "another simulator's robots: grsim:[HOST[:PORT]][?team=yellow|blue] (grSim commands, "
                         "default 127.0.0.1:20011), simctl:[HOST[:PORT]] (SSL simulation protocol, 10301/10302)");
    add_team(perceive, live.team);
    add_soccer(perceive, live.soccer);
    add_view(perceive, live.view);

    CLI::App* config_cmd =
        app.add_subcommand("config", "Check the configuration (--config FILE) and print it, every key with its unit");

    CLI::App* playbook = rd::app::add_playbook_command(app);
    rd::app::RobotOptions robot;
    CLI::App* robot_cmd = rd::app::add_robot_command(app, robot);
    CLI::App* plan = rd::app::add_plan_command(app);
    rd::app::SimOptions sim;
    CLI::App* sim_cmd = rd::app::add_sim_command(app, sim);
    rd::app::TournamentOptions tournament;
    CLI::App* tournament_cmd = rd::app::add_tournament_command(app, tournament);

    CLI11_PARSE(app, argc, argv);
    const auto host = host_config(config_file);
    if (!host) return 1;
    // The radio team id: the configuration's unless --team says otherwise.
    rd::app::default_radio_team(radio, host->radio.team_id);
    if (robot_cmd->get_option("--team")->count() == 0) robot.desk.team = host->radio.team_id;
    if (const int code = rd::app::run_radio_commands(radio); code >= 0) return code;
    if (*replay_cmd) return rd::app::run_replay(replay, *host);
    if (*perceive) return rd::app::run_perceive(live, *host);
    if (*playbook) return rd::app::run_playbook_command(*playbook);
    if (*robot_cmd) return rd::app::run_robot(robot);
    if (*plan) return rd::app::run_plan_stdio();
    if (*sim_cmd) return rd::app::run_sim(sim, *host);
    if (*tournament_cmd) return rd::app::run_tournament(tournament);
    if (*config_cmd) fmt::print("{}", rd::config::format_host_config(*host));
    return 0;
}
