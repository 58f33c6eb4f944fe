#pragma once
// Minimum-cost assignment (Hungarian method with potentials, O(rows^2 * cols)):
// every row gets a distinct column, rows <= cols.
#include <cstddef>
#include <vector>

namespace rd::soccer {

// cost[r][c]; returns the column of each row. Costs must be finite.
[[nodiscard]] std::vector<std::size_t> min_cost_assignment(const std::vector<std::vector<double>>& cost);

}  // namespace rd::soccer
