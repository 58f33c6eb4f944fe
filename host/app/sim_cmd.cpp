#include "sim_cmd.hpp"

#include <fmt/format.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <nlohmann/json.hpp>

#include "controllers.hpp"
#include "rd/log/log_writer.hpp"
#include "rd/loop/recorder.hpp"
#include "rd/sim/match.hpp"
#include "rd/sim/match_control.hpp"
#include "rd/sim/scripted_opponent.hpp"
#include "rd/view/view_link.hpp"

namespace rd::app {

namespace {

using sim::TeamColor;

constexpr auto kHoldPoll = std::chrono::milliseconds(100);  // a held match looks for Ctrl-C this often

volatile std::sig_atomic_t g_stop = 0;  // set by SIGINT (with the view); the only way a signal may talk to us
void on_sigint(int) { g_stop = 1; }

const char* color_name(TeamColor t) { return t == TeamColor::Yellow ? "yellow" : "blue"; }

nlohmann::ordered_json team_json(const sim::TeamStats& s) {
    nlohmann::ordered_json j;
    j["goals"] = s.goals;
    j["shots"] = s.shots;
    j["possession"] = std::round(s.possession * 1e4) / 1e4;
    j["passes"] = s.passes;
    j["intercepts_tried"] = s.intercepts_tried;
    j["intercepts_succeeded"] = s.intercepts_succeeded;
    j["fouls"] = s.fouls;
    j["failsafe_stops"] = s.failsafe_stops;
    j["kicks"] = s.kicks;
    j["stop_distance_violations"] = s.legality.stop_distance;
    j["stop_speed_violations"] = s.legality.stop_speed;
    j["defense_area_violations"] = s.legality.defense_area;
    j["foul_types"] = s.foul_types;
    j["placements"] = {
        {"tried", s.placements.tried},
        {"succeeded", s.placements.succeeded},
        {"failed", s.placements.failed},
        {"mean_time_s",
         s.placements.succeeded == 0 ? 0.0 : std::round(s.placements.time_s / s.placements.succeeded * 1e3) / 1e3}};
    return j;
}

std::optional<sim::LinkCut> parse_cut(const std::string& text, TeamColor ours) {
    const auto at = text.find('@');
    if (at == std::string::npos) return std::nullopt;
    try {
        sim::LinkCut c;
        c.team = ours;
        c.robot_id = static_cast<std::uint8_t>(std::stoi(text.substr(0, at)));
        c.at_s = std::stod(text.substr(at + 1));
        return c;
    } catch (const std::exception&) { return std::nullopt; }
}

void print_team(const char* name, const sim::TeamStats& s) {
    fmt::print(
        "{:<7} goals {:2}  shots {:3}  possession {:5.1f} %  passes {:3}  intercepts {:3}/{:<3}  fouls {:2}  "
        "failsafe stops {}  placements {}/{}\n",
        name, s.goals, s.shots, 100.0 * s.possession, s.passes, s.intercepts_succeeded, s.intercepts_tried, s.fouls,
        s.failsafe_stops, s.placements.succeeded, s.placements.tried);
}

}  // namespace

CLI::App* add_sim_command(CLI::App& app, SimOptions& o) {
    CLI::App* c = app.add_subcommand("sim", "Play a match in the built-in simulator (firmware-in-the-loop robots)");
    c->add_option("--duration", o.duration_s, "Simulated seconds of the match (both halves, half time, kickoffs)")
        ->check(CLI::Range(10.0, 36000.0));
    CLI::Option* headless = c->add_flag("--headless", o.headless, "No view; as fast as possible unless --speed");
    c->add_flag("--view", o.view.enabled, "Serve the web view (the default without --headless)")->excludes(headless);
    c->add_option("--view-address", o.view.address, "The view's HOST:PORT (overrides [view] address)")
        ->excludes(headless);
    c->add_option("--speed", o.speed, "Simulated seconds per wall second (0: as fast as possible)")
        ->check(CLI::NonNegativeNumber);
    c->add_option("--seed", o.seed, "Seed of every random thing in the match (same seed, same match)");
    c->add_option("--threads", o.threads,
                  "2 (the default): the two teams' host loops on two threads; 1: one thread. The same match either way")
        ->check(CLI::Range(1, 2));
    c->add_option("--opponent", o.opponent,
                  "playbook (our play book on the other side), scripted (chase and shoot) or external (another "
                  "team's software, through the control ports)")
        ->check(CLI::IsMember({"playbook", "scripted", "external"}));
    c->add_option("--placement", o.placement,
                  "controller (the game controller puts the ball at the designated position, as Division B "
                  "allows; the default) or team (a team that can place the ball places it)")
        ->check(CLI::IsMember({"team", "controller"}));
    c->add_option("--team", o.team, "Our colour (default [team] color)")->check(CLI::IsMember({"yellow", "blue"}));
    c->add_option("--json", o.json, "Write the result as JSON to this file");
    c->add_option("--record", o.record, "Write our team's SSL log (what rd replay reads; gzip if .gz)");
    c->add_option("--field", o.field, "division-b (6 a side), division-a (11), 2012 (5)")
        ->check(CLI::IsMember({"division-b", "division-a", "2012"}));
    c->add_option("--robots", o.robots, "Robots a side (default: the field's)")->check(CLI::Range(1, 8));
    c->add_option("--playbook", o.playbook, "The play book's folder (overrides [soccer] playbook)");
    c->add_option("--camera-columns", o.camera_columns, "Cameras along the field")->check(CLI::Range(1, 4));
    c->add_option("--camera-rows", o.camera_rows, "Cameras across the field")->check(CLI::Range(1, 4));
    c->add_option("--vision-rate", o.vision_rate_hz, "Camera frames per second")->check(CLI::Range(10.0, 200.0));
    c->add_option("--vision-noise", o.vision_noise_m, "Detection noise, standard deviation [m]")
        ->check(CLI::Range(0.0, 0.1));
    c->add_option("--vision-latency", o.vision_latency_s, "Capture to arrival at the host [s]")
        ->check(CLI::Range(0.001, 0.5));
    c->add_option("--vision-drop", o.vision_drop, "Probability a camera frame is lost")->check(CLI::Range(0.0, 0.9));
    c->add_option("--radio-loss", o.radio_loss, "Probability a radio packet is lost")->check(CLI::Range(0.0, 1.0));
    c->add_option("--publish-vision", o.publish_vision, "Also send vision to HOST:PORT (e.g. 224.5.23.2:10020)");
    c->add_option("--publish-referee", o.publish_referee, "Also send the referee to HOST:PORT (e.g. 224.5.23.1:11003)");
    c->add_option("--cut-link", o.cut_links, "ID@SECONDS: cut our robot ID's radio link then (repeatable)");
    c->add_option("--progress-every", o.progress_every_s, "Simulated seconds between progress lines")
        ->check(CLI::PositiveNumber);
    c->add_flag("--quiet", o.quiet, "No progress lines");
    c->add_flag("--control-ports", o.control_ports,
                "Listen for grSim commands and the SSL simulation protocol (on with --opponent external)");
    c->add_option("--grsim-port", o.grsim_port, "grSim commands and replacement (UDP; 0: any free port)");
    c->add_option("--control-port", o.control_port, "Simulation protocol's SimulatorCommand (UDP; 0: any free)");
    c->add_option("--blue-control-port", o.blue_control_port, "Simulation protocol's RobotControl for blue (UDP)");
    c->add_option("--yellow-control-port", o.yellow_control_port, "... for yellow (UDP)");
    c->add_option("--blue-status-port", o.blue_status_port,
                  "Where grSim's robot status of blue goes, on the grSim sender's address (UDP)");
    c->add_option("--yellow-status-port", o.yellow_status_port, "... of yellow (UDP)");
    return c;
}

int run_sim(const SimOptions& o, config::HostConfig host) {
    auto field = sim::field_preset(o.field);
    if (!field) return 2;
    if (o.robots) field->robots_per_team = static_cast<std::size_t>(*o.robots);
    if (o.playbook) host.soccer.playbook = *o.playbook;
    const TeamColor ours = o.team ? (*o.team == "blue" ? TeamColor::Blue : TeamColor::Yellow) : host.team.color;
    const TeamColor theirs = ours == TeamColor::Yellow ? TeamColor::Blue : TeamColor::Yellow;

    sim::MatchConfig mc;
    mc.world.field = *field;
    mc.world.seed = o.seed;
    mc.world.radio_loss = o.radio_loss;
    mc.vision.camera_columns = o.camera_columns;
    mc.vision.camera_rows = o.camera_rows;
    mc.vision.frame_rate_hz = o.vision_rate_hz;
    mc.vision.position_noise_m = o.vision_noise_m;
    mc.vision.latency_s = o.vision_latency_s;
    mc.vision.processing_s = std::min(0.004, o.vision_latency_s);
    mc.vision.frame_drop_probability = o.vision_drop;
    mc.game = sim::game_for_duration(o.duration_s);
    mc.game.names[static_cast<std::size_t>(ours)] = "RoboDragons";
    mc.game.names[static_cast<std::size_t>(theirs)] =
        o.opponent == "playbook" ? "RoboDragons (mirror)" : (o.opponent == "external" ? "external" : "scripted");
    // With --placement team the play book (and another team's software) places the ball; the
    // scripted opponent cannot.
    const bool teams_place = o.placement == "team";
    mc.game.can_place_ball[static_cast<std::size_t>(ours)] = teams_place;
    mc.game.can_place_ball[static_cast<std::size_t>(theirs)] = teams_place && o.opponent != "scripted";
    mc.duration_s = o.duration_s;
    mc.parallel_teams = o.threads > 1;
    const bool external = o.opponent == "external";
    // Another team's software lives in real time: paced, and on the league's simulation addresses.
    mc.speed = o.speed ? *o.speed : (o.headless && !external ? 0.0 : 1.0);
    mc.publish_vision = o.publish_vision;
    mc.publish_referee = o.publish_referee;
    if (external) {
        mc.external[static_cast<std::size_t>(theirs)] = true;
        if (mc.publish_vision.empty()) mc.publish_vision.push_back("224.5.23.2:10020");
        if (mc.publish_referee.empty()) mc.publish_referee.push_back("224.5.23.1:11003");
        mc.game.names[static_cast<std::size_t>(theirs)] = "external";
    }
    if (external || o.control_ports) {
        mc.control_ports = sim::ControlPortsConfig{"0.0.0.0", o.grsim_port, o.control_port, o.blue_control_port,
                                                   o.yellow_control_port};
        mc.control_ports->grsim_status_blue = o.blue_status_port;
        mc.control_ports->grsim_status_yellow = o.yellow_status_port;
    }
    mc.progress_every_s = o.progress_every_s;
    for (const auto& text : o.cut_links) {
        const auto c = parse_cut(text, ours);
        if (!c) {
            fmt::print(stderr, "rd sim: --cut-link {}: expected ID@SECONDS\n", text);
            return 2;
        }
        mc.cuts.push_back(*c);
    }

    // Our robots answer to [radio] team_id (so rd replay of the recording takes their
    // telemetry), the opponent's to the next id.
    mc.world.radio_team_id[static_cast<std::size_t>(ours)] = host.radio.team_id;
    mc.world.radio_team_id[static_cast<std::size_t>(theirs)] =
        static_cast<std::uint8_t>(host.radio.team_id == 255 ? 254 : host.radio.team_id + 1);

    std::optional<loop::DirectRecorder> recorder;
    if (!o.record.empty()) {
        auto w = log::LogWriter::create(o.record);
        if (!w) {
            fmt::print(stderr, "rd sim: {}\n", w.message());
            return 1;
        }
        recorder.emplace(std::move(w.value()));
    }
    // The view watches our team: its loop publishes into `store`; the link is made once the
    // match exists (it needs our pipeline), so the hooks forward to it then.
    std::unique_ptr<view::ViewServer> server;
    if (!o.headless && !(server = start_view(ViewFlags{true, o.view.address, false}, host, "sim"))) return 1;
    world::WorldStore store;
    std::optional<view::ViewLink> link;
    loop::LoopHooks link_hooks;
    // The page's pause, step, speed and placements; Ctrl-C ends the match with its result so far.
    std::optional<sim::MatchControl> control;
    const auto apply_page = [&] {
        if (link) link->apply_requests();
        if (g_stop != 0 && control) control->stop();
    };
    if (server) {
        control.emplace(*field, mc.speed, [&] {
            server->wait_for_request(kHoldPoll);
            apply_page();
        });
    }
    ControllerHandles handles;
    std::array<sim::TeamSetup, 2> setups;
    for (const TeamColor team : {TeamColor::Yellow, TeamColor::Blue}) {
        sim::TeamSetup& s = setups[static_cast<std::size_t>(team)];
        s.host = host;
        s.host.team.color = team;
        // Blue starts on the -x half (blue_team_on_positive_half false until half time).
        s.host.team.our_goal_on_positive_x = team == TeamColor::Yellow;
        s.host.radio.team_id = mc.world.radio_team_id[static_cast<std::size_t>(team)];
        std::string error;
        if (team != ours && external) continue;
        if (team == ours || o.opponent == "playbook") {
            s.controller = make_controller("engine", s.host, error, team == ours ? &handles : nullptr);
        } else {
            s.controller = std::make_unique<sim::ScriptedOpponent>();
        }
        if (!s.controller) {
            fmt::print(stderr, "rd sim: {}\n", error);
            return 2;
        }
        if (team == ours && recorder) s.recorder = &*recorder;
        if (team == ours && server) {
            s.store = &store;
            s.hooks.on_snapshot = [&](const world::Snapshot& snap) {
                if (link_hooks.on_snapshot) link_hooks.on_snapshot(snap);
            };
            s.hooks.on_tick = [&](const world::Snapshot& snap, const soccer::Decision& d, const loop::CommandBatch& b) {
                if (link_hooks.on_tick) link_hooks.on_tick(snap, d, b);
            };
            s.between_packets = apply_page;
        }
    }
    auto match = sim::Match::create(mc, std::move(setups), ours);
    if (!match) {
        fmt::print(stderr, "rd sim: {}\n", match.message());
        return 1;
    }
    if (server) {
        // Our colour, robot count and play lock from the page, and the simulator's controls.
        link.emplace(
            *server, "sim",
            view::ViewTargets{&match.value()->pipeline(ours), handles.engine, nullptr, handles.plays, &*control},
            store);
        link->set_timeline(static_cast<std::int64_t>(sim::kEpoch_s) * 1'000'000'000, o.duration_s);
        link_hooks = link->hooks();
        std::signal(SIGINT, on_sigint);
    }
    sim::ControlPorts* ports = match.value()->control_ports();
    if (ports) {
        using P = sim::ControlPort;
        fmt::print(stderr,
                   "rd sim: listening on UDP {} (grSim), {} (simulator control), {} (blue robot control), {} (yellow)"
                   "{}\n",
                   ports->port(P::Grsim), ports->port(P::Simulator), ports->port(P::Blue), ports->port(P::Yellow),
                   external ? fmt::format("; {} is external", color_name(theirs)) : "");
    }
    auto progress = [&](const sim::Progress& p) {
        if (o.quiet) return;
        if (ports)
            if (const auto notice = ports->take_notice()) fmt::print(stderr, "control ports: {}\n", *notice);
        fmt::print(stderr, "t {:7.1f} s  yellow {} : {} blue  {} / {}  {:.1f}x real time\n", p.t_s, p.yellow, p.blue,
                   referee::name(p.stage), referee::name(p.command), p.wall_s > 0.0 ? p.t_s / p.wall_s : 0.0);
    };
    auto result = match.value()->run(progress, control ? &*control : nullptr);
    if (!result) {
        fmt::print(stderr, "rd sim: {}\n", result.message());
        return 1;
    }
    if (recorder) {
        if (auto r = recorder->close(); !r) {
            fmt::print(stderr, "rd sim: recording: {}\n", r.message());
            return 1;
        }
    }
    const sim::MatchResult& r = result.value();
    const auto& y = r.teams[0];
    const auto& b = r.teams[1];
    fmt::print("final score: yellow {} : {} blue  (ours: {}, opponent: {})\n", y.goals, b.goals, color_name(ours),
               o.opponent);
    print_team("yellow", y);
    print_team("blue", b);
    fmt::print("simulated {:.1f} s in {:.1f} s wall: {:.1f}x real time\n", r.simulated_s, r.wall_s,
               r.wall_s > 0.0 ? r.simulated_s / r.wall_s : 0.0);
    const auto& l = r.latency;
    fmt::print(
        "latency (ours, {} samples): capture -> host {:.1f} ms, host -> robot decoded {:.1f} ms, capture -> wheels "
        "{:.1f} ms (p95 {:.1f}); host compute {:.0f} us per frame (both teams, wall)\n",
        l.samples, l.mean.capture_to_host_ms, l.mean.host_to_robot_ms, l.mean.to_wheels_ms, l.to_wheels_p95_ms,
        l.host_wall_us_per_frame);
    if (ports) {
        fmt::print(
            "control ports: {} grSim packets, {} robot controls, {} simulator commands, {} malformed; {} robot "
            "commands, {} teleports, {} refused\n",
            r.control.grsim_packets, r.control.robot_controls, r.control.simulator_commands, r.control.malformed,
            r.remote.commands, r.remote.teleports, r.remote.refused);
    }
    for (const auto& c : r.cuts) {
        fmt::print("link cut: robot {} at {:.2f} s ({:.2f} m/s): failsafe after {} ({:.2f} m/s), stopped after {}\n",
                   c.cut.robot_id, c.cut.at_s, c.speed_at_cut_mps,
                   c.failsafe_after_s ? fmt::format("{:.3f} s", *c.failsafe_after_s) : "never", c.speed_at_failsafe_mps,
                   c.stopped_after_s ? fmt::format("{:.3f} s", *c.stopped_after_s) : "never");
    }
    if (!o.json.empty()) {
        nlohmann::ordered_json j;
        j["seed"] = o.seed;
        j["duration_s"] = o.duration_s;
        j["blue"] = team_json(b);
        j["yellow"] = team_json(y);
        j["ours"] = color_name(ours);
        j["opponent"] = o.opponent;
        j["field"] = o.field;
        j["robots_per_team"] = field->robots_per_team;
        j["winner"] = y.goals == b.goals ? "draw" : (y.goals > b.goals ? "yellow" : "blue");
        j["simulated_s"] = std::round(r.simulated_s * 1e3) / 1e3;
        j["latency_ms"] = {{"samples", l.samples},
                           {"capture_to_host", std::round(l.mean.capture_to_host_ms * 1e3) / 1e3},
                           {"host_to_robot", std::round(l.mean.host_to_robot_ms * 1e3) / 1e3},
                           {"capture_to_wheels", std::round(l.mean.to_wheels_ms * 1e3) / 1e3},
                           {"capture_to_wheels_p95", std::round(l.to_wheels_p95_ms * 1e3) / 1e3}};
        nlohmann::ordered_json cuts = nlohmann::ordered_json::array();
        for (const auto& c : r.cuts) {
            nlohmann::ordered_json cj;
            cj["robot"] = c.cut.robot_id;
            cj["at_s"] = c.cut.at_s;
            cj["speed_at_cut_mps"] = std::round(c.speed_at_cut_mps * 1e3) / 1e3;
            cj["speed_at_failsafe_mps"] = std::round(c.speed_at_failsafe_mps * 1e3) / 1e3;
            cj["setpoint_at_failsafe_mps"] = std::round(c.setpoint_at_failsafe_mps * 1e3) / 1e3;
            cj["failsafe_after_s"] = c.failsafe_after_s ? nlohmann::ordered_json(*c.failsafe_after_s) : nullptr;
            cj["setpoint_zero_after_s"] =
                c.setpoint_zero_after_s ? nlohmann::ordered_json(*c.setpoint_zero_after_s) : nullptr;
            cj["stopped_after_s"] = c.stopped_after_s ? nlohmann::ordered_json(*c.stopped_after_s) : nullptr;
            cuts.push_back(cj);
        }
        j["link_cuts"] = cuts;
        j["command_digest"] = fmt::format("{:016x}", r.command_digest[static_cast<std::size_t>(ours)]);
        std::ofstream f(o.json);
        f << j.dump(2) << "\n";
        if (!f) {
            fmt::print(stderr, "rd sim: cannot write {}\n", o.json);
            return 1;
        }
    }
    return 0;
}

}  // namespace rd::app
