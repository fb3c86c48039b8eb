#pragma once
// The machinery the two grid planners share: the parameters, the cost-aware cell penalty, the
// 26-neighbourhood, exact line-of-sight by voxel traversal, and plan() around a search.
//
// Cost model. A cell is traversable when its grid distance d >= robot_radius + clearance +
// resolution * sqrt(3) / 2 (the half cell diagonal: every point of a cell is that close to its
// centre and the field is 1-Lipschitz, so a path through traversable cells keeps
// robot_radius + clearance everywhere, not only at centres). A traversable cell has the penalty
//   c(d) = exp(-cost_decay * (d - d_min)),  d_min the threshold above,
// 1 at the threshold and falling off with clearance, as the cost-aware planners of the paper's
// global planner (100 * exp(-k * |d - r|) per cell) do. A segment of length L costs
// L * (1 + cost_weight * mean c over the cells it crosses), so a long any-angle segment pays for
// every cell it passes near an obstacle instead of once per node. cost_weight = 0 gives the
// shortest path through traversable cells.

#include <c3to/global_planner.hpp>
#include <c3to/params.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace c3to::global_planners {

struct GridOptions {
  double resolution = 0.2;
  double robot_radius = 0.3;
  double clearance = 0.0;
  double cost_weight = 1.0;
  double cost_decay = 2.0;
  bool unknown_is_free = false;
  std::int64_t max_expansions = 0;
};

/// Declares the parameters both planners take.
void declare_grid_options(ParamSchema& schema);
GridOptions read_grid_options(const Params& params);

/// The grid of one plan with the per-cell penalty (negative: blocked).
struct SearchGrid {
  const DistanceGrid* grid = nullptr;
  std::vector<float> penalty;  ///< c(d) for traversable cells, -1 for blocked ones
  double cost_weight = 1.0;

  bool free(const Eigen::Vector3i& c) const { return grid->contains(c) && penalty[grid->index(c)] >= 0.0f; }
  /// Cost of the straight segment between two neighbouring cell centres (trapezoid of penalties).
  double step_cost(std::size_t a, std::size_t b, double length) const {
    return length * (1.0 + cost_weight * 0.5 * (penalty[a] + penalty[b]));
  }
  /// Walks the cells the segment between the centres of cells a and b crosses (Amanatides-Woo).
  /// Returns false when one is blocked; else true with `cost` the segment's cost.
  bool line_of_sight(const Eigen::Vector3i& a, const Eigen::Vector3i& b, double* cost) const;
};

/// Calls visit(cell, fraction) for every cell the segment between the centres of cells a and b
/// crosses, in order, with the fraction of the segment inside it; stops early when visit
/// returns false (and returns false).
template <class Visit>
bool walk_segment(const Eigen::Vector3i& a, const Eigen::Vector3i& b, Visit&& visit) {
  const Eigen::Vector3i v = b - a;
  Eigen::Vector3i cell = a, step;
  Eigen::Vector3d t_max, t_delta;
  for (int i = 0; i < 3; ++i) {
    step[i] = v[i] > 0 ? 1 : (v[i] < 0 ? -1 : 0);
    const double len = std::abs(static_cast<double>(v[i]));
    t_delta[i] = len > 0 ? 1.0 / len : std::numeric_limits<double>::infinity();
    t_max[i] = len > 0 ? 0.5 / len : std::numeric_limits<double>::infinity();  // cell faces at +-0.5
  }
  double t = 0.0;
  const int steps = std::abs(v.x()) + std::abs(v.y()) + std::abs(v.z());
  for (int k = 0; k < steps; ++k) {
    int axis = 0;
    t_max.minCoeff(&axis);
    const double t_next = std::min(t_max[axis], 1.0);
    if (!visit(cell, t_next - t)) return false;
    t = t_next;
    cell[axis] += step[axis];
    t_max[axis] += t_delta[axis];
  }
  return visit(cell, 1.0 - t);
}

/// The 26 neighbour offsets and their lengths in cells.
struct Neighbour {
  Eigen::Vector3i offset;
  double length;  ///< in cells (1, sqrt 2, sqrt 3)
};
const std::vector<Neighbour>& neighbours();

/// What a search returns: the cell indices from start to goal, or an empty list.
struct SearchOutcome {
  std::vector<std::size_t> cells;
  double cost = 0.0;
  std::size_t expansions = 0;
  bool hit_limit = false;
};

/// The shared plan(): builds or takes the grid, checks start and goal, calls `search`, and turns
/// the cells into a GlobalPlanResult with timings. Subclasses implement search().
class GridPlanner : public GlobalPlanner {
 public:
  explicit GridPlanner(const GridOptions& options) : options_(options) {}
  GlobalPlanResult plan(const GlobalPlanRequest& request) const override;
  double resolution() const override { return options_.resolution; }

 protected:
  virtual SearchOutcome search(const SearchGrid& grid, std::size_t start, std::size_t goal) const = 0;
  /// Whether consecutive collinear cells of the outcome are merged into one segment (A*); the
  /// any-angle planner's cells are already its turning points.
  virtual bool merge_collinear() const = 0;
  virtual const char* name() const = 0;
  const GridOptions& options() const { return options_; }

 private:
  GridOptions options_;
};

}  // namespace c3to::global_planners
