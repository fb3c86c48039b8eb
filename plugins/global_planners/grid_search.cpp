#include "grid_search.hpp"

#include <c3to/error.hpp>

#include <chrono>
#include <cmath>
#include <sstream>

namespace c3to::global_planners {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string text(const Vec3& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

GlobalPlanResult failure(GlobalPlanStatus status, std::string message) {
  GlobalPlanResult r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

}  // namespace

void declare_grid_options(ParamSchema& s) {
  s.real("resolution", 0.2, "metres: edge of the grid cells the field is sampled on").min(0.01);
  s.real("robot_radius", 0.3, "metres: the vehicle's radius; the path keeps at least robot_radius + clearance").min(0.0);
  s.real("clearance", 0.0, "metres: extra margin on top of robot_radius").min(0.0);
  s.real("cost_weight", 1.0,
         "weight of the clearance cost: a segment costs length * (1 + cost_weight * exp(-cost_decay * (d - d_min))); "
         "0 gives the shortest path")
      .min(0.0);
  s.real("cost_decay", 2.0, "1/metres: how fast the clearance cost falls off with distance beyond d_min").min(0.0);
  s.flag("unknown_is_free", false,
         "cells the field reports as unknown are traversable (default: only observed cells are)");
  s.integer("max_expansions", 0, "stop the search after this many expansions with status expansion_limit; 0: no limit")
      .min(0);
}

GridOptions read_grid_options(const Params& p) {
  GridOptions o;
  o.resolution = p.real("resolution");
  o.robot_radius = p.real("robot_radius");
  o.clearance = p.real("clearance");
  o.cost_weight = p.real("cost_weight");
  o.cost_decay = p.real("cost_decay");
  o.unknown_is_free = p.flag("unknown_is_free");
  o.max_expansions = p.integer("max_expansions");
  return o;
}

const std::vector<Neighbour>& neighbours() {
  static const std::vector<Neighbour> table = [] {
    std::vector<Neighbour> n;
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          n.push_back({Eigen::Vector3i(dx, dy, dz), std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz))});
        }
      }
    }
    return n;
  }();
  return table;
}

bool SearchGrid::line_of_sight(const Eigen::Vector3i& a, const Eigen::Vector3i& b, double* cost) const {
  double weighted = 0.0;
  const bool clear = walk_segment(a, b, [&](const Eigen::Vector3i& c, double fraction) {
    if (!free(c)) return false;
    weighted += fraction * penalty[grid->index(c)];
    return true;
  });
  if (!clear) return false;
  const double length = (b - a).cast<double>().norm() * grid->resolution;
  *cost = length * (1.0 + cost_weight * weighted);
  return true;
}

GlobalPlanResult GridPlanner::plan(const GlobalPlanRequest& request) const {
  const auto t0 = Clock::now();
  const GridOptions& o = options_;
  const std::string who = name();
  if (!request.start.allFinite() || !request.goal.allFinite()) {
    return failure(GlobalPlanStatus::kInvalidInput, who + ": start and goal must be finite");
  }
  DistanceGrid sampled;
  const DistanceGrid* grid = request.grid;
  double grid_ms = 0.0;
  if (grid != nullptr) {
    if (std::abs(grid->resolution - o.resolution) > 1e-9 * o.resolution || grid->cell_count() == 0 ||
        grid->status.size() != grid->cell_count()) {
      return failure(GlobalPlanStatus::kInvalidInput,
                     who + ": the given grid has resolution " + std::to_string(grid->resolution) + " m and " +
                         std::to_string(grid->cell_count()) + " cells; expected the planner's resolution " +
                         std::to_string(o.resolution) + " m and matching distance and status arrays");
    }
  } else {
    if (request.field == nullptr) return failure(GlobalPlanStatus::kInvalidInput, who + ": the request has no field and no grid");
    const Aabb bounds = request.bounds.empty() ? request.field->bounds() : request.bounds;
    const auto tg = Clock::now();
    try {
      sampled = sample_distance_grid(*request.field, bounds, o.resolution);
    } catch (const Error& e) {
      return failure(GlobalPlanStatus::kInvalidInput, who + ": " + e.what());
    }
    grid_ms = ms_since(tg);
    grid = &sampled;
  }

  const auto ts = Clock::now();
  // Penalties: every point of a traversable cell keeps robot_radius + clearance (see the header).
  const double d_min = o.robot_radius + o.clearance + 0.5 * std::sqrt(3.0) * o.resolution;
  SearchGrid sg;
  sg.grid = grid;
  sg.cost_weight = o.cost_weight;
  sg.penalty.resize(grid->cell_count());
  for (std::size_t i = 0; i < grid->cell_count(); ++i) {
    const double d = grid->distance[i];
    const bool known = grid->status[i] == PointStatus::kObserved ||
                       (o.unknown_is_free && grid->status[i] == PointStatus::kUnknown);
    sg.penalty[i] = known && d >= d_min ? static_cast<float>(std::exp(-o.cost_decay * (d - d_min))) : -1.0f;
  }

  const auto check_end = [&](const Vec3& p, const char* what, GlobalPlanStatus status, std::size_t* index) {
    const Eigen::Vector3i c = grid->nearest_cell(p);
    if (!grid->contains(c)) {
      return failure(status, who + ": the " + what + " " + text(p) + " is outside the planning grid");
    }
    *index = grid->index(c);
    if (sg.penalty[*index] < 0.0f) {
      return failure(status, who + ": the " + what + " " + text(p) + " is blocked: grid distance " +
                                 std::to_string(grid->distance[*index]) + " m (" + to_string(grid->status[*index]) +
                                 "), traversable from " + std::to_string(d_min) + " m");
    }
    GlobalPlanResult ok;
    ok.status = GlobalPlanStatus::kFound;
    return ok;
  };
  std::size_t start = 0, goal = 0;
  GlobalPlanResult check = check_end(request.start, "start", GlobalPlanStatus::kStartBlocked, &start);
  if (check.status == GlobalPlanStatus::kFound) check = check_end(request.goal, "goal", GlobalPlanStatus::kGoalBlocked, &goal);
  if (check.status != GlobalPlanStatus::kFound) {
    check.grid_cells = grid->cell_count();
    check.grid_ms = grid_ms;
    check.total_ms = ms_since(t0);
    return check;
  }

  SearchOutcome outcome = search(sg, start, goal);
  GlobalPlanResult r;
  r.grid_cells = grid->cell_count();
  r.expansions = outcome.expansions;
  r.grid_ms = grid_ms;
  if (outcome.cells.empty()) {
    r.status = outcome.hit_limit ? GlobalPlanStatus::kExpansionLimit : GlobalPlanStatus::kNoPath;
    r.message = outcome.hit_limit ? who + ": stopped after " + std::to_string(outcome.expansions) + " expansions (max_expansions)"
                                  : who + ": no path: the goal is not reachable through cells with at least " +
                                        std::to_string(d_min) + " m clearance (" + std::to_string(outcome.expansions) +
                                        " cells searched)";
    r.search_ms = ms_since(ts);
    r.total_ms = ms_since(t0);
    return r;
  }

  // Waypoints: start, the cells (turning points only for lattice paths), goal.
  std::vector<Eigen::Vector3i> cells;
  for (std::size_t k = 0; k < outcome.cells.size(); ++k) {
    const Eigen::Vector3i c = grid->cell(outcome.cells[k]);
    if (merge_collinear() && cells.size() >= 2 && k + 1 < outcome.cells.size() &&
        (c - cells.back()) == (cells.back() - cells[cells.size() - 2])) {
      cells.back() = c;
      continue;
    }
    cells.push_back(c);
  }
  r.path.waypoints.push_back(request.start);
  for (const Eigen::Vector3i& c : cells) {
    const Vec3 p = grid->centre(c);
    if ((p - r.path.waypoints.back()).norm() > 1e-9) r.path.waypoints.push_back(p);
  }
  if ((request.goal - r.path.waypoints.back()).norm() > 1e-9) r.path.waypoints.push_back(request.goal);

  double min_d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < cells.size(); ++k) {
    walk_segment(cells[k], cells[k + 1], [&](const Eigen::Vector3i& c, double) {
      min_d = std::min(min_d, static_cast<double>(grid->distance[grid->index(c)]));
      return true;
    });
  }
  if (cells.size() == 1) min_d = grid->distance[grid->index(cells[0])];
  for (std::size_t k = 0; k + 1 < r.path.waypoints.size(); ++k) {
    r.length_m += (r.path.waypoints[k + 1] - r.path.waypoints[k]).norm();
  }
  r.status = GlobalPlanStatus::kFound;
  r.cost = outcome.cost;
  r.min_clearance_m = min_d;
  r.search_ms = ms_since(ts);
  r.total_ms = ms_since(t0);
  std::ostringstream m;
  m << who << ": path of " << r.path.waypoints.size() << " waypoints, " << r.length_m << " m, min grid clearance "
    << r.min_clearance_m << " m, " << r.expansions << " expansions over " << r.grid_cells << " cells";
  r.message = m.str();
  return r;
}

}  // namespace c3to::global_planners
