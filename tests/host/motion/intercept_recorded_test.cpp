// The planner returns what it returned when tests/data/intercept_solutions.txt was recorded
// (speed work must not change the solutions): the same ok / intercepted, and T, the meeting
// point and the first command within 1e-9.
#include <cmath>
#include <fstream>
#include <string>

#include "support/recorded_solutions.hpp"

// CppUTest last: its leak-detecting new must not reach the standard headers.
#include <CppUTest/TestHarness.h>

namespace mt = rd::motion::testing;

TEST_GROUP(InterceptRecorded){};

TEST(InterceptRecorded, SolutionsAreTheRecordedOnes) {
    const auto scenarios = mt::recorded_scenarios();
    std::ifstream file(RD_INTERCEPT_SOLUTIONS);
    CHECK_TEXT(file.good(), "cannot open " RD_INTERCEPT_SOLUTIONS);
    std::string line;
    std::size_t count = 0;
    constexpr double kTolerance = 1e-9;
    while (std::getline(file, line)) {
        mt::RecordedSolution want;
        CHECK_TEXT(mt::parse_line(line, want), line.c_str());
        LONGS_EQUAL(count, want.index);
        const mt::RecordedSolution got = mt::record(want.index, rd::motion::intercept(scenarios[count]));
        const std::string where = "scenario " + std::to_string(count) + ": want " + line + ", got " + format_line(got);
        CHECK_TEXT(got.ok == want.ok && got.intercepted == want.intercepted, where.c_str());
        CHECK_TEXT(std::abs(got.T - want.T) <= kTolerance, where.c_str());
        CHECK_TEXT((got.meet - want.meet).lpNorm<Eigen::Infinity>() <= kTolerance, where.c_str());
        CHECK_TEXT((got.command - want.command).lpNorm<Eigen::Infinity>() <= kTolerance, where.c_str());
        ++count;
    }
    LONGS_EQUAL(scenarios.size(), count);
}
