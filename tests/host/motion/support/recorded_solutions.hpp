#pragma once
// Intercept solutions recorded in tests/data/intercept_solutions.txt, so that speed work on
// the planner can be shown not to change what it returns. One line a scenario:
//   index ok intercepted T meet_x meet_y command_x command_y   (numbers as C hex floats)
// The scenarios: random_scenario() for Best (every other one with a shrinking offset, as
// the soccer skill asks) and for Paper, from fixed seeds.
#include <string>
#include <vector>

#include "rd/motion/intercept.hpp"

namespace rd::motion::testing {

[[nodiscard]] std::vector<InterceptRequest> recorded_scenarios();

struct RecordedSolution {
    int index = 0;
    bool ok = false, intercepted = false;
    double T = 0;
    Eigen::Vector2d meet{0, 0}, command{0, 0};
};

[[nodiscard]] RecordedSolution record(int index, const InterceptResult& result);
[[nodiscard]] std::string format_line(const RecordedSolution& s);
// False when the line is not in the format above.
[[nodiscard]] bool parse_line(const std::string& line, RecordedSolution& out);

}  // namespace rd::motion::testing
