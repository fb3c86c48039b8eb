#pragma once
// The flight's global path. A scenario that gives its path is flown along it; a scenario that
// gives only a goal has the path planned by the pipeline's global_planner, first on the prior
// map (the ground truth without its unmapped obstacles, as an earlier map would know it), then
// again on the flight's map whenever the map shows the rest of the path blocked. A planned path
// is resampled to waypoints at most 0.5 m apart, as the scenarios' paths are. A scenario that
// gives its path keeps it, but a pipeline with a global_planner can replace it on request
// (replan_from: a vehicle stuck where the given path leads nowhere).

#include "c3to/global_planner.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/scenario.hpp"

#include <memory>
#include <string>

namespace c3to::flight {

class GlobalRoute {
 public:
  /// Throws c3to::Error when the scenario gives only a goal and the pipeline has no
  /// global_planner. `margin_m` grows the box around start, goal (and the given path) the
  /// planner searches.
  GlobalRoute(const PipelineConfig& config, const PluginRegistry& registry, const Scenario& scenario, double margin_m);
  /// A route along a given path (a robot's path topic, a recording's), replaceable by
  /// set_path(); the pipeline's global_planner, when it has one, replans it on request.
  GlobalRoute(const PipelineConfig& config, const PluginRegistry& registry, const GlobalPath& path, double margin_m);

  /// Replaces the path (a new revision) and the search box round it.
  void set_path(const GlobalPath& path);

  const GlobalPath& path() const { return path_; }
  /// Whether replan_from can plan: the pipeline has a global_planner.
  bool can_replan() const { return planner_ != nullptr; }
  /// Global plans made (the first on the prior map included) and those that found no path.
  int plans() const { return plans_; }
  int failures() const { return failures_; }
  const std::string& message() const { return message_; }
  /// Counts the paths found: changes whenever path() does.
  int revision() const { return revision_; }

  /// Plans the first path of a goal-only scenario on the prior map: the exact field of the
  /// scenario's mapped primitives, or of its mesh or OctoMap ground truth (a file ground truth is
  /// its own prior map); false (with message()) when there is no path. Keeps the prior map for
  /// the replans, also for a scenario that gives its path.
  bool plan_on_prior_map(const Scenario& scenario);
  /// When the rest of the path from the waypoint nearest `position` passes closer than `radius`
  /// to an observed obstacle of `field`, replans from `position` on `field` (the flight's map)
  /// and the prior map: a point reads the smaller of the two distances, and is observed where
  /// either map observed it. A failed replan keeps the old path. Returns true when the path
  /// changed.
  bool replan_if_blocked(const Vec3& position, const DistanceField& field, double radius);
  /// Plans the path again from `position` on `field` and the prior map, as replan_if_blocked
  /// (the search box grown to hold `position`);
  /// a failed plan keeps the old path. Returns true when the path changed; false without a
  /// global_planner.
  bool replan_from(const Vec3& position, const DistanceField& field);

 private:
  void create_planner(const PipelineConfig& config, const PluginRegistry& registry, double margin_m);
  /// The search box: start, goal and the path, grown by margin_m_.
  void set_bounds();
  bool plan(const Vec3& start, const DistanceField& field);
  /// plan() on `field` and the prior map, when there is one.
  bool replan(const Vec3& start, const DistanceField& field);

  GlobalPath path_;
  std::unique_ptr<GlobalPlanner> planner_;
  FieldPtr prior_;  ///< the prior map, when known (plan_on_prior_map)
  bool goal_only_ = false;
  Vec3 start_, goal_;
  Aabb bounds_;
  double margin_m_ = 0.0;
  double robot_radius_ = -1.0;  ///< GlobalPlanRequest::robot_radius: the pipeline's, when sized to the vehicle
  int plans_ = 0, failures_ = 0, revision_ = 0;
  std::string message_;
};

}  // namespace c3to::flight
