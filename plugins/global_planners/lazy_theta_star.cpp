// Lazy Theta* (Nash, Koenig and Tovey, AAAI 2010): A* whose nodes may take any expanded node as
// parent. A neighbour first inherits its expanding node's parent assuming line of sight, with an
// estimated segment cost; the line of sight is checked once, when the node itself is expanded,
// and the exact cost along the segment replaces the estimate (or, when blocked, the best
// expanded neighbour becomes the parent).

#include "planners.hpp"
#include "search_state.hpp"

namespace c3to::global_planners {

SearchOutcome LazyThetaStar::search(const SearchGrid& sg, std::size_t start, std::size_t goal) const {
  const DistanceGrid& grid = *sg.grid;
  SearchState st(grid.cell_count());
  SearchOutcome out;
  st.g[start] = 0.0;
  st.parent[start] = start;
  st.open.push({metres_between(grid, start, goal), start});
  const auto limit = static_cast<std::size_t>(options().max_expansions);

  // Estimated cost of the segment between two cells, before its line of sight is known.
  const auto estimate = [&](std::size_t a, std::size_t b) { return sg.step_cost(a, b, metres_between(grid, a, b)); };
  // The best expanded neighbour of s as its parent (the fallback of a blocked line of sight).
  const auto best_neighbour = [&](std::size_t s, const Eigen::Vector3i& cs) {
    for (const Neighbour& n : neighbours()) {
      const Eigen::Vector3i cn = cs + n.offset;
      if (!grid.contains(cn)) continue;
      const std::size_t j = grid.index(cn);
      if (!st.closed[j]) continue;
      const double g = st.g[j] + sg.step_cost(j, s, n.length * grid.resolution);
      if (g < st.g[s]) {
        st.g[s] = g;
        st.parent[s] = j;
      }
    }
  };

  while (!st.open.empty()) {
    const std::size_t s = st.open.top().second;
    st.open.pop();
    if (st.closed[s]) continue;
    const Eigen::Vector3i cs = grid.cell(s);
    const std::size_t p = st.parent[s];
    if (p != s) {
      double cost = 0.0;
      if (sg.line_of_sight(grid.cell(p), cs, &cost)) {
        st.g[s] = st.g[p] + cost;
      } else {
        st.g[s] = std::numeric_limits<double>::infinity();
      }
      // A lattice step can be cheaper than a long segment that skirts obstacles.
      best_neighbour(s, cs);
    }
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
    const std::size_t ps = st.parent[s];
    for (const Neighbour& n : neighbours()) {
      const Eigen::Vector3i cn = cs + n.offset;
      if (!sg.free(cn)) continue;
      const std::size_t j = grid.index(cn);
      if (st.closed[j]) continue;
      const double g = st.g[ps] + estimate(ps, j);
      if (g < st.g[j]) {
        st.g[j] = g;
        st.parent[j] = ps;
        st.open.push({g + metres_between(grid, j, goal), j});
      }
    }
  }
  return out;
}

}  // namespace c3to::global_planners
