#include "rd/soccer/roles.hpp"

#include <algorithm>
#include <numeric>
#include <random>

#include "rd/soccer/hungarian.hpp"
#include "rd/soccer/playbook.hpp"

#include <CppUTest/TestHarness.h>

using namespace rd::soccer;

namespace {

double brute_force_min(const std::vector<std::vector<double>>& cost) {
    std::vector<std::size_t> cols(cost[0].size());
    std::iota(cols.begin(), cols.end(), 0);
    double best = 1e300;
    do {
        double s = 0;
        for (std::size_t r = 0; r < cost.size(); ++r) s += cost[r][cols[r]];
        best = std::min(best, s);
    } while (std::next_permutation(cols.begin(), cols.end()));
    return best;
}

Play play_with(std::initializer_list<std::pair<const char*, int>> roles) {
    std::string text = "name = \"p\"\nrequirement = \"true\"\n";
    for (const auto& [name, priority] : roles) {
        text += "[[role]]\nname = \"" + std::string(name) +
                "\"\nskill = \"support\"\npriority = " + std::to_string(priority) + "\n";
    }
    Playbook book;
    parse_play(text, "t.toml", book);
    CHECK_EQUAL(0u, book.errors.size());
    return std::move(book.plays.at(0));
}

rd::world::Robot robot(std::uint8_t id, double x, double y) {
    rd::world::Robot r;
    r.id = id;
    r.pos_m = {x, y};
    return r;
}

std::uint8_t holder(const std::vector<RoleAssignment>& a, std::size_t role) {
    for (const auto& x : a) {
        if (x.role == role) return x.robot_id;
    }
    return 255;
}

}  // namespace

TEST_GROUP(Hungarian){};

TEST(Hungarian, FindsTheMinimumOfRandomSquareAndRectangularProblems) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-5.0, 10.0);
    for (int trial = 0; trial < 300; ++trial) {
        const std::size_t rows = 1 + static_cast<std::size_t>(trial % 6);
        const std::size_t cols = rows + static_cast<std::size_t>(trial / 6 % 3);
        std::vector<std::vector<double>> cost(rows, std::vector<double>(cols));
        for (auto& row : cost) {
            for (double& c : row) c = u(rng);
        }
        const auto col = min_cost_assignment(cost);
        CHECK_EQUAL(rows, col.size());
        std::vector<bool> used(cols, false);
        double total = 0;
        for (std::size_t r = 0; r < rows; ++r) {
            CHECK(col[r] < cols);
            CHECK_FALSE(used[col[r]]);  // distinct columns
            used[col[r]] = true;
            total += cost[r][col[r]];
        }
        DOUBLES_EQUAL(brute_force_min(cost), total, 1e-9);
    }
}

TEST_GROUP(Roles){};

TEST(Roles, EachRoleGoesToTheRobotThatMakesTheTotalShortest) {
    const Play play = play_with({{"left", 1}, {"right", 1}});
    const std::vector<Eigen::Vector2d> wanted{{0, 2}, {0, -2}};
    const std::vector<rd::world::Robot> robots{robot(1, 0, -1.5), robot(4, 0, 1.5)};
    RoleAssigner assigner;
    const auto a = assigner.assign(play, true, wanted, robots);
    CHECK_EQUAL(2u, a.size());
    CHECK_EQUAL(4, holder(a, 0));
    CHECK_EQUAL(1, holder(a, 1));
}

TEST(Roles, WhenRobotsAreMissingTheMostImportantRolesAreFilled) {
    const Play play = play_with({{"a", 1}, {"b", 2}, {"c", 2}, {"d", 3}});
    // "a" is far from both robots but must be filled; then the better of the priority-2 roles.
    const std::vector<Eigen::Vector2d> wanted{{-4, 0}, {3, 0}, {0, 3}, {3.1, 0.1}};
    const std::vector<rd::world::Robot> robots{robot(2, 3, 0.2), robot(3, 2.9, 0)};
    RoleAssigner assigner;
    const auto a = assigner.assign(play, true, wanted, robots);
    CHECK_EQUAL(2u, a.size());
    CHECK(holder(a, 0) != 255);  // a
    CHECK(holder(a, 1) != 255);  // b, closer than c
    CHECK_EQUAL(255, holder(a, 2));
    CHECK_EQUAL(255, holder(a, 3));  // d is nearest to both but least important
}

TEST(Roles, MoreRobotsThanRolesLeavesTheFarthestOut) {
    const Play play = play_with({{"a", 1}});
    const std::vector<Eigen::Vector2d> wanted{{1, 1}};
    const std::vector<rd::world::Robot> robots{robot(0, -3, 0), robot(5, 1.2, 1), robot(7, 2, 2)};
    RoleAssigner assigner;
    const auto a = assigner.assign(play, true, wanted, robots);
    CHECK_EQUAL(1u, a.size());
    CHECK_EQUAL(5, a[0].robot_id);
}

TEST(Roles, ARobotKeepsItsRoleUnlessTheChangePaysMoreThanTheBonus) {
    const Play play = play_with({{"left", 1}, {"right", 1}});
    RoleAssigner assigner(AssignmentConfig{0.5});
    std::vector<rd::world::Robot> robots{robot(1, 0, 2), robot(2, 0, -2)};
    const std::vector<Eigen::Vector2d> wanted{{0, 2}, {0, -2}};
    auto a = assigner.assign(play, true, wanted, robots);
    CHECK_EQUAL(1, holder(a, 0));
    // The robots drift toward each other's role: a swap would save 2 x 0.2 m, less than 2 x 0.5.
    robots = {robot(1, 0, -0.1), robot(2, 0, 0.1)};
    a = assigner.assign(play, false, wanted, robots);
    CHECK_EQUAL(1, holder(a, 0));
    // They drift on: now it saves 2 x 1.8 m, and the roles change hands.
    robots = {robot(1, 0, -1.8), robot(2, 0, 1.8)};
    a = assigner.assign(play, false, wanted, robots);
    CHECK_EQUAL(2, holder(a, 0));
    // A new play starts without memory.
    robots = {robot(1, 0, -0.1), robot(2, 0, 0.1)};
    a = assigner.assign(play, true, wanted, robots);
    CHECK_EQUAL(2, holder(a, 0));
}

TEST(Roles, NoRobotsOrNoRolesAssignNothing) {
    RoleAssigner assigner;
    CHECK_EQUAL(0u, assigner.assign(play_with({{"a", 1}}), true, std::vector<Eigen::Vector2d>{{0, 0}}, {}).size());
    const std::vector<rd::world::Robot> robots{robot(1, 0, 0)};
    CHECK_EQUAL(0u, assigner.assign(play_with({}), true, {}, robots).size());
}
