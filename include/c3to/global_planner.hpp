#pragma once
// Global planners: a collision-free, clearance-aware path from a start to a goal over a grid
// sampled from a distance field (the prior map's field for a global path; the local window's
// field when a grid planner is the local-planning baseline). A `global_planner` plugin class
// implements GlobalPlanner; the shipped classes are `astar` (grid A*) and `lazy_theta_star`
// (any-angle Lazy Theta*), both in plugins/global_planners (docs/global_planners.md).
//
// The grid: cells of edge `resolution` covering the request's bounds; each cell holds the
// field's signed distance at its centre and the field's status there. A cell is traversable
// when its distance is at least robot_radius + clearance (and, unless the planner's
// unknown_is_free is set, its status is kObserved); a step or any-angle segment between cell
// centres is valid when the field keeps robot_radius + clearance along all of it (checked on the
// request's field, docs/global_planners.md). Every planner class documents its
// cost-aware edge cost; the cost grows as the path nears obstacles, so paths keep away from
// walls where there is room instead of hugging them.
//
// Example:
//
//   auto planner = registry.create<c3to::GlobalPlanner>("lazy_theta_star", params);
//   c3to::GlobalPlanRequest request;
//   request.start = start; request.goal = goal; request.field = field.get();
//   c3to::GlobalPlanResult result = planner->plan(request);
//   if (result.status == c3to::GlobalPlanStatus::kFound) use(result.path);
//   else log(result.message);                       // never throws for an unreachable goal

#include "c3to/distance_field.hpp"
#include "c3to/interface_kind.hpp"
#include "c3to/types.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace c3to {

/// A regular grid of signed distances sampled from a field. Cell (i, j, k) has its centre at
/// origin + resolution * (i, j, k); storage is x fastest, then y, then z.
struct DistanceGrid {
  Vec3 origin = Vec3::Zero();             ///< centre of cell (0, 0, 0), world frame
  double resolution = 0.0;                ///< cell edge, metres
  Eigen::Vector3i size = Eigen::Vector3i::Zero();  ///< cells per axis
  std::vector<float> distance;            ///< signed distance at each cell centre, metres
  std::vector<PointStatus> status;        ///< the field's status at each cell centre

  std::size_t cell_count() const { return distance.size(); }
  bool contains(const Eigen::Vector3i& c) const {
    return (c.array() >= 0).all() && (c.array() < size.array()).all();
  }
  std::size_t index(const Eigen::Vector3i& c) const {
    return static_cast<std::size_t>(c.x()) +
           static_cast<std::size_t>(size.x()) * (static_cast<std::size_t>(c.y()) + static_cast<std::size_t>(size.y()) * c.z());
  }
  Eigen::Vector3i cell(std::size_t index) const {
    const auto nx = static_cast<std::size_t>(size.x()), ny = static_cast<std::size_t>(size.y());
    return Eigen::Vector3i(static_cast<int>(index % nx), static_cast<int>((index / nx) % ny),
                           static_cast<int>(index / (nx * ny)));
  }
  Vec3 centre(const Eigen::Vector3i& c) const { return origin + resolution * c.cast<double>(); }
  /// The cell whose centre is nearest `p` (may be outside the grid: check contains()).
  Eigen::Vector3i nearest_cell(const Vec3& p) const {
    return ((p - origin) / resolution).array().round().cast<int>().matrix();
  }
};

/// Samples `field` at the centres of a grid of edge `resolution` (> 0) covering `bounds` (not
/// empty), in batches. Throws c3to::Error for a bad resolution, empty bounds or a grid of more
/// than `max_cells` cells (naming the cell count, so a user can coarsen the resolution).
DistanceGrid sample_distance_grid(const DistanceField& field, const Aabb& bounds, double resolution,
                                  std::size_t max_cells = std::size_t{200} * 1000 * 1000);

/// What a global plan ended with.
enum class GlobalPlanStatus : std::uint8_t {
  kFound = 0,           ///< `path` joins start to goal through traversable cells
  kNoPath = 1,          ///< the search exhausted every reachable cell: the goal is walled off
  kStartBlocked = 2,    ///< the start is outside the grid, in an obstacle, or too close to one with no
                        ///< way out that keeps its distance (a path from a start closer than the
                        ///< radius first leaves the obstacle so, docs/global_planners.md)
  kGoalBlocked = 3,     ///< the goal is outside the grid or too close to an obstacle
  kExpansionLimit = 4,  ///< the search stopped at the planner's max_expansions
  kInvalidInput = 5,    ///< no field and no grid, a non-finite start/goal, a grid of another
                        ///< resolution, or a grid that could not be sampled
};

/// "found", "no_path", "start_blocked", "goal_blocked", "expansion_limit", "invalid_input".
const char* to_string(GlobalPlanStatus status);

struct GlobalPlanRequest {
  Vec3 start = Vec3::Zero();             ///< world frame
  Vec3 goal = Vec3::Zero();              ///< world frame
  /// The field the grid is sampled from (at the planner's resolution, over `bounds`), and that
  /// the clearance along segments is checked on. With a `grid` it is not sampled again but still
  /// serves those checks; with a grid and no field a segment counts as clear only where the
  /// grid's own samples prove it (safe, but a passage needs about half a cell more room).
  const DistanceField* field = nullptr;
  /// A grid sampled beforehand (sample_distance_grid at the planner's resolution()), to reuse
  /// one grid across many plans; null to sample `field`.
  const DistanceGrid* grid = nullptr;
  /// The search region; empty (the default) means the field's bounds. Ignored with a grid.
  Aabb bounds;
  /// Metres: >= 0 replaces the planner's own robot_radius parameter for this request (a flight
  /// whose pipeline sizes its planning radius to the vehicle, PipelineConfig::
  /// robot_radius_margin); < 0 (the default): the parameter.
  double robot_radius = -1.0;
};

struct GlobalPlanResult {
  GlobalPlanStatus status = GlobalPlanStatus::kInvalidInput;
  /// Start, the turning points of the path, goal (start and goal exactly as requested, the
  /// others at cell centres). Empty unless status is kFound.
  GlobalPath path;
  /// One line: what was found, or why not. For kNoPath it names the narrowest passage on the
  /// widest way from the region the search reached to the goal, e.g. "narrowest passage at
  /// [x, y, z]: 0.42 m of clearance, 0.08 m less than robot_radius + clearance 0.50 m".
  std::string message;
  double length_m = 0.0;          ///< polyline length of `path`
  double cost = 0.0;              ///< the planner's path cost (length weighted by the clearance cost)
  /// Smallest field distance along `path`, sampled every check_spacing (with a grid and no
  /// field: the smallest grid distance at the path's cell centres).
  double min_clearance_m = 0.0;
  std::size_t expansions = 0;     ///< nodes taken from the open list
  std::size_t grid_cells = 0;     ///< cells of the grid searched
  double grid_ms = 0.0;           ///< sampling the field into the grid (0 with a given grid)
  double search_ms = 0.0;         ///< the search and path extraction
  double total_ms = 0.0;          ///< the whole plan() call
};

/// What a `global_planner` plugin class creates. plan() is const and may be called from
/// several threads at once. It reports every failure as a status with a message and does not
/// throw: an unreachable goal is kNoPath, and a grid that cannot be sampled (too many cells,
/// bad bounds, a c3to::Error from the field) is kInvalidInput.
class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  virtual GlobalPlanResult plan(const GlobalPlanRequest& request) const = 0;
  /// Cell edge of the grid this planner samples, metres (for callers that build a grid once).
  virtual double resolution() const = 0;
};

template <> struct InterfaceKind<GlobalPlanner> { static constexpr const char* value = "global_planner"; };

}  // namespace c3to
