#include "recorded_solutions.hpp"

#include <cstdio>

#include "scenarios.hpp"

namespace rd::motion::testing {

std::vector<InterceptRequest> recorded_scenarios() {
    std::vector<InterceptRequest> out;
    Random best(21);
    for (int i = 0; i < 2500; ++i) {
        out.push_back(random_scenario(best, Method::Best));
        out.back().shrink_offset = i % 2 == 1;
    }
    Random paper(22);
    for (int i = 0; i < 500; ++i) out.push_back(random_scenario(paper, Method::Paper));
    return out;
}

RecordedSolution record(int index, const InterceptResult& r) {
    return {index, r.ok, r.intercepted, r.T, r.meet, r.command};
}

std::string format_line(const RecordedSolution& s) {
    char line[256];
    std::snprintf(line, sizeof line, "%d %d %d %a %a %a %a %a", s.index, s.ok ? 1 : 0, s.intercepted ? 1 : 0, s.T,
                  s.meet.x(), s.meet.y(), s.command.x(), s.command.y());
    return line;
}

bool parse_line(const std::string& line, RecordedSolution& out) {
    int ok = 0, intercepted = 0, used = 0;
    double mx = 0, my = 0, cx = 0, cy = 0;
    if (std::sscanf(line.c_str(), "%d %d %d %la %la %la %la %la%n", &out.index, &ok, &intercepted, &out.T, &mx, &my,
                    &cx, &cy, &used) != 8 ||
        static_cast<std::size_t>(used) != line.size()) {
        return false;
    }
    out.ok = ok == 1;
    out.intercepted = intercepted == 1;
    out.meet = {mx, my};
    out.command = {cx, cy};
    return true;
}

}  // namespace rd::motion::testing
