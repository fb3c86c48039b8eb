#include "global_route.hpp"

#include "path_progress.hpp"

#include "c3to/error.hpp"
#include "c3to/ground_truth.hpp"
#include "c3to/plugin_registry.hpp"

#include <cmath>

namespace c3to::flight {
namespace {

/// What a replan searches: the flight's map where it is nearer an obstacle than the prior map
/// (an unmapped obstacle it observed), else the prior map. The flight's LiDAR leaves floors,
/// ceilings and the backs of walls unseen; alone, its map reads them as free (unknown_is_free),
/// and a replan took the way through an unseen ceiling or under an unseen floor.
class PriorAndFlightMap final : public DistanceField {
 public:
  PriorAndFlightMap(const DistanceField& prior, const DistanceField& flight) : prior_(prior), flight_(flight) {
    bounds_ = prior.bounds();
    const Aabb b = flight.bounds();
    if (!b.empty()) {
      bounds_.extend(b.min);
      bounds_.extend(b.max);
    }
  }
  Aabb bounds() const override { return bounds_; }
  std::uint64_t revision() const override { return flight_.revision(); }
  std::string describe() const override { return flight_.describe() + ", with the prior map"; }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    FieldSamples prior;
    prior_.evaluate(points, prior, with_gradients);
    flight_.evaluate(points, out, with_gradients);
    for (Eigen::Index k = 0; k < points.cols(); ++k) {
      const auto i = static_cast<std::size_t>(k);
      const bool prior_known = prior.status[i] == PointStatus::kObserved;
      if (prior_known && !(out.distance[k] <= prior.distance[k])) {
        out.distance[k] = prior.distance[k];
        if (with_gradients) out.gradient.col(k) = prior.gradient.col(k);
      }
      if (prior_known) out.status[i] = PointStatus::kObserved;
    }
  }

 private:
  const DistanceField& prior_;
  const DistanceField& flight_;
  Aabb bounds_;
};

/// The path with waypoints at most `spacing` apart: an any-angle path's segments may be longer
/// than the local window, and the goal selector picks among waypoints inside it.
GlobalPath densified(const GlobalPath& path, double spacing) {
  GlobalPath dense;
  const std::vector<Vec3>& w = path.waypoints;
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const int steps = std::max(1, static_cast<int>(std::ceil((w[i + 1] - w[i]).norm() / spacing)));
    for (int s = 0; s < steps; ++s) dense.waypoints.push_back(w[i] + (w[i + 1] - w[i]) * (static_cast<double>(s) / steps));
  }
  if (!w.empty()) dense.waypoints.push_back(w.back());
  return dense;
}

}  // namespace

GlobalRoute::GlobalRoute(const PipelineConfig& config, const PluginRegistry& registry, const Scenario& scenario,
                         double margin_m)
    : goal_only_(scenario.goal_only),
      start_(scenario.start),
      goal_(scenario.goal),
      robot_radius_(config.robot_radius_margin ? config.robot_radius : -1.0) {
  if (!scenario.goal_only) {
    path_ = scenario.path;
    if (!path_.waypoints.empty()) goal_ = path_.waypoints.back();
  }
  if (!config.global_planner && scenario.goal_only) {
    throw Error(scenario.source + ": the scenario gives only a goal; the pipeline " + config.source +
                " needs a 'global_planner' (e.g. {plugin: lazy_theta_star}) to plan the global path");
  }
  create_planner(config, registry, margin_m);
}

GlobalRoute::GlobalRoute(const PipelineConfig& config, const PluginRegistry& registry, const GlobalPath& path,
                         double margin_m)
    : path_(path), robot_radius_(config.robot_radius_margin ? config.robot_radius : -1.0) {
  if (!path_.waypoints.empty()) {
    start_ = path_.waypoints.front();
    goal_ = path_.waypoints.back();
  }
  create_planner(config, registry, margin_m);
}

void GlobalRoute::create_planner(const PipelineConfig& config, const PluginRegistry& registry, double margin_m) {
  if (!config.global_planner) return;
  try {
    planner_ = registry.create<GlobalPlanner>(config.global_planner->plugin, config.global_planner->params);
  } catch (const Error& e) {
    throw Error(config.global_planner->where + ": " + e.what());
  }
  margin_m_ = margin_m;
  set_bounds();
}

void GlobalRoute::set_bounds() {
  bounds_ = Aabb();
  bounds_.extend(start_);
  bounds_.extend(goal_);
  for (const Vec3& w : path_.waypoints) bounds_.extend(w);
  bounds_.min -= Vec3::Constant(margin_m_);
  bounds_.max += Vec3::Constant(margin_m_);
}

void GlobalRoute::set_path(const GlobalPath& path) {
  path_ = path;
  if (!path_.waypoints.empty()) {
    start_ = path_.waypoints.front();
    goal_ = path_.waypoints.back();
  }
  if (planner_) set_bounds();
  ++revision_;
}

bool GlobalRoute::plan(const Vec3& start, const DistanceField& field) {
  GlobalPlanRequest request;
  request.start = start;
  request.goal = goal_;
  request.field = &field;
  request.bounds = bounds_;
  request.robot_radius = robot_radius_;
  GlobalPlanResult result = planner_->plan(request);
  // The box round start and goal keeps the search small, but the way may lead out of it (a
  // mission whose goal room lies beside the start room, reached round a corridor): then the
  // search runs again over the whole map the field holds.
  const Aabb map = field.bounds();
  if (result.status != GlobalPlanStatus::kFound && !map.empty() && map.min.allFinite() && map.max.allFinite() &&
      !(bounds_.contains(map.min) && bounds_.contains(map.max))) {
    request.bounds.extend(map.min);
    request.bounds.extend(map.max);
    result = planner_->plan(request);
  }
  ++plans_;
  message_ = result.message;
  if (result.status != GlobalPlanStatus::kFound) {
    ++failures_;
    return false;
  }
  path_ = densified(result.path, 0.5);
  ++revision_;
  return true;
}

bool GlobalRoute::plan_on_prior_map(const Scenario& scenario) {
  // A map file knows its box and nothing beyond; primitives are known everywhere.
  prior_ = make_ground_truth_field(scenario.prior_map(), {}, scenario.file_truth != nullptr);
  return !goal_only_ || plan(start_, *prior_);
}

bool GlobalRoute::replan(const Vec3& start, const DistanceField& field) {
  if (!prior_) return plan(start, field);
  return plan(start, PriorAndFlightMap(*prior_, field));
}

bool GlobalRoute::replan_if_blocked(const Vec3& position, const DistanceField& field, double radius) {
  if (!goal_only_ || path_.waypoints.empty()) return false;
  const std::vector<Vec3>& w = path_.waypoints;
  const std::size_t nearest = nearest_waypoint(w, position);
  // The rest of the path, every 0.1 m.
  std::vector<Vec3> samples;
  for (std::size_t i = nearest; i + 1 < w.size(); ++i) {
    const int steps = std::max(1, static_cast<int>(std::ceil((w[i + 1] - w[i]).norm() / 0.1)));
    for (int s = 0; s < steps; ++s) samples.push_back(w[i] + (w[i + 1] - w[i]) * (static_cast<double>(s) / steps));
  }
  samples.push_back(w.back());
  Points points(3, static_cast<Eigen::Index>(samples.size()));
  for (std::size_t k = 0; k < samples.size(); ++k) points.col(static_cast<Eigen::Index>(k)) = samples[k];
  FieldSamples at;
  field.evaluate(points, at, false);
  bool blocked = false;
  for (std::size_t k = 0; k < samples.size() && !blocked; ++k) {
    blocked = at.status[k] == PointStatus::kObserved && at.distance[static_cast<Eigen::Index>(k)] < radius;
  }
  return blocked && replan(position, field);
}

bool GlobalRoute::replan_from(const Vec3& position, const DistanceField& field) {
  if (!planner_) return false;
  bounds_.extend(position - Vec3::Constant(margin_m_));
  bounds_.extend(position + Vec3::Constant(margin_m_));
  return replan(position, field);
}

}  // namespace c3to::flight

namespace c3to {

GlobalPath plan_on_prior_map(const PipelineConfig& config, const PluginRegistry& registry, const Scenario& scenario,
                             double margin_m) {
  flight::GlobalRoute route(config, registry, scenario, margin_m);
  if (!route.plan_on_prior_map(scenario)) {
    throw Error(scenario.source + ": no global path from the start to the goal on the prior map: " + route.message());
  }
  return route.path();
}

}  // namespace c3to
