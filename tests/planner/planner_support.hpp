#pragma once
// Shared set-up of the planner tests: the build's plugins, the example pipelines and scenarios.

#include "c3to/builtin.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/planner.hpp"
#include "c3to/scenario.hpp"

#include <ostream>
#include <string>

namespace c3to {

// Readable enums in GoogleTest's failure messages.
inline void PrintTo(PlanStatus status, std::ostream* os) { *os << to_string(status); }
inline void PrintTo(GoalStatus status, std::ostream* os) { *os << to_string(status); }
inline void PrintTo(PointStatus status, std::ostream* os) { *os << to_string(status); }

}  // namespace c3to

namespace c3to::test {

inline std::string example(const std::string& relative) { return std::string(C3TO_SOURCE_DIR) + "/examples/" + relative; }

inline const std::string kS1 = example("scenarios/s1_corridor_one_obstacle.yaml");
inline const std::string kS2 = example("scenarios/s2_corridor_obstacles.yaml");
inline const std::string kPoles = example("scenarios/pole_field.yaml");

/// A registry with the build tree's plugins and the built-in terms.
inline PluginRegistry& registry() {
  return default_registry();
}

/// An example pipeline; with `world_file` (a scenario or world file listing primitives) its
/// analytic field serves that world.
inline PipelineConfig pipeline(const std::string& name, const std::string& world_file = "") {
  PipelineConfig config = load_pipeline(example("pipelines/" + name), registry());
  if (!world_file.empty()) config.ground_truth = load_ground_truth(world_file);
  return config;
}

/// Sets a parameter of the first cost term `term` of stage `stage`.
inline void set_term_param(PipelineConfig& config, std::size_t stage, const std::string& term, const std::string& name,
                           ParamValue value) {
  for (CostConfig& cost : config.stages.at(stage).costs) {
    if (cost.term == term) {
      cost.params.set(name, std::move(value));
      return;
    }
  }
  throw Error("no term " + term);
}

}  // namespace c3to::test
