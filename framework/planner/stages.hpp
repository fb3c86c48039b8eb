#pragma once
// The pipeline's stages: each a solver and its problem of weighted cost terms, created once from
// the pipeline and run in order for every solve of a plan.

#include "c3to/error.hpp"
#include "c3to/planner.hpp"
#include "c3to/plugin_registry.hpp"
#include "planner/stage_problem.hpp"

#include <memory>
#include <string>
#include <vector>

namespace c3to::planner {

/// registry.create<Interface>(name, params), its error prefixed with `where` (the pipeline entry).
template <class Interface>
std::unique_ptr<Interface> create(const PluginRegistry& registry, const std::string& name, const Params& params,
                                  const std::string& where) {
  try {
    return registry.create<Interface>(name, params);
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
}

class Stages {
 public:
  /// Creates every stage's solver and cost terms (throws c3to::Error naming the entry).
  Stages(const PipelineConfig& config, const PluginRegistry& registry);

  /// The stages in order from `x`, each from the previous result (x holds the last); a StageResult
  /// per stage run is appended to r.stages and r.attempted_parameters follows x. Ends the plan
  /// (kNonFinite, kSolverFailed) at a stage that met a non-finite value or returned one.
  bool run(PlanningContext& context, Eigen::VectorXd& x, const DistanceField& field, PlanResult& r);

 private:
  struct Stage {
    std::string name;
    std::unique_ptr<Optimizer> solver;
    std::unique_ptr<StageProblem> problem;
  };
  std::vector<Stage> stages_;
};

}  // namespace c3to::planner
