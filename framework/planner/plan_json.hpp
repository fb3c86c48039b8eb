// One plan as JSON: the part `c3to plan`'s result.json, a flight's plans.jsonl and anything else
// that records a PlanResult share, so that they name and compute every figure the same way.

#pragma once

#include "c3to/planner.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace c3to {

/// A vector as [x, y, z].
nlohmann::json vec3_json(const Vec3& v);

/// A number, or null when it is not finite (JSON has no NaN or infinity).
nlohmann::json finite_or_null(double v);

/// success, status, message, start state, warm start, coefficients, duration, `samples` as
/// [t, x, y, z], local goal and its status, robot radius, start clearance, the validation, the
/// stages, loop time, field queries, and the planning-field minimum clearance, largest speed and
/// acceleration of the attempted trajectory (planning_field_min_clearance_m, planned_max_speed,
/// planned_max_acceleration).
nlohmann::json plan_result_json(const PlanResult& result, const std::vector<TrajectorySample>& samples);

}  // namespace c3to
