#pragma once
// The verdict on a validated trajectory (validation.hpp): which status a plan ends with, and the
// message that says why.

#include "c3to/planner.hpp"

#include <limits>

namespace c3to::planner {

struct VerdictRules {
  double robot_radius = 0.0;
  bool unknown_is_free = false;
  double goal_tolerance = 0.05;  ///< PlannerOptions::goal_tolerance
  double v_max = std::numeric_limits<double>::infinity();
  double a_max = std::numeric_limits<double>::infinity();
};

/// The trajectory r.validation describes keeps the clearance (Validation::clearance_met), stays
/// in known space (unless unknown is free) and reaches the goal: accept()'s checks but the
/// dynamic limits.
bool geometry_passes(const PlanResult& r, const VerdictRules& rules);

/// kOk, or the first check the trajectory fails, in this order: the clearance (the escape rule
/// for an escape), known space, the goal tolerance, the dynamic limits (met with equality, up to
/// rounding, passes). Sets r.status and r.message; returns whether the plan stands.
bool accept(PlanResult& r, const VerdictRules& rules);

}  // namespace c3to::planner
