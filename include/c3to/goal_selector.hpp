#pragma once
// Local goal selection: which point of the global path the local trajectory aims for.

#include "c3to/distance_field.hpp"

#include <string>

namespace c3to {

struct GoalQuery {
  Vec3 position = Vec3::Zero();       ///< vehicle position, world frame
  const GlobalPath* path = nullptr;
  Aabb window;                        ///< local window, world frame, centred on `position`
  const DistanceField* field = nullptr;
};

struct LocalGoal {
  bool found = false;
  Vec3 goal = Vec3::Zero();           ///< world frame
  int waypoint_index = -1;            ///< index in the path, or -1 for a point between waypoints
  double clearance = 0.0;             ///< field distance at the goal
  /// "ok", "stepped_back", "best_clearance", or a failure: "no_waypoint_in_window",
  /// "invalid_path", "no_safe_goal".
  std::string status;
  std::string message;                ///< human-readable detail
};

class GoalSelector {
 public:
  virtual ~GoalSelector() = default;
  virtual LocalGoal select(const GoalQuery& query) const = 0;
};

}  // namespace c3to
