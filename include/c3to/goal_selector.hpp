#pragma once
// Local goal selection: which point of the global path the local trajectory aims for.

#include "c3to/distance_field.hpp"
#include "c3to/interface_kind.hpp"

#include <string>

namespace c3to {

/// The goal selector's answer. The first five are found goals (LocalGoal::found is true), the
/// rest failures; the planner maps each to a PlanStatus without going through text.
enum class GoalStatus {
  kOk,                  ///< the furthest candidate is a safe goal: the furthest in-window waypoint or, for
                        ///< furthest_safe_waypoint's window_exit, the point where the path leaves the
                        ///< window (or, with side_search, a safe point beside the unsafe furthest one)
  kSteppedBack,         ///< the furthest is unsafe: an earlier waypoint (with window_exit, an earlier
                        ///< path point, sampled along the segments) is the goal
  kBestClearance,       ///< no waypoint is safe: the path point of largest clearance (waypoint_index -1)
  kAtGoal,              ///< the path ends at the vehicle (nothing to fly to): the goal is the vehicle position
  kBackToPath,          ///< the path lies outside the local window: the goal is the window's point nearest it
  kInvalidPath,         ///< empty path, a non-finite waypoint or a non-finite position
  kNoWaypointInWindow,  ///< the waypoint nearest the vehicle lies outside the local window
  kNoSafeGoal,          ///< no point of the in-window path has the required clearance in known space
};

/// "ok", "stepped_back", "best_clearance", "at_goal", "back_to_path", "invalid_path",
/// "no_waypoint_in_window", "no_safe_goal".
const char* to_string(GoalStatus status);

struct GoalQuery {
  Vec3 position = Vec3::Zero();       ///< vehicle position, world frame
  const GlobalPath* path = nullptr;
  Aabb window;                        ///< local window, world frame, centred on `position`
  const DistanceField* field = nullptr;
  /// Metres (default 0): the vehicle's radius. A safe goal has at least this much field
  /// distance plus the selector's own margin; the planner passes the pipeline's robot_radius.
  double robot_radius = 0.0;
  /// Default false: points whose field status is kUnknown or kOutside are never goals. True
  /// (the pipeline's unknown_is_free) treats them as free space with the distance the field reads.
  bool unknown_is_free = false;
  /// Index of the path waypoint nearest `position` when the caller has computed it (the planner
  /// does, once per plan); -1 (default): the selector computes it.
  int nearest_waypoint = -1;
};

struct LocalGoal {
  bool found = false;                 ///< status is kOk, kSteppedBack, kBestClearance, kAtGoal or kBackToPath
  Vec3 goal = Vec3::Zero();           ///< world frame
  /// Where the goal lies along the path: the index of the first waypoint at or after it, so that
  /// a goal at waypoint i has index i and a goal between waypoints i-1 and i (a point sampled on
  /// that segment, or the path's exit point from the window on it) has index i. The planner fits
  /// the path's waypoints from the one nearest the vehicle up to waypoint_index - 1, then the
  /// goal. -1: the goal is not placed along the path (kBestClearance between waypoints,
  /// kBackToPath, kAtGoal): only the goal is fitted.
  int waypoint_index = -1;
  double clearance = 0.0;             ///< field distance at the goal
  GoalStatus status = GoalStatus::kNoSafeGoal;
  std::string message;                ///< human-readable detail
};

class GoalSelector {
 public:
  virtual ~GoalSelector() = default;
  /// Never throws for bad input (that is a failure status); throws c3to::Error only for a query
  /// without path or field.
  virtual LocalGoal select(const GoalQuery& query) const = 0;
};

template <> struct InterfaceKind<GoalSelector> { static constexpr const char* value = "goal_selector"; };

}  // namespace c3to
