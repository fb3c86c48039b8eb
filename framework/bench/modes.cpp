// The registry of bench modes (a mode is one way of executing a run, see c3to::BenchMode) and
// what every mode does first.

#include "bench/modes.hpp"

#include "c3to/scenario.hpp"

namespace c3to {

PipelineConfig run_pipeline(const BenchConfiguration& configuration, const BenchScenario& scenario, std::uint64_t seed) {
  PipelineConfig pipeline = configuration.pipeline;
  substitute(pipeline, "scenario", scenario.file);
  substitute(pipeline, "seed", std::to_string(seed));
  return for_scenario(pipeline, scenario.scenario);
}

std::map<std::string, BenchModeFactory>& bench_modes() {
  static std::map<std::string, BenchModeFactory> modes = {
      {"plan", make_plan_mode},
      {"fly", make_fly_mode},
      {"accuracy", make_accuracy_mode},
  };
  return modes;
}

}  // namespace c3to
