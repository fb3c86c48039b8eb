#include "planner/stages.hpp"

#include "planner/plan_call.hpp"

namespace c3to::planner {

Stages::Stages(const PipelineConfig& config, const PluginRegistry& registry) {
  for (const StageConfig& stage : config.stages) {
    std::vector<WeightedTerm> terms;
    for (const CostConfig& cost : stage.costs) {
      terms.push_back(WeightedTerm{cost.term, create<CostTerm>(registry, cost.term, cost.params, cost.where),
                                   cost.weight, cost.constraint});
    }
    stages_.push_back(Stage{stage.name,
                            create<Optimizer>(registry, stage.solver.plugin, stage.solver.params, stage.solver.where),
                            std::make_unique<StageProblem>(std::move(terms))});
  }
}

bool Stages::run(PlanningContext& context, Eigen::VectorXd& x, const DistanceField& field, PlanResult& r) {
  context.initial_parameters = &x;
  for (Stage& stage : stages_) {
    stage.problem->setup(context, field);
    StageResult s;
    s.name = stage.name;
    s.summary = stage.solver->solve(*stage.problem, x);
    s.field = stage.problem->field_stats();
    s.non_finite = stage.problem->non_finite_reason();
    r.stages.push_back(std::move(s));
    const StageResult& done = r.stages.back();
    r.attempted_parameters = x;
    if (!done.non_finite.empty()) {
      return fail(r, PlanStatus::kNonFinite, "stage '" + stage.name + "' (" + done.summary.solver +
                                                 ") stopped: " + done.non_finite + ": hold position");
    }
    if (!x.allFinite()) {
      return fail(r, PlanStatus::kSolverFailed, "stage '" + stage.name + "' (" + done.summary.solver +
                                                    ") returned non-finite parameters: " + done.summary.message);
    }
  }
  context.initial_parameters = nullptr;
  return true;
}

}  // namespace c3to::planner
