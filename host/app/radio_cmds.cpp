#include "radio_cmds.hpp"

#include <fmt/format.h>

#include <charconv>
#include <ctime>
#include <fstream>
#include <iterator>

#include "rd/codec/firmware_image.hpp"
#include "rd/radio/open.hpp"
#include "terminal.hpp"

namespace rd::app {
namespace {

using bench::Exit;

struct BenchCommands {
    CLI::App* status;
    CLI::App* ir;
    CLI::App* kick;
    CLI::App* chip;
    CLI::App* charge;
    CLI::App* discharge;
    CLI::App* dribble;
    CLI::App* wheels;
    CLI::App* param_list;
    CLI::App* param_get;
    CLI::App* param_set;
};
BenchCommands g_bench{};
CLI::App* g_image_pack = nullptr;
CLI::App* g_image_show = nullptr;

void add_radio_option(CLI::App* cmd, std::string& radio, int& team) {
    cmd->add_option("--radio", radio,
                    "Where the radio is: tty:PATH[?baud=N], usb:VID:PID[:SERIAL][?baud=N], udp:HOST:PORT (rd robot "
                    "--udp), sim:ID[,ID...] (simulated robots in this process)")
        ->required();
    cmd->add_option("--team", team,
                    "The team id in the frames (the robots' team_id parameter; default: [radio] team_id)")
        ->check(CLI::Range(0, 255));
}

// Opens the radio; on failure prints why (what to check) and returns null.
std::unique_ptr<radio::Radio> open_or_say(const std::string& uri, const char* tool) {
    auto radio = radio::open_radio(uri);
    if (!radio) {
        fmt::print(stderr, "rd {}: {}\n", tool, radio.message());
        return nullptr;
    }
    return std::move(radio.value());
}

bool parse_version(const std::string& text, std::uint32_t& out) {
    unsigned parts[3] = {0, 0, 0};
    const char* p = text.data();
    const char* end = text.data() + text.size();
    for (int i = 0; i < 3; ++i) {
        const auto r = std::from_chars(p, end, parts[i]);
        if (r.ec != std::errc() || parts[i] > 255) return false;
        p = r.ptr;
        if (i < 2) {
            if (p == end || *p != '.') return false;
            ++p;
        }
    }
    if (p != end) return false;
    out = codec::make_version(parts[0], parts[1], parts[2]);
    return true;
}

int run_bench(BenchOptions& o) {
    const auto& stop = install_stop_signals();
    Terminal term;
    auto radio = open_or_say(o.radio, "bench");
    if (!radio) return static_cast<int>(Exit::Transport);
    radio::Station station(*radio, static_cast<std::uint8_t>(o.team), radio::steady_now_ns);
    bench::BenchConfig config;
    config.robot = static_cast<std::uint8_t>(o.robot);
    config.yes = o.yes;
    config.for_s = o.for_s;
    bench::Bench b(station, term, config, stop);
    Exit e = Exit::Usage;
    const auto& c = g_bench;
    if (*c.status) e = b.status();
    if (*c.ir) e = b.ir();
    if (*c.kick) e = b.kick(codec::KickKind::Straight, o.value);
    if (*c.chip) e = b.kick(codec::KickKind::Chip, o.value);
    if (*c.charge) e = b.charge(o.value, o.hold_s);
    if (*c.discharge) e = b.discharge();
    if (*c.dribble) e = b.dribble(o.value, o.dribble_for_s);
    if (*c.wheels) e = b.wheels(o.wheel_speed, o.wheel_for_s);
    if (*c.param_list) e = b.param_list();
    if (*c.param_get) e = b.param_get(o.param_name);
    if (*c.param_set) e = b.param_set(o.param_name, o.param_value);
    return static_cast<int>(e);
}

int run_flash(FlashOptions& o) {
    const auto& stop = install_stop_signals();
    Terminal term;
    if (o.robots.empty() == !o.all) {
        fmt::print(stderr, "rd flash: give --robot N (repeatable) or --all\n");
        return static_cast<int>(Exit::Usage);
    }
    auto image = flash::read_image_file(o.image);
    if (!image) {
        fmt::print(stderr, "rd flash: refused before anything was sent: {}\n", image.message());
        return static_cast<int>(Exit::Usage);
    }
    auto radio = open_or_say(o.radio, "flash");
    if (!radio) return static_cast<int>(Exit::Transport);
    radio::Station station(*radio, static_cast<std::uint8_t>(o.team), radio::steady_now_ns);
    flash::FlashConfig config;
    for (const int id : o.robots) config.robots.push_back(static_cast<std::uint8_t>(id));
    config.chunk_bytes = static_cast<std::uint8_t>(o.chunk);
    config.window_chunks = o.window;
    config.abandon_after_bytes = o.abandon_after;
    config.max_restarts = o.restarts;
    term.line(fmt::format("rd flash: {} ({}) through {}", o.image, flash::describe(image.value().header),
                          station.describe()));
    const std::int64_t t0 = station.now_ns();
    auto report = flash::flash_robots(station, image.value(), config, term, stop);
    if (!report) {
        term.line(report.message());
        if (report.error() == flash::FlashError::Refused) return static_cast<int>(Exit::NotDone);
        if (report.error() == flash::FlashError::Stopped) return static_cast<int>(Exit::NotDone);
        const double waited = static_cast<double>(station.now_ns() - t0) * 1e-9;
        term.line("rd flash: " + radio::explain_no_answer(station, std::nullopt, waited));
        const auto& rs = station.radio_stats();
        return static_cast<int>(rs.sent > 0 && rs.replies_accepted == 0 ? Exit::NoModem : Exit::NoRobot);
    }
    const auto& r = report.value();
    int done = 0;
    for (const auto& robot : r.robots) done += robot.done ? 1 : 0;
    const std::string robots =
        fmt::format("{} of {} robot{} flashed", done, r.robots.size(), r.robots.size() == 1 ? "" : "s");
    if (done > 0) {
        term.line(
            fmt::format("rd flash: {}; payload {} bytes in {:.2f} s ({:.2f} KB/s at {} baud), {:.2f} s in all; {} "
                        "chunks sent, {} queries",
                        robots, r.payload_bytes, r.data_s, r.payload_bytes / 1000.0 / std::max(r.data_s, 1e-3),
                        radio::parse_radio_uri(o.radio).value().baud, r.total_s, r.chunks_sent, r.queries));
    } else {
        term.line(fmt::format("rd flash: {} ({:.2f} s; {} chunks sent, {} queries)", robots, r.total_s, r.chunks_sent,
                              r.queries));
    }
    for (const auto& robot : r.robots)
        if (!robot.done) term.line(fmt::format("rd flash: robot {} not flashed: {}", robot.robot, robot.problem));
    return static_cast<int>(r.all_done() ? Exit::Ok : Exit::NotDone);
}

int run_image(ImageOptions& o) {
    if (*g_image_show) {
        auto image = flash::read_image_file(o.input);
        if (!image) {
            fmt::print(stderr, "rd image: {}\n", image.message());
            return 1;
        }
        fmt::print("{}: {}\n", o.input, flash::describe(image.value().header));
        return 0;
    }
    codec::BoardId board{};
    std::uint32_t version = 0;
    if (!codec::board_from_name(o.board.c_str(), board)) {
        fmt::print(stderr, "rd image: unknown board '{}' (gen5, sh2a-sim, sim)\n", o.board);
        return 2;
    }
    if (!parse_version(o.version, version)) {
        fmt::print(stderr, "rd image: version '{}' is not MAJOR.MINOR.PATCH (each 0..255)\n", o.version);
        return 2;
    }
    std::ifstream in(o.input, std::ios::binary);
    if (!in) {
        fmt::print(stderr, "rd image: cannot read {}\n", o.input);
        return 1;
    }
    const std::vector<std::uint8_t> payload{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    auto written = flash::write_image_file(o.output, static_cast<std::uint8_t>(board), version,
                                           static_cast<std::uint32_t>(std::time(nullptr)), payload);
    if (!written) {
        fmt::print(stderr, "rd image: {}\n", written.message());
        return 1;
    }
    fmt::print("{}: {}\n", o.output, flash::describe(written.value()));
    return 0;
}

}  // namespace

void add_radio_commands(CLI::App& app, RadioCommands& c) {
    auto& b = c.bench_options;
    c.bench =
        app.add_subcommand("bench", "One robot on the bench: status, kicks, charge, dribbler, wheels, IR, parameters");
    add_radio_option(c.bench, b.radio, b.team);
    c.bench->add_option("--robot", b.robot, "The robot's id")->required()->check(CLI::Range(0, 15));
    c.bench->require_subcommand(1);
    auto& g = g_bench;
    g.status = c.bench->add_subcommand("status", "Live telemetry, refreshing in place");
    g.status->add_option("--for", b.for_s, "Seconds (default: until Ctrl-C)")->check(CLI::NonNegativeNumber);
    g.ir = c.bench->add_subcommand("ir", "The three IR pairs, live");
    g.ir->add_option("--for", b.for_s, "Seconds (default: until Ctrl-C)")->check(CLI::NonNegativeNumber);
    g.kick = c.bench->add_subcommand("kick", "Charge, kick straight at SPEED m/s, recharge");
    g.kick->add_option("SPEED", b.value, "Ball speed in m/s")->required();
    g.kick->add_flag("--yes", b.yes, "Yes, fire the solenoid");
    g.chip = c.bench->add_subcommand("chip", "Charge, chip at SPEED m/s, recharge");
    g.chip->add_option("SPEED", b.value, "Ball speed in m/s")->required();
    g.chip->add_flag("--yes", b.yes, "Yes, fire the solenoid");
    g.charge = c.bench->add_subcommand("charge", "Charge the capacitor to VOLTS");
    g.charge->add_option("VOLTS", b.value, "Capacitor voltage")->required();
    g.charge->add_option("--hold", b.hold_s, "Then keep the robot talking for this many seconds")
        ->check(CLI::NonNegativeNumber);
    g.discharge = c.bench->add_subcommand("discharge", "Empty the capacitor (short solenoid pulses)");
    g.discharge->add_flag("--yes", b.yes, "Yes, fire the solenoid");
    g.dribble = c.bench->add_subcommand("dribble", "Run the dribbler roller");
    g.dribble->add_option("SPEED_RADPS", b.value, "Roller speed in rad/s")->required();
    g.dribble->add_option("--for", b.dribble_for_s, "Seconds")->required()->check(CLI::PositiveNumber);
    g.wheels = c.bench->add_subcommand("wheels", "Each wheel in turn: encoder response against the command");
    g.wheels->add_option("--speed", b.wheel_speed, "Wheel speed in rad/s (default 20)");
    g.wheels->add_option("--for", b.wheel_for_s, "Seconds per wheel (default 1)")->check(CLI::PositiveNumber);
    CLI::App* param = c.bench->add_subcommand("param", "The robot's parameters (list, get NAME, set NAME VALUE)");
    param->require_subcommand(1);
    g.param_list = param->add_subcommand("list", "Every parameter with the robot's value");
    g.param_get = param->add_subcommand("get", "One parameter");
    g.param_get->add_option("NAME", b.param_name, "Name (kicker.target) or id (0x0200)")->required();
    g.param_set = param->add_subcommand("set", "Write one parameter (persisted ones are stored)");
    g.param_set->add_option("NAME", b.param_name, "Name (kicker.target) or id (0x0200)")->required();
    g.param_set->add_option("VALUE", b.param_value, "The new value")->required();

    auto& f = c.flash_options;
    c.flash = app.add_subcommand("flash", "Put a firmware image on robots over the radio");
    add_radio_option(c.flash, f.radio, f.team);
    c.flash->add_option("--robot", f.robots, "A robot to flash (repeatable)")
        ->allow_extra_args(false)
        ->check(CLI::Range(0, 15));
    c.flash->add_flag("--all", f.all, "Every robot that answers");
    c.flash->add_option("IMAGE", f.image, "The image file (rd image pack makes one)")->required();
    c.flash->add_option("--chunk", f.chunk, "Payload bytes per radio frame")->check(CLI::Range(16, 240));
    c.flash->add_option("--window", f.window, "Chunks between two rounds of acknowledgements")
        ->check(CLI::Range(1, 256));
    c.flash
        ->add_option("--restarts", f.restarts,
                     "Start a robot over at most this often when it restarts in the middle (default 3)")
        ->check(CLI::Range(0, 100));
    c.flash->add_option("--abandon-after", f.abandon_after,
                        "Stop sending after this many payload bytes, as a lost link would (to try it)");

    auto& im = c.image_options;
    c.image = app.add_subcommand("image", "Firmware image files");
    c.image->require_subcommand(1);
    g_image_pack = c.image->add_subcommand("pack", "Wrap a payload (a board's .bin) in an image header");
    g_image_pack->add_option("--board", im.board, "gen5, sh2a-sim or sim")->required();
    g_image_pack->add_option("--version", im.version, "MAJOR.MINOR.PATCH")->required();
    g_image_pack->add_option("INPUT", im.input, "The payload file")->required();
    g_image_pack->add_option("-o,--output", im.output, "The image file to write")->required();
    g_image_show = c.image->add_subcommand("show", "Check an image file and say what it holds");
    g_image_show->add_option("FILE", im.input, "The image file")->required();
}

void default_radio_team(RadioCommands& c, std::uint8_t team_id) {
    if (c.bench->get_option("--team")->count() == 0) c.bench_options.team = team_id;
    if (c.flash->get_option("--team")->count() == 0) c.flash_options.team = team_id;
}

int run_radio_commands(RadioCommands& c) {
    if (c.bench != nullptr && *c.bench) return run_bench(c.bench_options);
    if (c.flash != nullptr && *c.flash) return run_flash(c.flash_options);
    if (c.image != nullptr && *c.image) return run_image(c.image_options);
    return -1;
}

}  // namespace rd::app
