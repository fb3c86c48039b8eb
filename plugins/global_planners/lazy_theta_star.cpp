// Lazy Theta* (Nash, Koenig and Tovey, AAAI 2010): A* whose nodes may take any expanded node as
// parent. A neighbour first inherits its expanding node's parent assuming line of sight, with an
// estimated segment cost; the line of sight is checked once, when the node itself is expanded,
// and the exact cost along the segment replaces the estimate (or, when blocked, the best
// expanded neighbour becomes the parent).

#include "best_first.hpp"
#include "planners.hpp"

#include <limits>

namespace c3to::global_planners {

SearchOutcome LazyThetaStar::search(const SearchGrid& sg, std::size_t start, std::size_t goal) const {
  const DistanceGrid& grid = *sg.grid;
  SearchState st(grid.cell_count());

  // Estimated cost of the segment between two cells, before its line of sight is known.
  const auto estimate = [&](std::size_t a, std::size_t b) { return sg.step_cost(a, b, metres_between(grid, a, b)); };
  // The best expanded neighbour of s as its parent (the fallback of a blocked line of sight),
  // through a lattice edge whose clearance is checked only when it would lower s's cost.
  const auto best_neighbour = [&](std::size_t s, const Eigen::Vector3i& cs) {
    for (const Neighbour& n : neighbours()) {
      const Eigen::Vector3i cn = cs + n.offset;
      if (!grid.contains(cn)) continue;
      const std::size_t j = grid.index(cn);
      if (!st.closed[j]) continue;
      const double length = n.length * grid.resolution;
      const double g = st.g[j] + sg.step_cost(j, s, length);
      if (g < st.g[s] && sg.edge_clear(j, s, length)) {
        st.g[s] = g;
        st.parent[s] = j;
      }
    }
  };
  // On expansion: the assumed parent's line of sight, checked once, gives the exact cost.
  const auto settle = [&](std::size_t s) {
    const std::size_t p = st.parent[s];
    if (p == s) return;
    const Eigen::Vector3i cs = grid.cell(s);
    double cost = 0.0;
    st.g[s] = sg.line_of_sight(grid.cell(p), cs, &cost) ? st.g[p] + cost : std::numeric_limits<double>::infinity();
    // A lattice step can be cheaper than a long segment that skirts obstacles.
    best_neighbour(s, cs);
  };
  // A neighbour inherits the expanded cell's parent, assuming line of sight.
  const auto relax = [&](std::size_t s, std::size_t j, const Neighbour&) {
    const std::size_t ps = st.parent[s];
    return std::make_pair(ps, st.g[ps] + estimate(ps, j));
  };
  return best_first(sg, start, goal, static_cast<std::size_t>(options().max_expansions), st, settle, relax);
}

}  // namespace c3to::global_planners
