// What plan, validate and probe share in setting a scenario up for a pipeline: the scenario's
// world written for a field that reads it as ${scenario}, and the start a vehicle can fly.

#include "commands.hpp"

#include "c3to/error.hpp"
#include "c3to/planner.hpp"
#include "c3to/plugin_registry.hpp"
#include "c3to/trajectory.hpp"

#include <unistd.h>

#include <memory>
#include <variant>
#include <system_error>

namespace c3to::app {

ScenarioWorldFile::ScenarioWorldFile(const World& world)
    : path_(std::filesystem::temp_directory_path() / ("c3to-" + std::to_string(::getpid()) + "-world.yaml")) {
  save_world_file(world, path_.string());
}

ScenarioWorldFile::~ScenarioWorldFile() {
  std::error_code ignored;
  std::filesystem::remove(path_, ignored);
}

bool names_placeholder(const ComponentConfig& c, const std::string& placeholder) {
  for (const auto& [name, value] : c.params.values()) {
    if (const auto* text = std::get_if<std::string>(&value); text && text->find(placeholder) != std::string::npos) return true;
  }
  return false;
}

void use_scenario_world(PipelineConfig& config, const Scenario& scenario, const std::string& world_file) {
  if (scenario.world.primitives().empty()) {
    for (const ComponentConfig* c : {&config.field, config.field_teacher ? &*config.field_teacher : nullptr}) {
      if (c == nullptr || !names_placeholder(*c, "${scenario}")) continue;
      throw Error(c->where + ": field '" + c->plugin + "' reads the scenario's world (${scenario}), but " +
                  scenario.source + " lists no primitives" +
                  (scenario.ground_truth ? " (its obstacles are its ground_truth_file)" : "") +
                  "; expected a field that maps or loads the obstacles, e.g. octomap_field or voxel_esdf_field");
    }
  }
  substitute(config, "scenario", world_file);
}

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
