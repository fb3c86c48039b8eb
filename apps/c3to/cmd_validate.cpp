// `c3to validate PIPELINE.yaml [--scenario S] [--schema-only]`: checks a pipeline the way `plan`
// uses it. By default it builds every component (the field opens its files and checks them, the
// planner creates the trajectory, goal selector, cost terms and solvers); with a scenario it also
// plans once from the scenario's start state as `plan` does, which is where a solver refuses a
// constraint it cannot handle. --schema-only stops
// after the schema check. Exit 0 when valid (and the trial plan, if any, succeeds), 1 when the
// pipeline is valid but its trial plan fails (a valid pipeline that cannot plan the scenario is
// not one to fly), 2 with the first error.

#include "commands.hpp"

#include "c3to/builtin.hpp"
#include "c3to/error.hpp"
#include "c3to/flight.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/planner.hpp"
#include "c3to/scenario.hpp"

#include <filesystem>
#include <iostream>

namespace c3to::app {

namespace {

struct ValidateOptions {
  std::string pipeline, scenario;
  bool schema_only = false;
};

int run_validate(const GlobalOptions& global, const ValidateOptions& o) {
  PluginRegistry registry;
  open_plugins(registry, global.plugin_paths);
  PipelineConfig config = load_pipeline(o.pipeline, registry);
  std::cout << o.pipeline << ": schema valid (field " << config.field.plugin << ", trajectory "
            << config.trajectory.plugin << ", goal selector " << config.goal_selector.plugin << ", "
            << config.stages.size() << " stages)\n";
  if (o.schema_only) return kOk;

  // The scenario as c3to plan sets it up: its ground truth for the field, the vehicle's radius,
  // a goal-only scenario's global path, the start state.
  Scenario scenario;
  if (!o.scenario.empty()) {
    scenario = load_scenario(o.scenario);
    config = for_scenario(config, scenario);
    check_fixed_start(config, registry);
  }
  Planner planner(config, registry);
  std::cout << o.pipeline << ": trajectory, goal selector, cost terms and solvers built\n";
  std::shared_ptr<FieldSource> source;
  try {
    source = create_field(config, registry);
  } catch (const ScenarioRequired& e) {
    if (!o.scenario.empty()) throw;
    std::cout << o.pipeline << ": the field serves a scenario's ground truth; pass --scenario to build it and plan once\n";
    return kOk;
  }
  if (!o.scenario.empty()) source->set_region_of_interest(Aabb::from_centre(scenario.start, config.local_window_size));
  std::cout << o.pipeline << ": field built (" << (source->snapshot() ? source->snapshot()->describe() : "no snapshot yet")
            << ")\n";
  if (o.scenario.empty()) return kOk;
  const FieldPtr field = source->snapshot();
  if (!field) throw Error(config.field.where + ": the field '" + config.field.plugin + "' has no snapshot to plan on");
  if (scenario.goal_only) scenario.path = plan_on_prior_map(config, registry, scenario);
  const PlanResult result = plan_from_start(planner, scenario, *field, false);
  std::cout << o.pipeline << ": planned once on " << o.scenario << ": " << to_string(result.status);
  if (result.success) {
    std::cout << "\n";
    return kOk;
  }
  std::cout << " (FAILED): " << result.message << "\n";
  return kJobFailed;
}

}  // namespace

Command add_validate_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand(
      "validate", "Check a pipeline as plan uses it (builds every component); exit 0 when valid, 1 when the trial plan of "
      "--scenario fails, 2 with the first error");
  auto o = std::make_shared<ValidateOptions>();
  cmd->add_option("pipeline", o->pipeline, "pipeline YAML file")->required();
  cmd->add_option("--scenario", o->scenario, "scenario YAML: its ground truth for the field (and ${scenario}), builds the field and plans once");
  cmd->add_flag("--schema-only", o->schema_only, "only check names, keys and parameter types (no files are opened)");
  return [&options, o]() { return run_validate(options, *o); };
}

}  // namespace c3to::app
