// Writes the intercept solutions of the recorded scenarios (support/recorded_solutions.hpp)
// to stdout: `record_intercepts > tests/data/intercept_solutions.txt` after a change that is
// meant to change what the planner returns.
#include <cstdio>

#include "support/recorded_solutions.hpp"

int main() {
    const auto scenarios = rd::motion::testing::recorded_scenarios();
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
        const auto solution = rd::motion::testing::record(static_cast<int>(i), rd::motion::intercept(scenarios[i]));
        std::printf("%s\n", rd::motion::testing::format_line(solution).c_str());
    }
    return 0;
}
