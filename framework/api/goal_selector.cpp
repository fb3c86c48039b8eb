#include "c3to/goal_selector.hpp"

namespace c3to {

const char* to_string(GoalStatus status) {
  switch (status) {
    case GoalStatus::kOk: return "ok";
    case GoalStatus::kSteppedBack: return "stepped_back";
    case GoalStatus::kBestClearance: return "best_clearance";
    case GoalStatus::kAtGoal: return "at_goal";
    case GoalStatus::kBackToPath: return "back_to_path";
    case GoalStatus::kInvalidPath: return "invalid_path";
    case GoalStatus::kNoWaypointInWindow: return "no_waypoint_in_window";
    case GoalStatus::kNoSafeGoal: return "no_safe_goal";
  }
  return "?";
}

}  // namespace c3to
