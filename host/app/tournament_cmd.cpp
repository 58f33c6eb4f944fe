#include "tournament_cmd.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

extern char** environ;

namespace rd::app {

namespace {

struct Outcome {
    std::uint64_t seed = 0;
    int ours = 0;
    int theirs = 0;
};

std::string result_path(const TournamentOptions& o, std::uint64_t seed) {
    return (std::filesystem::path(o.out) / fmt::format("match-{}.json", seed)).string();
}

// The command one match runs: also what a GNU parallel or Slurm array line runs.
std::vector<std::string> match_command(const TournamentOptions& o, std::uint64_t seed) {
    std::vector<std::string> args{"/proc/self/exe",     "sim",    "--headless",        "--quiet", "--seed",
                                  std::to_string(seed), "--json", result_path(o, seed)};
    args.insert(args.end(), o.sim_args.begin(), o.sim_args.end());
    return args;
}

pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    pid_t pid = -1;
    // /proc/self/exe, resolved by the child: this very rd, even if the file was replaced since.
    if (posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&actions);
    return pid;
}

// 95 % Wilson score interval of a proportion.
std::pair<double, double> wilson(double wins, double n) {
    if (n <= 0.0) return {0.0, 0.0};
    const double z = 1.96;
    const double p = wins / n;
    const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
    const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n);
    // At p = 0 or 1 one end is the other bound exactly; rounding must not print -0.0 %.
    return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace

CLI::App* add_tournament_command(CLI::App& app, TournamentOptions& o) {
    CLI::App* c = app.add_subcommand(
        "tournament",
        "Play N seeded matches (rd sim), --jobs at a time, and aggregate: rd tournament [opts] -- SIM ARGS");
    c->add_option("--matches", o.matches, "Matches (seeds first-seed ... first-seed + N - 1)")
        ->check(CLI::Range(1, 100000));
    c->add_option("--jobs", o.jobs, "Matches at a time (one per core)")->check(CLI::Range(1, 256));
    c->add_option("--first-seed", o.first_seed, "Seed of the first match");
    c->add_option("--out", o.out, "Folder of the result files (match-SEED.json, .log, summary.json)");
    c->add_flag("--aggregate-only", o.aggregate_only,
                "Run nothing: aggregate the result files in --out (matches run by GNU parallel, a Slurm array, ...)");
    c->add_option("sim_args", o.sim_args,
                  "After --: options for every rd sim (e.g. --duration 120 --opponent scripted)");
    return c;
}

int run_tournament(const TournamentOptions& o) {
    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    if (ec) {
        fmt::print(stderr, "rd tournament: {}: {}\n", o.out, ec.message());
        return 1;
    }
    std::map<pid_t, std::uint64_t> running;
    std::uint64_t next = o.aggregate_only ? o.first_seed + static_cast<std::uint64_t>(o.matches) : o.first_seed;
    const std::uint64_t end = o.first_seed + static_cast<std::uint64_t>(o.matches);
    int failed = 0;
    while (next < end || !running.empty()) {
        while (next < end && running.size() < static_cast<std::size_t>(o.jobs)) {
            const auto log = (std::filesystem::path(o.out) / fmt::format("match-{}.log", next)).string();
            const pid_t pid = spawn(match_command(o, next), log);
            if (pid < 0) {
                fmt::print(stderr, "rd tournament: cannot start the match of seed {}\n", next);
                return 1;
            }
            running[pid] = next++;
        }
        int status = 0;
        const pid_t done = ::waitpid(-1, &status, 0);
        if (done < 0) break;
        const auto it = running.find(done);
        if (it == running.end()) continue;
        const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        if (!ok) ++failed;
        fmt::print(stderr, "match seed {} {}\n", it->second, ok ? "done" : "FAILED (see its .log)");
        running.erase(it);
    }
    std::vector<Outcome> outcomes;
    for (std::uint64_t seed = o.first_seed; seed < end; ++seed) {
        std::ifstream f(result_path(o, seed));
        if (!f) {
            if (!o.aggregate_only) ++failed;
            continue;
        }
        try {
            const auto j = nlohmann::json::parse(f);
            const std::string ours = j.at("ours");
            const std::string theirs = ours == "yellow" ? "blue" : "yellow";
            outcomes.push_back({seed, j.at(ours).at("goals").get<int>(), j.at(theirs).at("goals").get<int>()});
        } catch (const std::exception& e) {
            fmt::print(stderr, "rd tournament: {}: {}\n", result_path(o, seed), e.what());
            ++failed;
        }
    }
    int won = 0;
    int drawn = 0;
    int lost = 0;
    int goals_for = 0;
    int goals_against = 0;
    double diff_sq = 0.0;
    for (const Outcome& m : outcomes) {
        won += m.ours > m.theirs;
        drawn += m.ours == m.theirs;
        lost += m.ours < m.theirs;
        goals_for += m.ours;
        goals_against += m.theirs;
        diff_sq += static_cast<double>((m.ours - m.theirs) * (m.ours - m.theirs));
        fmt::print("seed {:5}  {} : {}\n", m.seed, m.ours, m.theirs);
    }
    const auto n = static_cast<double>(outcomes.size());
    const auto [lo, hi] = wilson(won, n);
    const double mean_diff = n > 0 ? (goals_for - goals_against) / n : 0.0;
    const double sd_diff = n > 1 ? std::sqrt(std::max(0.0, (diff_sq - n * mean_diff * mean_diff) / (n - 1))) : 0.0;
    fmt::print("{} matches: won {}, drawn {}, lost {}; win rate {:.1f} % (95 % CI {:.1f} - {:.1f} %)\n",
               outcomes.size(), won, drawn, lost, n > 0 ? 100.0 * won / n : 0.0, 100.0 * lo, 100.0 * hi);
    fmt::print("goals {} : {}; goal difference per match {:+.2f} (sd {:.2f})\n", goals_for, goals_against, mean_diff,
               sd_diff);
    nlohmann::ordered_json s;
    s["matches"] = outcomes.size();
    s["failed"] = failed;
    s["won"] = won;
    s["drawn"] = drawn;
    s["lost"] = lost;
    s["win_rate"] = n > 0 ? won / n : 0.0;
    s["win_rate_ci95"] = {lo, hi};
    s["goals_for"] = goals_for;
    s["goals_against"] = goals_against;
    s["goal_difference_mean"] = mean_diff;
    s["goal_difference_sd"] = sd_diff;
    std::ofstream(std::filesystem::path(o.out) / "summary.json") << s.dump(2) << "\n";
    return failed == 0 ? 0 : 1;
}

}  // namespace rd::app
