// Grid A*: 26-connected search on cell centres with the cost-aware step cost of grid_search.hpp.

#include "best_first.hpp"
#include "planners.hpp"

namespace c3to::global_planners {

SearchOutcome AStar::search(const SearchGrid& sg, std::size_t start, std::size_t goal) const {
  const DistanceGrid& grid = *sg.grid;
  SearchState st(grid.cell_count());
  return best_first(
      sg, start, goal, static_cast<std::size_t>(options().max_expansions), st, [](std::size_t) {},
      [&](std::size_t s, std::size_t j, const Neighbour& n) {
        return std::make_pair(s, st.g[s] + sg.step_cost(s, j, n.length * grid.resolution));
      });
}

}  // namespace c3to::global_planners
