// A third-party goal selector: the waypoint `lookahead` places after the one nearest the vehicle,
// clipped to the last in-window waypoint. It does not look at the field's clearance, so it is a
// teaching example, not a safe choice.
#include <c3to/goal_selector.hpp>
#include <c3to/plugin.hpp>

#include "example_classes.hpp"

namespace example {

void NextWaypoint::declare(c3to::ParamSchema& s) {
  s.integer("lookahead", 2, "waypoints ahead of the nearest one").min(1);
}

NextWaypoint::NextWaypoint(const c3to::Params& p) : lookahead_(static_cast<std::size_t>(p.integer("lookahead"))) {}

c3to::LocalGoal NextWaypoint::select(const c3to::GoalQuery& q) const {
  c3to::LocalGoal goal;
  if (q.path == nullptr || q.path->waypoints.empty()) {
    goal.status = c3to::GoalStatus::kInvalidPath;
    goal.message = "the global path is empty";
    return goal;
  }
  const std::vector<c3to::Vec3>& w = q.path->waypoints;
  std::size_t nearest = 0;
  for (std::size_t i = 1; i < w.size(); ++i) {
    if ((w[i] - q.position).squaredNorm() < (w[nearest] - q.position).squaredNorm()) nearest = i;
  }
  if (!q.window.contains(w[nearest])) {
    goal.status = c3to::GoalStatus::kNoWaypointInWindow;
    goal.message = "the nearest waypoint is outside the local window";
    return goal;
  }
  std::size_t chosen = nearest;
  while (chosen + 1 < w.size() && chosen < nearest + lookahead_ && q.window.contains(w[chosen + 1])) ++chosen;
  goal.found = true;
  goal.goal = w[chosen];
  goal.waypoint_index = static_cast<int>(chosen);
  goal.status = c3to::GoalStatus::kOk;
  goal.message = "waypoint " + std::to_string(chosen);
  return goal;
}

}  // namespace example
