#pragma once
// `rd tournament`: N seeded matches (`rd sim`), each its own process and result file,
// `--jobs` at a time, then the aggregate: won / drawn / lost, the win rate with its 95 %
// confidence interval (Wilson), goals and goal difference.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>
#include <vector>

namespace rd::app {

struct TournamentOptions {
    int matches = 20;
    int jobs = 2;
    std::uint64_t first_seed = 1;
    std::string out = "tournament";
    bool aggregate_only = false;        // read the result files that are there (matches run elsewhere)
    std::vector<std::string> sim_args;  // after --, given to every rd sim
};

CLI::App* add_tournament_command(CLI::App& app, TournamentOptions& options);
int run_tournament(const TournamentOptions& options);

}  // namespace rd::app
