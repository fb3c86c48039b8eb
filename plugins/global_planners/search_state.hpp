#pragma once
// Per-search arrays and the open list shared by the grid searches.

#include "grid_search.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace c3to::global_planners {

struct SearchState {
  explicit SearchState(std::size_t cells)
      : g(cells, std::numeric_limits<double>::infinity()), parent(cells, kNone), closed(cells, 0) {}

  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<double> g;            ///< best known cost from the start
  std::vector<std::size_t> parent;  ///< predecessor on the best known path
  std::vector<std::uint8_t> closed; ///< expanded
  /// (f = g + h, cell), smallest f first; stale entries are skipped when popped.
  std::priority_queue<std::pair<double, std::size_t>, std::vector<std::pair<double, std::size_t>>,
                      std::greater<std::pair<double, std::size_t>>>
      open;

  /// The cells from the start to `goal` along parent links.
  std::vector<std::size_t> trace(std::size_t goal) const {
    std::vector<std::size_t> cells;
    for (std::size_t c = goal; c != kNone; c = parent[c] == c ? kNone : parent[c]) cells.push_back(c);
    return {cells.rbegin(), cells.rend()};
  }
};

/// Straight-line distance in metres between two cells (the admissible heuristic: every segment
/// costs at least its length).
inline double metres_between(const DistanceGrid& grid, std::size_t a, std::size_t b) {
  return (grid.cell(a) - grid.cell(b)).cast<double>().norm() * grid.resolution;
}

}  // namespace c3to::global_planners
