#include "rd/soccer/hungarian.hpp"

#include <limits>

namespace rd::soccer {

// Rows are added one at a time; for each, a shortest augmenting path over reduced costs
// (Dijkstra-like, with row and column potentials u, v) extends the matching.
std::vector<std::size_t> min_cost_assignment(const std::vector<std::vector<double>>& cost) {
    const std::size_t n = cost.size();
    if (n == 0) return {};
    const std::size_t m = cost[0].size();
    constexpr double kInf = std::numeric_limits<double>::infinity();
    // 1-based with a virtual column 0, as the classic formulation.
    std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
    std::vector<std::size_t> row_of_col(m + 1, 0), way(m + 1, 0);
    for (std::size_t row = 1; row <= n; ++row) {
        row_of_col[0] = row;
        std::size_t col0 = 0;
        std::vector<double> min_to(m + 1, kInf);
        std::vector<bool> used(m + 1, false);
        do {
            used[col0] = true;
            const std::size_t r = row_of_col[col0];
            double delta = kInf;
            std::size_t next = 0;
            for (std::size_t c = 1; c <= m; ++c) {
                if (used[c]) continue;
                const double reduced = cost[r - 1][c - 1] - u[r] - v[c];
                if (reduced < min_to[c]) {
                    min_to[c] = reduced;
                    way[c] = col0;
                }
                if (min_to[c] < delta) {
                    delta = min_to[c];
                    next = c;
                }
            }
            for (std::size_t c = 0; c <= m; ++c) {
                if (used[c]) {
                    u[row_of_col[c]] += delta;
                    v[c] -= delta;
                } else {
                    min_to[c] -= delta;
                }
            }
            col0 = next;
        } while (row_of_col[col0] != 0);
        do {
            const std::size_t prev = way[col0];
            row_of_col[col0] = row_of_col[prev];
            col0 = prev;
        } while (col0 != 0);
    }
    std::vector<std::size_t> col_of_row(n, 0);
    for (std::size_t c = 1; c <= m; ++c) {
        if (row_of_col[c] != 0) col_of_row[row_of_col[c] - 1] = c - 1;
    }
    return col_of_row;
}

}  // namespace rd::soccer
