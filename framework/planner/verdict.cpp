#include "planner/verdict.hpp"

#include "planner/plan_call.hpp"

#include <cmath>
#include <cstdio>

namespace c3to::planner {

namespace {

std::string last_termination(const PlanResult& r) {
  return r.stages.empty() ? std::string("no stage") : r.stages.back().summary.termination;
}

/// kInCollision: where the trajectory comes too close, and for an escape which rule it broke.
bool fail_clearance(PlanResult& r, const VerdictRules& rules, const std::string& ended) {
  const Validation& v = r.validation;
  const std::string where = " at tau " + std::to_string(v.min_clearance_tau) + " (world " +
                            position(v.min_clearance_position) + ")";
  if (r.escape) {
    return fail(r, PlanStatus::kInCollision,
                "the escape from a start " + metres(r.start_clearance) + " from an obstacle (robot radius " +
                    metres(rules.robot_radius) + ") comes closer than the start, or back within the radius, at tau " +
                    std::to_string(v.first_short_tau) + "; the closest sample is " + metres(v.min_clearance) + where +
                    ended);
  }
  return fail(r, PlanStatus::kInCollision,
              v.min_clearance < 0.0 || !std::isfinite(v.min_clearance)
                  ? "the optimised trajectory enters an obstacle (field distance " + metres(v.min_clearance) + where +
                        ")" + ended
                  : "the optimised trajectory passes " + metres(v.min_clearance) + " from an obstacle" + where +
                        ", closer than the robot radius " + metres(rules.robot_radius) + ended);
}

}  // namespace

bool geometry_passes(const PlanResult& r, const VerdictRules& rules) {
  const Validation& v = r.validation;
  return v.clearance_met && (v.unknown_samples == 0 || rules.unknown_is_free) && r.goal_error_m <= rules.goal_tolerance;
}

bool accept(PlanResult& r, const VerdictRules& rules) {
  const Validation& v = r.validation;
  const std::string ended = "; last stage ended by " + last_termination(r) + ": hold position";
  if (!v.clearance_met) return fail_clearance(r, rules, ended);
  if (v.unknown_samples > 0 && !rules.unknown_is_free) {
    return fail(r, PlanStatus::kEntersUnknown,
                "the optimised trajectory leaves known space: " + std::to_string(v.unknown_samples) + " of " +
                    std::to_string(v.samples) + " validation samples are unknown or outside the field, the first at tau " +
                    std::to_string(v.first_unknown_tau) + ended);
  }
  if (!(r.goal_error_m <= rules.goal_tolerance)) {
    return fail(r, PlanStatus::kGoalNotReached,
                "the trajectory ends " + std::to_string(r.goal_error_m) + " m from the local goal (tolerance " +
                    std::to_string(rules.goal_tolerance) + " m)" + ended);
  }
  // Sampled maxima: a limit met with equality (up to rounding) is not a violation.
  if (r.max_speed > rules.v_max * (1.0 + 1e-6) || r.max_acceleration > rules.a_max * (1.0 + 1e-6)) {
    char text[200];
    std::snprintf(text, sizeof(text),
                  "the trajectory breaks the dynamic limits: %.3f m/s (v_max %.3f), %.3f m/s^2 (a_max %.3f)",
                  r.max_speed, rules.v_max, r.max_acceleration, rules.a_max);
    return fail(r, PlanStatus::kDynamicLimits, text + ended);
  }
  r.status = PlanStatus::kOk;
  r.message = std::string("goal ") + to_string(r.goal.status) + ": " + r.goal.message;
  if (r.ends_at_via()) {
    r.message = "detour " + std::to_string(r.detour) + " ends at its via point " + position(r.end) +
                ", short of the local goal (no trajectory to the goal kept the clearance); " + r.message;
  }
  return true;
}

}  // namespace c3to::planner
