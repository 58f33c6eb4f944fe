#include "robot_cmd.hpp"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>

namespace rd::app {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) { g_stop.store(true); }

std::string default_flash_dir() {
    if (const char* state = std::getenv("XDG_STATE_HOME"); state != nullptr && *state != '\0')
        return (std::filesystem::path(state) / "rd" / "robots").string();
    if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
        return (std::filesystem::path(home) / ".local" / "state" / "rd" / "robots").string();
    return "rd-robots";
}

}  // namespace

CLI::App* add_robot_command(CLI::App& app, RobotOptions& o) {
    CLI::App* cmd = app.add_subcommand(
        "robot", "Run simulated robots (the firmware on a physical model) behind a simulated modem on a pty or UDP");
    auto& d = o.desk;
    cmd->add_option("--id", d.ids, "Robot id (repeatable: one robot each)")->check(CLI::Range(0, 15))->required();
    cmd->add_option("--team", d.team, "Team id the robots answer to (default: [radio] team_id)")
        ->check(CLI::Range(0, 255));
    cmd->add_option("--udp", o.udp_port,
                    "Serve the host modem's serial port on this UDP port instead of a pty (0: any)")
        ->check(CLI::Range(0, 65535));
    cmd->add_option("--udp-address", o.udp_address, "Address the UDP port is bound to");
    cmd->add_option("--baud", d.baud, "Baud rate of every modem's serial port (8N1)")->check(CLI::Range(1200, 1000000));
    cmd->add_option("--host-address", d.host_address, "Radio address of the host's modem")->check(CLI::Range(0, 254));
    cmd->add_option("--address-base", d.address_base, "Robot N's modem has radio address BASE + N")
        ->check(CLI::Range(0, 239));
    cmd->add_option("--retransmissions", d.retransmissions,
                    "Modems' retransmission count (unicast retries, broadcast repeats)")
        ->check(CLI::Range(0, 20));
    cmd->add_option("--flash-dir", d.flash_dir,
                    "Folder of the robots' parameter flash files (default: " + default_flash_dir() + ")");
    cmd->add_flag("--no-flash-file", o.keep_in_ram, "Keep parameters in RAM only (forgotten at exit)");
    cmd->add_option("--speed", d.speed, "Model seconds per wall second (0: as fast as possible)")
        ->check(CLI::Range(0.0, 1000.0));
    cmd->add_option("--duration", d.duration_s, "Stop after this much model time in seconds (0: at Ctrl-C)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--seed", d.seed, "Seed of every random thing (sensor noise, the channel)");
    cmd->add_option("--floor-friction", d.floor_friction, "Friction coefficient of the wheels on the floor")
        ->check(CLI::Range(0.05, 3.0));
    cmd->add_option("--battery", d.battery_V, "Battery open-circuit voltage")->check(CLI::Range(10.0, 17.0));
    cmd->add_option("--loss", d.loss, "Probability that a packet copy is lost on the air")->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--byte-error", d.byte_error, "Probability that a byte on the air is corrupted")
        ->check(CLI::Range(0.0, 1.0));
    cmd->add_option("--fault", o.faults,
                    "Inject a fault: NAME[=VALUE][@ROBOT], NAME one of ir-emitter-dead, booster-not-charging, "
                    "motor-stalled, link-noise, booster-hot, battery-low, flash-power-cut (repeatable)");
    cmd->add_flag("--ball-in-mouth", d.ball_in_mouth, "Every robot holds a ball; a kicked one is back after 1 s");
    cmd->add_option("--status-every", d.status_every_s, "Print each robot's state every this many seconds (0: never)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_flag("--quiet", d.quiet, "Print only the port's line and errors");
    cmd->add_flag("--cable", d.cable,
                  "One robot, its UART wired to the port (no modem): a host with --radio ...?cable=1 plays the modem");
    return cmd;
}

int run_robot(RobotOptions& o) {
    auto& d = o.desk;
    if (d.cable && d.ids.size() != 1) {
        std::fprintf(stderr, "rd robot: --cable wires one robot's UART to the port: give one --id\n");
        return 2;
    }
    if (std::set<int>(d.ids.begin(), d.ids.end()).size() != d.ids.size()) {
        std::fprintf(stderr, "rd robot: each --id once\n");
        return 2;
    }
    for (const auto& id : d.ids) {
        if (d.address_base + id == d.host_address || d.address_base + id > 254) {
            std::fprintf(stderr, "rd robot: robot %d's modem address %d is the host's or above 254\n", id,
                         d.address_base + id);
            return 2;
        }
    }
    for (const auto& text : o.faults) {
        auto parsed = simboard::parse_fault(text);
        if (!parsed.fault) {
            std::fprintf(stderr, "rd robot: --fault %s\n", parsed.error.c_str());
            return 2;
        }
        d.faults.push_back(*parsed.fault);
    }
    if (o.keep_in_ram) {
        d.flash_dir.clear();
    } else {
        if (d.flash_dir.empty()) d.flash_dir = default_flash_dir();
        std::error_code error;
        std::filesystem::create_directories(d.flash_dir, error);
        if (error) {
            std::fprintf(stderr, "rd robot: --flash-dir %s: %s\n", d.flash_dir.c_str(), error.message().c_str());
            return 2;
        }
    }
    auto opened = o.udp_port >= 0 ? robot::open_udp(o.udp_address, static_cast<std::uint16_t>(o.udp_port))
                                  : robot::open_pty(d.baud);
    if (!opened.port) {
        std::fprintf(stderr, "rd robot: %s\n", opened.error.c_str());
        return 1;
    }
    // The first line, whatever else is asked: tools wait for it to find the port.
    std::printf("%s\n", opened.port->describe().c_str());
    std::fflush(stdout);
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    (void)sigaction(SIGINT, &action, nullptr);
    (void)sigaction(SIGTERM, &action, nullptr);
    std::signal(SIGPIPE, SIG_IGN);
    return robot::run_desk(d, *opened.port, g_stop, stdout);
}

}  // namespace rd::app
