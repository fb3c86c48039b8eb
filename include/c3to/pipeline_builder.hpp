#pragma once
// A pipeline assembled in code instead of read from YAML, checked the same way: every class
// name against the registry (kind and a "did you mean"), every parameter against its class's
// schema (unknown keys with the closest name, type, range, choices), weights, the robot radius
// and the window. Each call checks what it is given and throws c3to::Error naming the call, the
// key and what was expected; build() checks that the pipeline is complete.
//
//   c3to::PluginRegistry& registry = c3to::default_registry();
//   c3to::PipelineConfig config =
//       c3to::PipelineBuilder(registry)
//           .field("analytic_field", {{"world_file", std::string("scenario.yaml")}})
//           .trajectory("quintic_polynomial")
//           .goal_selector("furthest_safe_waypoint", {{"min_clearance", 0.2}})
//           .robot_radius(0.3)
//           .stage("initial", "ceres", {{"max_iterations", std::int64_t{50}}})
//           .cost("waypoint_fit", 10.0)
//           .cost("coefficient_smoothness", 1.0)
//           .stage("main", "ceres", {{"max_iterations", std::int64_t{50}}})
//           .cost("path_length", 1.0, {{"samples", std::int64_t{5}}})
//           .cost("esdf_barrier", 3.0, {{"alpha", 4.0}, {"sigma", 1.5}, {"samples", std::int64_t{5}}})
//           .cost("coefficient_smoothness", 0.1)
//           .cost("goal", 1e4)
//           .build();
//   c3to::Planner planner(config, registry);
//
// Values are typed as in Params: bool, std::int64_t, double, std::string, std::vector<double>
// (an int where a double is declared is accepted). Relative file parameters are used as given
// (relative to the working directory: there is no pipeline file to resolve them against).
// Defaults are those of the YAML pipeline (include/c3to/pipeline.hpp).

#include "c3to/pipeline.hpp"

#include <string>
#include <utility>
#include <vector>

namespace c3to {

/// Parameters of one component: key and value pairs, checked against the class's schema.
using ParamList = std::vector<std::pair<std::string, ParamValue>>;

class PipelineBuilder {
 public:
  /// `registry` must outlive the builder and hold (or index) the classes named.
  explicit PipelineBuilder(const PluginRegistry& registry);

  PipelineBuilder& field(const std::string& plugin, const ParamList& params = {});
  /// The field's teacher (FieldSource::set_teacher), a second `field` class.
  PipelineBuilder& field_teacher(const std::string& plugin, const ParamList& params = {});
  PipelineBuilder& trajectory(const std::string& plugin, const ParamList& params = {});
  PipelineBuilder& goal_selector(const std::string& plugin, const ParamList& params = {});
  /// Local window edge lengths in metres, each > 0 (default 6 x 6 x 3.2).
  PipelineBuilder& local_window(const Vec3& size);
  /// Metres, >= 0 (default 0.3); see PipelineConfig::robot_radius.
  PipelineBuilder& robot_radius(double radius);
  /// Default false; see PipelineConfig::unknown_is_free.
  PipelineBuilder& unknown_is_free(bool free);
  /// Starts a new stage, run after the earlier ones, with its solver.
  PipelineBuilder& stage(const std::string& name, const std::string& solver, const ParamList& solver_params = {});
  /// Adds a cost term to the last stage: weight > 0; `constraint` makes it an equality
  /// constraint for solvers that take them.
  PipelineBuilder& cost(const std::string& term, double weight = 1.0, const ParamList& params = {},
                        bool constraint = false);

  /// The pipeline. Throws c3to::Error when the field, trajectory or goal selector is missing,
  /// or there is no stage, or a stage has no cost term.
  PipelineConfig build() const;

 private:
  ComponentConfig component(const std::string& call, const std::string& kind, const std::string& plugin,
                            const ParamList& params) const;
  Params checked_params(const std::string& call, const ClassEntry& entry, const ParamList& params) const;

  const PluginRegistry& registry_;
  PipelineConfig config_;
  bool has_field_ = false, has_trajectory_ = false, has_goal_selector_ = false;
};

}  // namespace c3to
