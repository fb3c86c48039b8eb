#include "planner/plan_json.hpp"

#include <cmath>

namespace c3to {

using nlohmann::json;

json vec3_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

namespace {

json validation_json(const Validation& v) {
  if (v.samples == 0) return nullptr;
  return {{"samples", v.samples},
          {"spacing_m", v.spacing_m},
          {"min_clearance_m", finite_or_null(v.min_clearance)},
          {"min_clearance_tau", v.min_clearance_tau},
          {"min_clearance_position", vec3_json(v.min_clearance_position)},
          {"min_clearance_status", to_string(v.min_clearance_status)},
          {"unknown_samples", v.unknown_samples},
          {"unknown_share", finite_or_null(v.unknown_share)},
          {"clearance_met", v.clearance_met},
          {"first_short_tau", v.first_short_tau}};
}

json stage_json(const StageResult& s) {
  return {{"name", s.name},
          {"solver", s.summary.solver},
          {"iterations", s.summary.iterations},
          {"evaluations", s.summary.evaluations},
          {"termination", s.summary.termination},
          {"cost_initial", finite_or_null(s.summary.cost_initial)},
          {"cost_final", finite_or_null(s.summary.cost_final)},
          {"constraint_violation", s.summary.constraint_violation},
          {"time_ms", s.summary.time_ms},
          {"field_queries", s.field.calls},
          {"non_finite", s.non_finite.empty() ? json(nullptr) : json(s.non_finite)}};
}

}  // namespace

json plan_result_json(const PlanResult& r, const std::vector<TrajectorySample>& samples) {
  json j;
  j["success"] = r.success;
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  j["start"] = vec3_json(r.start_state.position);
  j["start_velocity"] = vec3_json(r.start_state.velocity);
  j["start_acceleration"] = vec3_json(r.start_state.acceleration);
  j["warm_started"] = r.warm_started;
  j["time_scale_solves"] = r.time_scale_solves;
  j["detour"] = r.detour;
  j["detours_tried"] = r.detours_tried;
  j["ends_at_via"] = r.ends_at_via();
  j["end"] = r.end.allFinite() ? vec3_json(r.end) : json(nullptr);
  j["coefficients"] = r.coefficients;  // per axis x, y, z: highest order first, constant last
  j["duration_s"] = r.duration_s;
  json points = json::array();
  for (const TrajectorySample& s : samples) points.push_back({s.t, s.position.x(), s.position.y(), s.position.z()});
  j["samples"] = points;
  j["local_goal"] = r.goal.found ? vec3_json(r.goal.goal) : json(nullptr);
  j["goal_status"] = to_string(r.goal.status);
  j["robot_radius_m"] = r.robot_radius;
  j["start_clearance_m"] = finite_or_null(r.start_clearance);
  j["escape"] = r.escape;
  j["validation"] = validation_json(r.validation);
  json stages = json::array();
  for (const StageResult& s : r.stages) stages.push_back(stage_json(s));
  j["stages"] = stages;
  j["loop_time_ms"] = r.loop_time_ms;
  j["field_queries"] = r.field.calls;
  j["field_points"] = r.field.points;
  j["field_time_ms"] = r.field.time_ms;
  j["planning_field_min_clearance_m"] = finite_or_null(r.min_clearance_planned);
  j["planned_max_speed"] = finite_or_null(r.max_speed);
  j["planned_max_acceleration"] = finite_or_null(r.max_acceleration);
  return j;
}

}  // namespace c3to
