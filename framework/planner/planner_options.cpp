#include "planner/planner_options.hpp"

#include "c3to/error.hpp"

#include <cmath>

namespace c3to::planner {

void check_options(const PlannerOptions& options, const PipelineConfig& config) {
  if (!(options.validation_spacing > 0.0) || !std::isfinite(options.validation_spacing)) {
    throw Error("planner: validation_spacing must be a finite length > 0 m");
  }
  if (!(options.goal_tolerance > 0.0)) throw Error("planner: goal_tolerance must be > 0");
  if (!(options.nominal_speed > 0.0)) throw Error("planner: nominal_speed must be > 0");
  if (!(options.v_max > 0.0) || !(options.a_max > 0.0)) {
    throw Error("planner: v_max and a_max must be > 0 (infinite: no limit)");
  }
  if (!(options.limits_horizon_s > 0.0)) throw Error("planner: limits_horizon_s must be > 0 (infinite: the whole plan)");
  if (!(options.escape_tolerance >= 0.0) || !std::isfinite(options.escape_tolerance)) {
    throw Error("planner: escape_tolerance must be a finite length >= 0 m");
  }
  if (options.detours < 0 || options.detours > 4) throw Error("planner: detours must be 0 to 4");
  if (!(options.detour_clearance >= 0.0) || !std::isfinite(options.detour_clearance)) {
    throw Error("planner: detour_clearance must be a finite length >= 0 m");
  }
  if (!(options.detour_max_offset >= 0.1) || !std::isfinite(options.detour_max_offset)) {
    throw Error("planner: detour_max_offset must be a finite length >= 0.1 m");
  }
  if (!(config.robot_radius >= 0.0) || !std::isfinite(config.robot_radius)) {
    throw Error(config.source + ": robot_radius must be a finite length >= 0 m");
  }
}

VerdictRules verdict_rules(const PlannerOptions& options, const PipelineConfig& config) {
  VerdictRules rules{config.robot_radius, config.unknown_is_free, options.goal_tolerance, options.v_max,
                              options.a_max};
  for (const StageConfig& stage : config.stages) {
    for (const CostConfig& cost : stage.costs) {
      if (cost.term != "dynamic_limits") continue;
      rules.v_max = cost.params.real("v_max");
      rules.a_max = cost.params.real("a_max");
    }
  }
  return rules;
}

}  // namespace c3to::planner
