#pragma once
// The bench modes compiled into the framework.

#include "c3to/bench.hpp"

namespace c3to {

/// The configuration's pipeline for the scenario (for_scenario: its ground truth, the vehicle's
/// radius, ${scenario} the scenario file) with ${seed} substituted.
PipelineConfig run_pipeline(const BenchConfiguration& configuration, const BenchScenario& scenario, std::uint64_t seed);

/// `plan`: repeated warm single plans on one field per run (plan_mode.cpp).
std::unique_ptr<BenchMode> make_plan_mode();
/// `fly`: one closed-loop flight per run (fly_mode.cpp).
std::unique_ptr<BenchMode> make_fly_mode();
/// `accuracy`: one field per run against the exact ground truth on a grid (accuracy_mode.cpp).
std::unique_ptr<BenchMode> make_accuracy_mode();

}  // namespace c3to
