#pragma once
// `rd bench`, `rd flash` and `rd image`: one robot on the bench, images onto robots,
// and making images (see rd::bench, rd::flash).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace rd::app {

struct BenchOptions {
    std::string radio;
    int team = 0;
    int robot = -1;
    bool yes = false;
    double for_s = 0.0;
    double hold_s = 0.0;
    float value = 0.0f;          // kick / chip speed, charge voltage, dribbler or wheel speed
    double dribble_for_s = 2.0;  // dribble --for
    float wheel_speed = 20.0f;
    double wheel_for_s = 1.0;
    std::string param_name;
    std::string param_value;
};

struct FlashOptions {
    std::string radio;
    int team = 0;
    std::vector<int> robots;
    bool all = false;
    std::string image;
    int chunk = 240;
    int window = 16;
    std::uint32_t abandon_after = 0;
    int restarts = 3;
};

struct ImageOptions {
    std::string board;
    std::string version;
    std::string input;
    std::string output;
};

struct RadioCommands {
    CLI::App* bench = nullptr;
    CLI::App* flash = nullptr;
    CLI::App* image = nullptr;
    BenchOptions bench_options;
    FlashOptions flash_options;
    ImageOptions image_options;
};

void add_radio_commands(CLI::App& app, RadioCommands& commands);
// The team id of bench and flash when --team was not given (the configuration's).
void default_radio_team(RadioCommands& commands, std::uint8_t team_id);
// Runs whichever was chosen; -1 if none.
int run_radio_commands(RadioCommands& commands);

}  // namespace rd::app
