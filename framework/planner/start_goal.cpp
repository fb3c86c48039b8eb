#include "planner/start_goal.hpp"

#include "c3to/timing.hpp"

#include <chrono>
#include <cmath>

namespace c3to::planner {

namespace {

/// The plan status of a goal selector's failure (found goals never reach this).
PlanStatus goal_failure_status(GoalStatus status) {
  switch (status) {
    case GoalStatus::kInvalidPath: return PlanStatus::kInvalidPath;
    case GoalStatus::kNoWaypointInWindow: return PlanStatus::kNoWaypointInWindow;
    default: return PlanStatus::kNoSafeGoal;
  }
}

bool is_found(GoalStatus status) {
  return status == GoalStatus::kOk || status == GoalStatus::kSteppedBack || status == GoalStatus::kBestClearance ||
         status == GoalStatus::kAtGoal || status == GoalStatus::kBackToPath;
}

/// kStartUnknown for a start the field does not know: where it lies and how to fix it.
bool fail_unknown_start(PlanCall& p, const PipelineConfig& config, PointStatus status, double d) {
  // Outside the bounds the fix is a field that covers the start: planning from space the
  // field does not describe (unknown_is_free) would only hide that.
  std::string where = "unknown space";
  std::string hint = "set unknown_is_free: true in the pipeline to plan from it anyway";
  if (status == PointStatus::kOutside) {
    where = "space outside the field's bounds " + position(p.field.bounds().min) + " .. " +
            position(p.field.bounds().max);
    const char* keys = config.field.params.has("bounds_min") ? "bounds_min / bounds_max" : "e.g. bounds_margin";
    hint = "widen the field's bounds to contain it (" + std::string(keys) + " in the params of field '" +
           config.field.plugin + "')";
  }
  return fail(p.r, PlanStatus::kStartUnknown,
              "the start " + position(p.start) + " lies in " + where + " (field status " + to_string(status) +
                  ", distance read " + metres(d) + "); " + hint);
}

}  // namespace

bool check_start(PlanCall& p, const PipelineConfig& config, bool escape, FieldScratch& scratch) {
  if (!p.start.allFinite()) return fail(p.r, PlanStatus::kInvalidStart, "the start position is not finite");
  if (p.fixed_start && !(p.state.velocity.allFinite() && p.state.acceleration.allFinite())) {
    return fail(p.r, PlanStatus::kInvalidStart, "the start velocity or acceleration is not finite");
  }
  scratch.points.resize(3, 1);
  scratch.points.col(0) = p.start;
  p.field.evaluate(scratch.points, scratch.samples, false);
  const double d = scratch.samples.distance[0];
  const PointStatus status = scratch.samples.status[0];
  p.r.start_clearance = d;
  if (status != PointStatus::kObserved && !config.unknown_is_free) return fail_unknown_start(p, config, status, d);
  // Within the robot radius but outside obstacles: an escape (see PlannerOptions::escape).
  if (escape && d > 0.0 && d < config.robot_radius) {
    p.r.escape = true;
    return true;
  }
  if (!(d >= config.robot_radius)) {
    return fail(p.r, PlanStatus::kStartInCollision,
                d < 0.0 || !std::isfinite(d)
                    ? "the start lies inside an obstacle (field distance " + metres(d) + ")"
                    : "the start is " + metres(d) + " from an obstacle, closer than the robot radius " +
                          metres(config.robot_radius));
  }
  return true;
}

bool select_goal(PlanCall& p, const PipelineConfig& config, GoalSelector& selector) {
  const auto begin = std::chrono::steady_clock::now();
  const std::vector<Vec3>& w = p.path.waypoints;
  if (!w.empty()) {
    p.nearest = 0;
    for (std::size_t i = 1; i < w.size(); ++i) {
      if ((w[i] - p.start).squaredNorm() < (w[static_cast<std::size_t>(p.nearest)] - p.start).squaredNorm()) {
        p.nearest = static_cast<int>(i);
      }
    }
  }
  GoalQuery query;
  query.position = p.start;
  query.path = &p.path;
  query.window = Aabb::from_centre(p.start, config.local_window_size);
  query.field = &p.field;
  query.robot_radius = config.robot_radius;
  query.unknown_is_free = config.unknown_is_free;
  query.nearest_waypoint = p.nearest;
  p.r.goal = selector.select(query);
  p.r.goal_selection_ms = ms_since(begin);
  const LocalGoal& goal = p.r.goal;
  if (!is_found(goal.status)) {
    return fail(p.r, goal_failure_status(goal.status), std::string(to_string(goal.status)) + ": " + goal.message);
  }
  if (!goal.goal.allFinite()) {
    return fail(p.r, PlanStatus::kNoSafeGoal, "the goal selector returned a non-finite goal: " + goal.message);
  }
  if (goal.status == GoalStatus::kAtGoal || (goal.goal - p.start).norm() < 1e-6) {
    p.r.status = PlanStatus::kAtGoal;
    p.r.message = "the vehicle is at the local goal: hold position (" + goal.message + ")";
    return false;
  }
  return true;
}

void collect_waypoints(const PlanCall& p, PlanningContext& context) {
  context.waypoints.clear();
  const std::vector<Vec3>& w = p.path.waypoints;
  const LocalGoal& goal = p.r.goal;
  if (goal.waypoint_index >= 0 && p.nearest >= 0) {
    const auto nearest = static_cast<std::size_t>(p.nearest);
    const auto goal_index = static_cast<std::size_t>(goal.waypoint_index);
    for (std::size_t i = nearest; i < goal_index; ++i) {
      // The nearest waypoint may lie behind the vehicle: fit it only when it is still ahead.
      const bool ahead = i > nearest || (w[i + 1] - w[i]).dot(w[i] - p.start) > 0.0;
      if (ahead && (w[i] - p.start).norm() > 1e-6) context.waypoints.push_back(w[i] - p.start);
    }
  }
  context.waypoints.push_back(goal.goal - p.start);
  context.goal_is_final = !w.empty() && (goal.goal - w.back()).norm() < 1e-9;
  set_waypoint_taus(context);
}

void set_waypoint_taus(PlanningContext& context) {
  context.waypoint_taus.resize(context.waypoints.size());
  double total = 0.0;
  Vec3 previous = Vec3::Zero();
  for (std::size_t i = 0; i < context.waypoints.size(); ++i) {
    total += (context.waypoints[i] - previous).norm();
    context.waypoint_taus[i] = total;
    previous = context.waypoints[i];
  }
  for (double& tau : context.waypoint_taus) tau /= total;
  context.waypoint_taus.back() = 1.0;
  context.chord_length = total;
}

}  // namespace c3to::planner
