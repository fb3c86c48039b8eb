// What plan and validate share in setting a scenario up for a pipeline: the start a vehicle can
// fly.

#include "commands.hpp"

#include "c3to/error.hpp"
#include "c3to/planner.hpp"
#include "c3to/plugin_registry.hpp"
#include "c3to/trajectory.hpp"

#include <memory>

namespace c3to::app {

PlanResult plan_from_start(Planner& planner, const Scenario& scenario, const DistanceField& field, bool free_start) {
  if (free_start) return planner.plan(scenario.start, scenario.path, field);
  return planner.plan(VehicleState{scenario.start, scenario.start_velocity, Vec3::Zero()}, scenario.path, field);
}

void check_fixed_start(const PipelineConfig& config, const PluginRegistry& registry) {
  const std::unique_ptr<Trajectory> trajectory =
      registry.create<Trajectory>(config.trajectory.plugin, config.trajectory.params);
  TrajectoryStart fixed;
  fixed.fixed = true;
  try {
    trajectory->set_start(fixed);
  } catch (const Error& e) {
    throw Error(config.trajectory.where + ": trajectory: " + e.what() +
                "; c3to plan starts from the scenario's start state, --free-start plans the paper's free start");
  }
}

}  // namespace c3to::app
