// Grid A*: 26-connected search on cell centres with the cost-aware step cost of grid_search.hpp.

#include "planners.hpp"
#include "search_state.hpp"

namespace c3to::global_planners {

SearchOutcome AStar::search(const SearchGrid& sg, std::size_t start, std::size_t goal) const {
  const DistanceGrid& grid = *sg.grid;
  SearchState st(grid.cell_count());
  SearchOutcome out;
  st.g[start] = 0.0;
  st.parent[start] = start;
  st.open.push({metres_between(grid, start, goal), start});
  const auto limit = static_cast<std::size_t>(options().max_expansions);
  while (!st.open.empty()) {
    const std::size_t s = st.open.top().second;
    st.open.pop();
    if (st.closed[s]) continue;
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
      const double g = st.g[s] + sg.step_cost(s, j, n.length * grid.resolution);
      if (g < st.g[j]) {
        st.g[j] = g;
        st.parent[j] = s;
        st.open.push({g + metres_between(grid, j, goal), j});
      }
    }
  }
  return out;
}

}  // namespace c3to::global_planners
