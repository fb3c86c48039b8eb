#include "c3to/flight_loop.hpp"

#include "c3to/error.hpp"
#include "c3to/flight_replanner.hpp"
#include "global_route.hpp"
#include "path_progress.hpp"
#include "planner/validation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace c3to {

bool pipeline_dynamic_limits(const PipelineConfig& config, double& v_max, double& a_max) {
  bool found = false;
  for (const StageConfig& stage : config.stages) {
    for (const CostConfig& cost : stage.costs) {
      if (cost.term != "dynamic_limits") continue;
      v_max = cost.params.real("v_max");
      a_max = cost.params.real("a_max");
      found = true;
    }
  }
  return found;
}

}  // namespace c3to

namespace c3to::flight {
namespace {

PlannerOptions planner_options(const FlightOptions& options, const LoopLimits& limits) {
  PlannerOptions p;
  p.nominal_speed = options.nominal_speed;
  p.v_max = limits.v_max;  // the flight's limits also bound each plan's time scale
  p.a_max = limits.a_max;
  // The vehicle flies each plan until the next one (two periods: margin for a late plan).
  p.limits_horizon_s = 2.0 * options.replanning_period_s;
  p.detour_to_via = options.detour_to_via;
  return p;
}

const FlightOptions& checked(const FlightOptions& options) {
  check_flight_options(options, "flight options");
  return options;
}

}  // namespace

LoopLimits LoopLimits::of(const PipelineConfig& config, const FlightOptions& options) {
  // A brake is flown too: it keeps within the acceleration limit the flight is judged by.
  LoopLimits limits{options.v_max, options.a_max, std::min(options.braking_deceleration, options.a_max)};
  if (pipeline_dynamic_limits(config, limits.v_max, limits.a_max)) limits.braking_deceleration = limits.a_max;
  return limits;
}

struct LocalLoop::Impl {
  Impl(const PipelineConfig& config, const PluginRegistry& registry, GlobalRoute route_, const FlightOptions& o)
      : options(o),
        limits(LoopLimits::of(config, o)),
        window_size(config.local_window_size),
        planning_radius(config.robot_radius),
        unknown_is_free(config.unknown_is_free),
        route(std::move(route_)),
        replanner(config, registry, planner_options(o, limits), o) {}

  /// Progress restarts on the route's path from `position`.
  void restart_progress(const Vec3& position) {
    progress.reset(route.path().waypoints, position);
    progress_revision = route.revision();
    progress_position = position;
    best_remaining = progress.remaining();
  }

  /// Brakes from `state` along the rest of the motion flown (when it is a plan). The path starts
  /// at the vehicle: a robot's odometry lies near, not on, the curve it was sent, and a stub
  /// towards the curve would give the braking an arbitrary direction.
  void begin_braking(const VehicleState& state, double t) {
    std::vector<Vec3> rest;
    if (const auto* planned = dynamic_cast<const PlannedMotion*>(motion.get())) {
      rest = planned->remaining_path(t - motion_begin, 0.05);
      if (!rest.empty() && rest.front() != state.position) {
        rest.front() = state.position;
        while (rest.size() > 1 && (rest[1] - state.position).norm() < 0.01) rest.erase(rest.begin() + 1);
      }
    }
    motion = std::make_unique<BrakingMotion>(state, std::move(rest), limits.braking_deceleration, options.braking_jerk);
    motion_begin = t;
    ++brakes;
  }

  FlightOptions options;
  LoopLimits limits;
  Vec3 window_size;
  double planning_radius;
  bool unknown_is_free;
  GlobalRoute route;
  Replanner replanner;
  PathProgress progress;
  int progress_revision = 0;
  Vec3 progress_position = Vec3::Zero();
  double best_remaining = 0.0;
  double improved_at = 0.0, flown_at_improvement = 0.0;
  bool tracking = false;  // track() has been called: progress_position is the vehicle's
  std::unique_ptr<Motion> motion;
  double motion_begin = 0.0;
  /// The newest snapshot the plan flown was judged on: the one it was made on, or one
  /// plan_invalidated() checked it against (a snapshot's content never changes).
  std::uint64_t judged_revision = 0;
  int brakes = 0;
};

LocalLoop::LocalLoop(const PipelineConfig& config, const PluginRegistry& registry, const GlobalPath& path,
                     const FlightOptions& options)
    : impl_(std::make_unique<Impl>(config, registry,
                                   GlobalRoute(config, registry, path, checked(options).global_planning_margin_m),
                                   options)) {
  if (!path.waypoints.empty()) impl_->restart_progress(path.waypoints.front());
}

LocalLoop::LocalLoop(const PipelineConfig& config, const PluginRegistry& registry, const Scenario& scenario,
                     const FlightOptions& options)
    : impl_(std::make_unique<Impl>(config, registry,
                                   GlobalRoute(config, registry, scenario, checked(options).global_planning_margin_m),
                                   options)) {
  if (!impl_->route.path().waypoints.empty()) impl_->restart_progress(scenario.start);
}

LocalLoop::~LocalLoop() = default;

bool LocalLoop::plan_on_prior_map(const Scenario& scenario) {
  if (!impl_->route.plan_on_prior_map(scenario)) return false;
  impl_->restart_progress(scenario.start);
  return true;
}

void LocalLoop::set_path(const GlobalPath& path, const Vec3& position) {
  impl_->route.set_path(path);
  if (!path.waypoints.empty()) impl_->restart_progress(position);
}

FlightPlan LocalLoop::replan(const VehicleState& state, double t, const FieldPtr& field, const FieldPtr& guard,
                             double snapshot_age_s) {
  Impl& m = *impl_;
  FlightPlan plan;
  plan.t = t;
  plan.window = Aabb::from_centre(state.position, m.window_size);
  plan.snapshot_age_s = snapshot_age_s;
  if (field && !m.route.path().waypoints.empty()) {
    plan.field_revision = field->revision();
    WarmStart warm;
    const auto* planned = dynamic_cast<const PlannedMotion*>(m.motion.get());
    if (planned && m.options.warm_start) warm = WarmStart{&planned->result(), t - m.motion_begin};
    // A vehicle that hovers before a stepped-back goal plans successfully and is stuck all the
    // same: half the stall time without progress asks for a new global path.
    const bool stalling = m.tracking && t - m.improved_at > 0.5 * m.options.stall_time_s;
    m.replanner.set_guard(guard);
    Replan replan = m.replanner.plan(state, m.route, m.progress, *field, warm, stalling);
    plan.stuck = replan.stuck;
    plan.guard_vetoes = replan.guard.vetoes;
    plan.guard_passes = replan.guard.passes;
    plan.nearer_goal_attempts = replan.nearer_goal_attempts;
    plan.global_replan = replan.global_replan;
    plan.result = std::move(replan.result);
  } else {
    plan.result.message = field ? "no global path yet" : "the field has no snapshot yet";
  }
  const PlanResult& pr = plan.result;
  if (pr.success && pr.status == PlanStatus::kOk && pr.duration_s > 0.0) {
    auto next = std::make_unique<PlannedMotion>(pr);
    const VehicleState start = next->at(0.0);
    plan.velocity_jump = (start.velocity - state.velocity).norm();
    plan.acceleration_jump = (start.acceleration - state.acceleration).norm();
    plan.velocity_jump_relative = plan.velocity_jump / std::max(state.velocity.norm(), 1e-3);
    plan.acceleration_jump_relative = plan.acceleration_jump / std::max(state.acceleration.norm(), 1e-3);
    m.motion = std::move(next);
    m.motion_begin = t;
    m.judged_revision = plan.field_revision;
  } else if (!pr.success) {
    if (!m.motion || !m.motion->braking()) m.begin_braking(state, t);
    plan.braking = true;
  }
  // At the local goal already: keep the motion, or hold from the start.
  if (!m.motion) {
    m.motion = std::make_unique<BrakingMotion>(state, std::vector<Vec3>{}, m.limits.braking_deceleration,
                                               m.options.braking_jerk);
    m.motion_begin = t;
  }
  return plan;
}

bool LocalLoop::plan_invalidated(const DistanceField& field, double t) {
  Impl& m = *impl_;
  const auto* planned = dynamic_cast<const PlannedMotion*>(m.motion.get());
  if (!m.options.replan_when_invalidated || !planned || field.revision() == m.judged_revision) return false;
  m.judged_revision = field.revision();
  const std::vector<Vec3> rest = planned->remaining_path(t - m.motion_begin, 0.05);
  if (rest.empty()) return false;
  Points points(3, static_cast<Eigen::Index>(rest.size()));
  for (std::size_t i = 0; i < rest.size(); ++i) points.col(static_cast<Eigen::Index>(i)) = rest[i];
  FieldSamples samples;
  field.evaluate(points, samples, false);
  if (!m.unknown_is_free) {
    for (const PointStatus status : samples.status) {
      if (status != PointStatus::kObserved) return true;
    }
  }
  // As the planner validates: a vehicle already inside the radius may fly out of it, as long
  // as it comes no closer than it is (the escape rule).
  planner::ValidationRules rules;
  rules.robot_radius = m.planning_radius;
  rules.escape_tolerance = PlannerOptions{}.escape_tolerance;
  const double here = samples.distance[0];
  double first_short_tau = -1.0;
  const std::vector<double> order(rest.size(), 0.0);  // clearance_met reports a tau; none is needed here
  return !planner::clearance_met(samples.distance, order, rules, here < m.planning_radius, here, first_short_tau);
}

void LocalLoop::brake(const VehicleState& state, double t) {
  if (!impl_->motion || !impl_->motion->braking()) impl_->begin_braking(state, t);
}

VehicleState LocalLoop::state_at(double t) {
  Impl& m = *impl_;
  if (t - m.motion_begin > m.motion->duration()) {
    const double end = m.motion->duration();
    m.motion = std::make_unique<BrakingMotion>(m.motion->at(end), std::vector<Vec3>{}, m.limits.braking_deceleration,
                                               m.options.braking_jerk);
    m.motion_begin += end;
    ++m.brakes;
  }
  return m.motion->at(t - m.motion_begin);
}

const Motion* LocalLoop::motion() const { return impl_->motion.get(); }
double LocalLoop::motion_begin() const { return impl_->motion_begin; }

std::optional<Stall> LocalLoop::track(const Vec3& position, double t, double flown_m) {
  Impl& m = *impl_;
  if (m.route.path().waypoints.empty()) return std::nullopt;
  if (!m.tracking) {
    m.tracking = true;
    m.improved_at = t;
    m.flown_at_improvement = flown_m;
    m.progress_position = position;
  }
  // The projection may move as far as the vehicle flew since the last step, and a little more
  // for a path that bends away from the vehicle's line.
  m.progress.update(position, (position - m.progress_position).norm() + 1.0);
  m.progress_position = position;
  if (m.route.revision() != m.progress_revision) {
    // A new global path (the replanner has put the projection on it): progress counts along it
    // from here on, within the same stall time (a planner that keeps finding paths the vehicle
    // cannot follow must not fly forever).
    m.progress_revision = m.route.revision();
    m.best_remaining = m.progress.remaining();
  }
  if (m.progress.remaining() < m.best_remaining - m.options.stall_progress_m) {
    m.best_remaining = m.progress.remaining();
    m.improved_at = t;
    m.flown_at_improvement = flown_m;
    return std::nullopt;
  }
  if (!(t - m.improved_at > m.options.stall_time_s)) return std::nullopt;
  const double flown = flown_m - m.flown_at_improvement;
  Stall stall;
  stall.status = flown > 4.0 * m.options.stall_progress_m ? FlightStatus::kOscillation : FlightStatus::kNoProgress;
  char text[240];
  std::snprintf(text, sizeof(text), "no progress for %.1f s: %.2f m of path left (%.2f m from the goal), flew %.2f m meanwhile",
                m.options.stall_time_s, m.progress.remaining(), (position - m.route.path().waypoints.back()).norm(),
                flown);
  stall.message = text;
  return stall;
}

double LocalLoop::path_left(const Vec3& position) const {
  return impl_->progress.remaining() + (position - impl_->progress.point()).norm();
}

const GlobalPath& LocalLoop::path() const { return impl_->route.path(); }
const LoopLimits& LocalLoop::limits() const { return impl_->limits; }
const GlobalRoute& LocalLoop::route() const { return impl_->route; }
int LocalLoop::brakes() const { return impl_->brakes; }

}  // namespace c3to::flight
