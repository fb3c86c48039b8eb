#pragma once
// The best-first loop both grid planners share. They differ only in two places: what happens to
// a cell when it is taken from the open list (Lazy Theta* checks the line of sight to its
// assumed parent there), and which parent a neighbour is relaxed from, at what cost (A*: the
// expanded cell; Lazy Theta*: the expanded cell's own parent, across an estimated segment).

#include "search_state.hpp"

#include <limits>
#include <utility>

namespace c3to::global_planners {

/// Expands cells in order of g + the straight-line distance to the goal. `settle(s)` runs when s
/// is popped, before it is closed, and may find s unreachable so far (g infinite: not closed); `relax(s, j, neighbour)` returns the parent j would take
/// from the expanded cell s and j's cost through it, for every usable, unexpanded neighbour j
/// (a cost of infinity: not through s).
/// Stops at the goal (the outcome holds its cells) or after `limit` expansions (0: none); when
/// the open list runs empty, the outcome marks the cells reached.
template <class Settle, class Relax>
SearchOutcome best_first(const SearchGrid& sg, std::size_t start, std::size_t goal, std::size_t limit, SearchState& st,
                         Settle&& settle, Relax&& relax) {
  const DistanceGrid& grid = *sg.grid;
  SearchOutcome out;
  st.g[start] = 0.0;
  st.parent[start] = start;
  st.open.push({metres_between(grid, start, goal), start});
  while (!st.open.empty()) {
    const std::size_t s = st.open.top().second;
    st.open.pop();
    if (st.closed[s]) continue;
    settle(s);
    // No valid parent after all (Lazy Theta*: the assumed line of sight and every lattice edge
    // to an expanded neighbour are blocked): s stays open, for a later neighbour to reach it.
    if (!(st.g[s] < std::numeric_limits<double>::infinity())) continue;
    st.closed[s] = 1;
    ++out.expansions;
    if (s == goal) {
      out.cells = st.trace(goal);
      out.cost = st.g[goal];
      return out;
    }
    if (limit > 0 && out.expansions >= limit) {
      out.hit_limit = true;
      return out;
    }
    const Eigen::Vector3i cs = grid.cell(s);
    for (const Neighbour& n : neighbours()) {
      const Eigen::Vector3i cn = cs + n.offset;
      if (!sg.free(cn)) continue;
      const std::size_t j = grid.index(cn);
      if (st.closed[j]) continue;
      const std::pair<std::size_t, double> through = relax(s, j, n);
      if (through.second < st.g[j]) {
        st.g[j] = through.second;
        st.parent[j] = through.first;
        st.open.push({through.second + metres_between(grid, j, goal), j});
      }
    }
  }
  out.reached.resize(grid.cell_count());
  for (std::size_t i = 0; i < grid.cell_count(); ++i) {
    out.reached[i] = st.closed[i];
  }
  return out;
}

}  // namespace c3to::global_planners
