#pragma once
// Minimum-cost assignment (Hungarian method with potentials, O(rows^2 * cols)):
// every row gets a distinct column, rows <= cols.
#include <cstddef>
#include <vector>

namespace rd::soccer {

// cost[r][c]; returns the column of each row. A cost that is not finite counts as more
// than any finite one.
[[nodiscard]] std::vector<std::size_t> min_cost_assignment(const std::vector<std::vector<double>>& cost);

}  // namespace rd::soccer
