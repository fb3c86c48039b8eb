#pragma once
// The two global_planner classes of this plugin.

#include "grid_search.hpp"

namespace c3to::global_planners {

class AStar final : public GridPlanner {
 public:
  static void declare(ParamSchema& schema) { grid_options().declare(schema); }
  explicit AStar(const Params& params) : GridPlanner(grid_options().read(params)) {}

 protected:
  SearchOutcome search(const SearchGrid& grid, std::size_t start, std::size_t goal) const override;
  bool merge_collinear() const override { return true; }
  const char* name() const override { return "astar"; }
};

class LazyThetaStar final : public GridPlanner {
 public:
  static void declare(ParamSchema& schema) { grid_options().declare(schema); }
  explicit LazyThetaStar(const Params& params) : GridPlanner(grid_options().read(params)) {}

 protected:
  SearchOutcome search(const SearchGrid& grid, std::size_t start, std::size_t goal) const override;
  bool merge_collinear() const override { return false; }
  const char* name() const override { return "lazy_theta_star"; }
};

}  // namespace c3to::global_planners
