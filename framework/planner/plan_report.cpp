// PlanResult::report(): the human summary of one plan, in the manner of Ceres's FullReport.

#include "c3to/planner.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <sstream>

namespace c3to {

namespace {

std::string format(const char* pattern, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* pattern, ...) {
  char buffer[512];
  va_list args;
  va_start(args, pattern);
  std::vsnprintf(buffer, sizeof(buffer), pattern, args);
  va_end(args);
  return buffer;
}

std::string vec(const Vec3& v) { return format("[%.3f, %.3f, %.3f]", v.x(), v.y(), v.z()); }

/// A solver's cost, or "-" when it could not be evaluated.
std::string cost(double value) { return std::isfinite(value) ? format("%.6e", value) : std::string("-"); }

}  // namespace

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kAtGoal: return "at_goal";
    case PlanStatus::kInvalidStart: return "invalid_start";
    case PlanStatus::kStartUnknown: return "start_unknown";
    case PlanStatus::kStartInCollision: return "start_in_collision";
    case PlanStatus::kInvalidPath: return "invalid_path";
    case PlanStatus::kNoWaypointInWindow: return "no_waypoint_in_window";
    case PlanStatus::kNoSafeGoal: return "no_safe_goal";
    case PlanStatus::kNonFinite: return "non_finite";
    case PlanStatus::kSolverFailed: return "solver_failed";
    case PlanStatus::kInCollision: return "in_collision";
    case PlanStatus::kEntersUnknown: return "enters_unknown";
    case PlanStatus::kGoalNotReached: return "goal_not_reached";
    case PlanStatus::kDynamicLimits: return "dynamic_limits_exceeded";
  }
  return "?";
}

std::string PlanResult::report() const {
  std::ostringstream s;
  s << "\nc3to plan report\n----------------\n";
  s << format("%-28s%s (%s)\n", "Status", to_string(status), success ? "success" : "FAILED");
  s << format("%-28s%s\n", "Message", message.c_str());
  s << format("%-28s%s, clearance %.3f m%s\n", "Start", vec(start).c_str(), start_clearance,
              escape ? " (within the robot radius: an escape)" : "");
  s << format("%-28s%.3f m\n", "Robot radius", robot_radius);
  if (goal.found) {
    s << format("%-28s%s  %s, waypoint %d, clearance %.3f m\n", "Local goal", vec(goal.goal).c_str(),
                to_string(goal.status), goal.waypoint_index, goal.clearance);
  } else {
    s << format("%-28s none (%s)\n", "Local goal", goal.message.empty() ? "not selected" : to_string(goal.status));
  }
  s << format("%-28s%d\n", "Waypoints fitted", num_waypoints);
  if (detours_tried > 0) {
    s << format("%-28s%d tried, %s\n", "Detours", detours_tried,
                detour == 0 ? "none kept the clearance"
                : ends_at_via() ? ("the trajectory is detour " + std::to_string(detour) + ", ending at its via point " + vec(end)).c_str()
                                : ("the trajectory is detour " + std::to_string(detour)).c_str());
  }
  s << format("%-28s%.3f s\n", "Duration (time scale)", duration_s);

  if (!stages.empty()) {
    s << format("\n%-10s %-30s %5s %6s %13s %13s %-22s %9s %8s\n", "Stage", "Solver", "Iter", "Evals", "Initial cost",
                "Final cost", "Termination", "Time (ms)", "Queries");
    for (const StageResult& stage : stages) {
      const SolveSummary& m = stage.summary;
      s << format("%-10s %-30s %5d %6d %13s %13s %-22s %9.3f %8ld\n", stage.name.c_str(), m.solver.c_str(),
                  m.iterations, m.evaluations, cost(m.cost_initial).c_str(), cost(m.cost_final).c_str(),
                  m.termination.c_str(), m.time_ms, stage.field.calls);
      if (m.constraint_violation != 0.0) s << format("%-10s constraint violation %.3e\n", "", m.constraint_violation);
      if (!stage.non_finite.empty()) s << format("%-10s non-finite: %s\n", "", stage.non_finite.c_str());
    }
  }
  s << "\n";
  if (validation.samples > 0) {
    const Validation& v = validation;
    s << format("%-28s%.3f m at tau %.3f, world %s (%s)%s\n", "Min clearance (planning)", v.min_clearance,
                v.min_clearance_tau, vec(v.min_clearance_position).c_str(), to_string(v.min_clearance_status),
                success ? "" : ", attempted trajectory");
    s << format("%-28s%d, <= %.3f m apart, %d unknown or outside (%.1f%%)\n", "Validation samples", v.samples,
                v.spacing_m, v.unknown_samples, 100.0 * v.unknown_share);
    s << format("%-28s%.4f m\n", "Goal error", goal_error_m);
  }
  const double share = loop_time_ms > 0.0 ? 100.0 * field.time_ms / loop_time_ms : 0.0;
  s << format("%-28s%ld calls, %ld points, %.3f ms (%.1f%% of the loop)\n", "Field queries", field.calls, field.points,
              field.time_ms, share);
  s << format("%-28s%.3f ms\n", "Goal selection", goal_selection_ms);
  double stage_ms = 0.0;
  for (const StageResult& stage : stages) stage_ms += stage.summary.time_ms;
  s << format("%-28s%.3f ms\n", "Stages", stage_ms);
  s << format("%-28s%.3f ms\n", "Validation", validation_ms);
  s << format("%-28s%.3f ms\n", "Loop time", loop_time_ms);
  return s.str();
}

}  // namespace c3to
