#include "c3to/flight_replanner.hpp"

#include "global_route.hpp"
#include "path_progress.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace c3to::flight {
namespace {

constexpr double kAtRestSpeed = 0.05;  // m/s

// The last waypoint of path[first..last] up to which every waypoint is in sight of `from`: the
// straight line to it keeps `radius` from everything the field has observed. Walking along the
// path and stopping at the first waypoint out of sight keeps a later leg that comes back into
// view (across a loop, through the next door) out of it.
std::size_t furthest_in_sight(const Vec3& from, const std::vector<Vec3>& path, std::size_t first, std::size_t last,
                              const DistanceField& field, double radius) {
  if (first > last) return first;
  const double spacing = std::max(0.02, radius / 2.0);
  std::vector<std::pair<std::size_t, Vec3>> samples;  // (waypoint, point on the line to it)
  for (std::size_t k = first; k <= last; ++k) {
    const int steps = std::max(1, static_cast<int>(std::ceil((path[k] - from).norm() / spacing)));
    for (int s = 1; s <= steps; ++s) samples.emplace_back(k, from + (path[k] - from) * (static_cast<double>(s) / steps));
  }
  Points points(3, static_cast<Eigen::Index>(samples.size()));
  for (std::size_t i = 0; i < samples.size(); ++i) points.col(static_cast<Eigen::Index>(i)) = samples[i].second;
  FieldSamples at;
  field.evaluate(points, at, false);
  std::size_t seen = first - 1;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::size_t k = samples[i].first;
    if (at.status[i] == PointStatus::kObserved && at.distance[static_cast<Eigen::Index>(i)] < radius) break;
    if (i + 1 == samples.size() || samples[i + 1].first != k) seen = k;
  }
  return seen;
}

}  // namespace

Replanner::Replanner(const PipelineConfig& config, const PluginRegistry& registry,
                     const PlannerOptions& planner_options, const FlightOptions& options)
    : options_(options),
      robot_radius_(config.robot_radius),
      window_size_(config.local_window_size),
      planner_(config, registry, planner_options) {}

bool Replanner::trajectory_failed(const PlanResult& result) {
  switch (result.status) {
    case PlanStatus::kInCollision:
    case PlanStatus::kEntersUnknown:
    case PlanStatus::kGoalNotReached:
    case PlanStatus::kDynamicLimits:
    case PlanStatus::kSolverFailed:
    case PlanStatus::kNonFinite: return result.goal.found;
    default: return false;
  }
}

Replan Replanner::plan(const VehicleState& state, GlobalRoute& route, PathProgress& progress,
                       const DistanceField& field, const WarmStart& warm, bool stalling) {
  const int revision = route.revision();
  route.replan_if_blocked(state.position, field, robot_radius_);
  // A vehicle stuck where its path leads nowhere (a corner the map now shows closed, a door it
  // cannot pass, a wall across a given path) asks once per stop for a new path from where it is.
  const bool at_rest = state.velocity.norm() < kAtRestSpeed;
  const bool stuck = stalling || (at_rest && failed_in_a_row_ >= options_.global_replan_when_stuck);
  if (!stuck) replanned_while_stuck_ = false;
  bool global_replan = false;
  if (options_.global_replan_when_stuck > 0 && stuck && !replanned_while_stuck_ && route.can_replan()) {
    replanned_while_stuck_ = true;
    global_replan = route.replan_from(state.position, field);
  }
  if (route.revision() != revision) progress.reset(route.path().waypoints, state.position);
  GlobalPath ahead;
  ahead.waypoints = progress.ahead(Aabb::from_centre(state.position, window_size_));
  Replan out = plan(state, ahead, field, warm);
  out.global_replan = global_replan;
  return out;
}

Replan Replanner::plan(const VehicleState& state, const GlobalPath& path, const DistanceField& field,
                       const WarmStart& warm) {
  Replan out;
  out.stuck = options_.detour_to_via_when_stuck > 0 && failed_in_a_row_ >= options_.detour_to_via_when_stuck &&
              state.velocity.norm() < kAtRestSpeed;
  PlanRequest request;
  if (out.stuck) request.detour_to_via = true;
  out.result = guarded_plan(state, path, field, warm, request, out.guard);
  if (!out.result.success && options_.nearer_goal_attempts > 0 && trajectory_failed(out.result)) {
    out.result = plan_nearer(state, path, field, warm, request, std::move(out.result), out.nearer_goal_attempts,
                             out.guard);
  }
  failed_in_a_row_ = out.result.success ? 0 : failed_in_a_row_ + 1;
  if (out.result.success && out.result.status == PlanStatus::kOk) replanned_while_stuck_ = false;
  return out;
}

PlanResult Replanner::plan_nearer(const VehicleState& state, const GlobalPath& path, const DistanceField& field,
                                  const WarmStart& warm, const PlanRequest& request, PlanResult failed,
                                  int& attempts, GuardCounts& guard) {
  const std::vector<Vec3>& w = path.waypoints;
  const std::size_t nearest = nearest_waypoint(w, state.position);
  // The failed goal's waypoint; a goal off the waypoints (the in-window path's point of largest
  // clearance) lies before the end of the in-window run from the nearest waypoint.
  std::size_t goal = nearest;
  if (failed.goal.waypoint_index >= 0) {
    goal = std::min(static_cast<std::size_t>(failed.goal.waypoint_index), w.size() - 1);
  } else {
    const Aabb window = Aabb::from_centre(state.position, window_size_);
    while (goal + 1 < w.size() && window.contains(w[goal + 1])) ++goal;
  }
  if (goal <= nearest + 1) return failed;
  // Furthest first: the furthest waypoint in sight, half way to the failed goal, a quarter of
  // the way ..., and the next waypoint last; at most nearer_goal_attempts of them, the next
  // waypoint always among them.
  std::vector<std::size_t> ends;
  const std::size_t in_sight = furthest_in_sight(state.position, w, nearest + 1, goal - 1, field, robot_radius_);
  if (in_sight > nearest + 1) ends.push_back(in_sight);
  for (std::size_t step = (goal - nearest) / 2; step > 1; step /= 2) {
    if (ends.empty() || nearest + step < ends.back()) ends.push_back(nearest + step);
  }
  ends.push_back(nearest + 1);
  const auto limit = static_cast<std::size_t>(options_.nearer_goal_attempts);
  if (ends.size() > limit) ends.erase(ends.begin() + static_cast<std::ptrdiff_t>(limit - 1), ends.end() - 1);

  GlobalPath nearer;
  for (std::size_t end : ends) {
    nearer.waypoints.assign(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(end) + 1);
    ++attempts;
    PlanResult result = guarded_plan(state, nearer, field, warm, request, guard);
    failed.loop_time_ms += result.loop_time_ms;  // the step's cost is every attempt's
    // Only a trajectory wholly in observed space: a nearer goal turns the vehicle harder than the
    // plan it replaces, and where the field only guesses (unknown space read as free, e.g. the
    // floor a LiDAR's rings never see below the vehicle) braking is the safer answer.
    if (result.success && result.status == PlanStatus::kOk && result.validation.unknown_samples == 0) {
      result.message = "nearer local goal, waypoint " + std::to_string(end) + " (waypoint " + std::to_string(goal) +
                       ": " + to_string(failed.status) + "): " + result.message;
      result.loop_time_ms = failed.loop_time_ms;
      return result;
    }
  }
  return failed;
}

PlanResult Replanner::guarded_plan(const VehicleState& state, const GlobalPath& path, const DistanceField& field,
                                   const WarmStart& warm, const PlanRequest& request, GuardCounts& counts) {
  PlanResult result = planner_.plan(state, path, field, warm, guard_.get(), request);
  const Validation& v = result.validation;
  if (guard_ && v.samples > 0 && v.clearance_met != v.planning_field_clearance_met) {
    ++(v.clearance_met ? counts.passes : counts.vetoes);
    if (!v.clearance_met) {
      result.message = "the guard field (" + guard_->describe() +
                       ") reads the trajectory closer than the robot radius where the planning field read it safe: " +
                       result.message;
    }
  }
  return result;
}

}  // namespace c3to::flight
