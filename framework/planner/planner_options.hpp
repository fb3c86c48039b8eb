#pragma once
// What a Planner derives from its options and pipeline once, at construction.

#include "planner/verdict.hpp"

namespace c3to::planner {

/// Throws c3to::Error naming the option (or the pipeline's robot_radius) out of its range.
void check_options(const PlannerOptions& options, const PipelineConfig& config);

/// The rules of the verdict, with the limits of the time scale and of validation: the pipeline's
/// dynamic_limits v_max / a_max (the last configured), else the options'.
VerdictRules verdict_rules(const PlannerOptions& options, const PipelineConfig& config);

}  // namespace c3to::planner
