#pragma once
// The pipeline: one YAML file that names every component of the planner and its parameters.
//
//   plugin_paths: [dir, ...]            # optional, searched before $C3TO_PLUGIN_PATH
//   field:         {plugin: NAME, params: {...},
//                   teacher: {plugin: NAME, params: {...}}}   # optional, see FieldSource::set_teacher
//   trajectory:    {plugin: NAME, params: {...}}
//   goal_selector: {plugin: NAME, params: {...}}
//   local_window:  {size: [6.0, 6.0, 3.2]}   # metres, centred on the vehicle (the default); each in (0, 1000]
//   robot_radius:  0.3                   # metres in [0, 100] (the default); see PipelineConfig::robot_radius
//   robot_radius_margin: 0.1             # or: metres in [0, 100] added to the vehicle's radius (a scenario's)
//   unknown_is_free: false               # the default; see PipelineConfig::unknown_is_free
//   stages:                              # run in order, each starting from the previous result
//     - name: initial
//       solver: {plugin: NAME, params: {...}}
//       costs:
//         - {term: NAME, weight: W, constraint: false, <term parameters>...}
//
// `weight` (default 1, in (0, 1e12]) multiplies the term's squared residuals; `constraint: true` makes the
// term an equality constraint h(x) = 0 for solvers that support them. `term`, `weight` and
// `constraint` are reserved: no cost term may declare a parameter of those names (the loader
// refuses one that does). The term's own parameters are written inline in the same entry.
// String parameters may contain ${scenario}, replaced by the scenario file's path when a
// scenario is planned, flown or benchmarked (for_scenario), and ${pipeline_dir}, replaced by the
// pipeline file's directory when it is read. A field that serves the exact world (an oracle such
// as analytic_field without a world of its own) gets the scenario's ground truth in memory
// (CreationContext), not through a file. A relative value of a path parameter
// (ParamSchema::path: world_file, mesh_file, map_file, model, ...) is resolved against the
// pipeline file's directory. A key given twice in
// one map is an error naming both lines, and so are two stages of one name and a term listed
// twice in one stage in the same role (a term may appear once as a cost and once as a constraint).
// Every name is checked against the loaded plugins and every parameter against its class's
// schema; errors give file:line:column, the key, what was expected and the closest known name.

#include "c3to/ground_truth.hpp"
#include "c3to/params.hpp"
#include "c3to/plugin_registry.hpp"
#include "c3to/types.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace c3to {

/// Upper bounds of the pipeline's own numbers, far beyond any real vehicle, map or cost balance
/// (the shipped pipelines use radii below 1 m, windows below 15 m, weights up to 1e4): a value
/// past them is a slip such as 1e308, refused with its file:line:column when the pipeline is read
/// rather than failing a plan later and obscurely.
inline constexpr double kMaxRobotRadius = 100.0;  ///< metres: robot_radius and robot_radius_margin
inline constexpr double kMaxWindowSize = 1000.0;  ///< metres: each side of local_window.size
inline constexpr double kMaxCostWeight = 1e12;    ///< a cost entry's weight

struct ComponentConfig {
  std::string plugin;  ///< class name
  Params params;       ///< validated against the class's schema
  std::string where;   ///< "file:line:column" of the entry
};

struct CostConfig {
  std::string term;    ///< class name of kind cost_term
  double weight = 1.0;  ///< `weight`, in (0, kMaxCostWeight] (default 1)
  bool constraint = false;
  Params params;
  std::string where;
};

struct StageConfig {
  std::string name;
  ComponentConfig solver;
  std::vector<CostConfig> costs;
};

struct PipelineConfig {
  std::string source;                     ///< file name or "<embedded ...>"
  std::vector<std::string> plugin_paths;  ///< resolved relative to the file's directory
  ComponentConfig field;
  std::optional<ComponentConfig> field_teacher;
  ComponentConfig trajectory;
  ComponentConfig goal_selector;
  /// `global_planner` (optional): plans a flight's global path when the scenario gives only a
  /// goal, and replans it when the map shows it blocked (plugin kind global_planner).
  std::optional<ComponentConfig> global_planner;
  /// `local_window.size`, metres, each side in (0, kMaxWindowSize] (default 6 x 6 x 3.2): the box
  /// centred on the vehicle in which the local goal is chosen and the trajectory planned.
  Vec3 local_window_size = Vec3(6.0, 6.0, 3.2);
  /// `robot_radius`, metres in [0, kMaxRobotRadius] (default 0.3): the radius of a sphere around the vehicle. A plan
  /// succeeds only when the planning field's distance is at least this along the whole
  /// trajectory (and at the start); the goal selector adds its own margin to it.
  double robot_radius = 0.3;
  /// `robot_radius_margin`, metres in [0, kMaxRobotRadius] (optional; excludes `robot_radius`): the planning radius
  /// is the vehicle's radius plus this allowance for the field's map error, so that one pipeline
  /// serves vehicles of any size. A run that knows the vehicle (c3to fly, plan and bench: the
  /// scenario's robot_radius) applies it with for_vehicle(); until then robot_radius is the
  /// default vehicle's 0.3 m plus the margin. The global planner then keeps the same radius
  /// (GlobalPlanRequest::robot_radius), whatever its own robot_radius parameter says.
  std::optional<double> robot_radius_margin;
  /// `unknown_is_free` (default false): false means a point the field reports as unknown or
  /// outside its bounds (PointStatus kUnknown / kOutside) is never a goal and makes a trajectory
  /// through it fail validation, whatever distance the field reads there; true lets the planner
  /// use such points with the distance the field reads (the field's own unknown-space setting).
  bool unknown_is_free = false;
  std::vector<StageConfig> stages;
  /// Not read from the file: the ground truth of the scenario the pipeline runs on (set by
  /// for_scenario), handed to the field and its teacher in their CreationContext; null: none.
  GroundTruthPtr ground_truth;
};

/// The pipeline for a vehicle of radius `vehicle_radius_m` (metres): with robot_radius_margin,
/// robot_radius becomes the vehicle's radius plus the margin; without it the pipeline is
/// returned unchanged (its robot_radius is absolute).
PipelineConfig for_vehicle(PipelineConfig config, double vehicle_radius_m);

struct Scenario;
/// The pipeline for one scenario, as c3to plan, fly, bench and replay run it: for_vehicle() with
/// the scenario's robot_radius, the scenario's whole ground truth (Scenario::truth) for the
/// CreationContext, and ${scenario} replaced by the scenario's file. Throws c3to::Error naming
/// the parameter when ${scenario} is used but the scenario comes from no file (an embedded one).
PipelineConfig for_scenario(PipelineConfig config, const Scenario& scenario);

/// Reads and validates a pipeline file. Loads the file's plugin_paths into `registry` first, so
/// that its classes are known. Throws c3to::Error with the location of the first problem.
PipelineConfig load_pipeline(const std::string& path, PluginRegistry& registry);
/// Only the field of a pipeline file (`field:` with its teacher, and `plugin_paths`), checked as
/// load_pipeline() checks them; the rest of the file is neither required nor read, so a file
/// holding a field alone is valid (`c3to probe`).
PipelineConfig load_field_section(const std::string& path, PluginRegistry& registry);
/// The same as load_pipeline() from text; `origin` names it in messages and relative plugin_paths resolve against
/// the current directory.
PipelineConfig parse_pipeline(const std::string& yaml_text, const std::string& origin, PluginRegistry& registry);

/// Creates the pipeline's field source (and its teacher, handed over with set_teacher). A
/// constructor's error is rethrown as c3to::Error prefixed with the entry's file:line:column.
std::shared_ptr<FieldSource> create_field(const PipelineConfig& config, const PluginRegistry& registry);

/// The field source and its teacher (null when the pipeline has none), for a caller that also
/// needs the teacher itself (`c3to survey` saves both).
struct FieldAndTeacher {
  std::shared_ptr<FieldSource> field;
  std::shared_ptr<FieldSource> teacher;
};
/// As create_field(), keeping the teacher.
FieldAndTeacher create_field_and_teacher(const PipelineConfig& config, const PluginRegistry& registry);

/// Replaces ${name} in every string parameter of the pipeline.
void substitute(PipelineConfig& config, const std::string& name, const std::string& value);

}  // namespace c3to
