#pragma once
// The machinery the two grid planners share: the parameters, the cost-aware cell penalty, the
// 26-neighbourhood, clearance checks of edges and any-angle segments on the field itself, and
// plan() around a search.
//
// Clearance. Let r = robot_radius + clearance. A node (a cell centre) is usable when its status
// is passable and its grid distance d >= r. An edge between neighbouring centres, or an
// any-angle segment of Lazy Theta*, is valid when every cell it crosses has a passable status
// and the field keeps r along the whole segment, which SearchGrid::segment_clear proves in
// three steps, cheapest first:
//   1. the 1-Lipschitz bound from the two end values, (d(a) + d(b) - L) / 2 >= r;
//   2. per crossed cell c, the bound d(c) - (the farthest point of the piece inside c from c's
//      centre) >= r, from the grid alone;
//   3. for the pieces neither bound proves, the field itself (SegmentChecker, clearance.hpp):
//      batched queries, bisected down to `check_spacing`. Accepted: the field keeps r at every
//      point (for a 1-Lipschitz field). Rejected: some queried point has less than
//      r + check_spacing / 2.
// Without a field (a request with only a grid) step 3 is not possible and an unproven piece is
// rejected: safe, but a passage needs about half a cell more room.
//
// Cost model. A usable cell has the penalty
//   c(d) = exp(-cost_decay * (max(d, r) - r)),
// 1 at the threshold and falling off with clearance, as the cost-aware planners of the paper's
// global planner (100 * exp(-k * |d - r|) per cell) do (a proven segment may cut the corner of a
// cell whose centre is closer than r: that cell counts as at the threshold). A segment of length
// L costs L * (1 + cost_weight * mean c over the cells it crosses), so a long any-angle segment
// pays for every cell it passes near an obstacle instead of once per node. cost_weight = 0 gives
// the shortest path through usable cells. With unknown_is_free, a cell the field has not observed
// (or outside its bounds) adds unknown_cost to the penalty: optimistic about unseen space, as a
// flight must be, yet a seen way is taken over an unseen shortcut.

#include "clearance.hpp"

#include <c3to/global_planner.hpp>
#include <c3to/option_table.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace c3to::global_planners {

/// The options both planners take, each bound once to its parameter in grid_options().
struct GridOptions {
  double resolution = 0.2;         ///< metres, edge of the grid cells, >= 0.01
  double robot_radius = 0.3;       ///< metres, >= 0 (a request's own robot_radius replaces it)
  double clearance = 0.0;          ///< metres on top of robot_radius, >= 0
  double cost_weight = 1.0;        ///< weight of the clearance cost, >= 0; 0: the shortest path
  double cost_decay = 2.0;         ///< 1/metres, fall-off of the clearance cost, >= 0
  bool unknown_is_free = false;    ///< unknown and outside space is traversable
  double unknown_cost = 0.0;       ///< with unknown_is_free: extra cost of a metre through unknown space, >= 0
  std::int64_t max_expansions = 0; ///< expansions before status expansion_limit, >= 0; 0: no limit
  double check_spacing = 0.02;     ///< metres, finest spacing of the field checks along a segment, >= 0.001
};

/// The parameters of both planners, bound to the members of GridOptions.
const OptionTable<GridOptions>& grid_options();

/// The grid of one plan: usable nodes, penalties, and the clearance checks of segments between
/// cell centres. Belongs to one plan() call (its checks keep counters and scratch space).
struct SearchGrid {
  SearchGrid(const DistanceGrid& grid, const DistanceField* field, const GridOptions& options);

  const DistanceGrid* grid = nullptr;
  double required = 0.0;       ///< robot_radius + clearance
  bool unknown_is_free = false;
  /// cost_weight * c(d) (+ unknown_cost in unknown or outside cells) for cells of passable
  /// status, -1 for the others: a step costs length * (1 + its mean penalty).
  std::vector<float> penalty;
  std::vector<std::uint8_t> usable;  ///< passable status and distance >= required

  bool free(const Eigen::Vector3i& c) const { return grid->contains(c) && usable[grid->index(c)] != 0; }
  /// Cost of the straight segment between two neighbouring cell centres (trapezoid of penalties).
  double step_cost(std::size_t a, std::size_t b, double length) const {
    return length * (1.0 + 0.5 * (penalty[a] + penalty[b]));
  }
  /// Whether the lattice edge between the usable neighbouring cells a and b, `length` metres
  /// long, is valid (see the file comment); a rejected edge is remembered for the no-path
  /// message (rejected_edges).
  bool edge_clear(std::size_t a, std::size_t b, double length) const;
  /// Whether the any-angle segment between the centres of the usable cells a and b is valid;
  /// when it is, `cost` is the segment's cost.
  bool line_of_sight(const Eigen::Vector3i& a, const Eigen::Vector3i& b, double* cost) const;
  /// Whether the segment from the point p (a requested start or goal) to the centre of its
  /// usable cell is valid; *distance is the field's distance at p (with only a grid: the bound
  /// from the cell). `narrowest` says where it fails.
  bool connect(const Vec3& p, std::size_t cell, double* distance, Narrowest* narrowest) const;
  /// A start closer than `required` to an obstacle but clear of it (a vehicle that stopped
  /// beside a wall): the usable cell nearest to p, at most `required` plus a cell diagonal away,
  /// whose straight way from p keeps at least `from_distance` (p's own field distance, at most
  /// `required`) everywhere:
  /// the path leaves the obstacle without coming closer to it. Needs a field; false when none is
  /// found.
  bool escape(const Vec3& p, double from_distance, std::size_t* cell) const;

  /// Lattice edges rejected so far, by edge_key, with the tightest place their check saw.
  const std::unordered_map<std::uint64_t, Narrowest>& rejected_edges() const { return rejected_; }
  std::uint64_t edge_key(std::size_t a, std::size_t b) const {
    return static_cast<std::uint64_t>(std::min(a, b)) * grid->cell_count() + std::max(a, b);
  }
  const SegmentChecker& checker() const { return checker_; }

 private:
  /// The clearance and status part of a segment check between two cell centres; adds the
  /// length-weighted mean penalty of the crossed cells to *weighted.
  bool segment_clear(const Eigen::Vector3i& a, const Eigen::Vector3i& b, double* weighted, Narrowest* narrowest) const;

  const DistanceField* field_;
  double check_spacing_;
  SegmentChecker checker_;
  mutable std::vector<Piece> pieces_;
  mutable std::unordered_map<std::uint64_t, Narrowest> rejected_;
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
  /// When the open list ran empty without the goal: 1 for every cell reached from the start
  /// (expanded with a finite cost), for the no-path message.
  std::vector<std::uint8_t> reached;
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
