// Grid A*: 26-connected search on cell centres with the cost-aware step cost of grid_search.hpp.
// An edge's clearance is checked only when it would improve its neighbour's cost, so each edge
// is checked at most once (the neighbour's side is closed by the time it expands).

#include "best_first.hpp"
#include "planners.hpp"

#include <limits>

namespace c3to::global_planners {

SearchOutcome AStar::search(const SearchGrid& sg, std::size_t start, std::size_t goal) const {
  const DistanceGrid& grid = *sg.grid;
  SearchState st(grid.cell_count());
  return best_first(
      sg, start, goal, static_cast<std::size_t>(options().max_expansions), st, [](std::size_t) {},
      [&](std::size_t s, std::size_t j, const Neighbour& n) {
        const double length = n.length * grid.resolution;
        const double g = st.g[s] + sg.step_cost(s, j, length);
        const bool better = g < st.g[j] && sg.edge_clear(s, j, length);
        return std::make_pair(s, better ? g : std::numeric_limits<double>::infinity());
      });
}

}  // namespace c3to::global_planners
