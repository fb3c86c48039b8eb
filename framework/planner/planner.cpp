#include "c3to/planner.hpp"

#include "c3to/error.hpp"
#include "planner/warm_start.hpp"

#include <chrono>
#include <cstdio>
#include <algorithm>
#include <cmath>

namespace c3to {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point begin) {
  return std::chrono::duration<double, std::milli>(Clock::now() - begin).count();
}

/// Forwards to a field and counts every batched query, so that a plan reports all of them
/// (goal selection, stages, validation) in one place.
class CountingField final : public DistanceField {
 public:
  CountingField(const DistanceField& inner, FieldQueryStats& stats) : inner_(inner), stats_(stats) {}
  Aabb bounds() const override { return inner_.bounds(); }
  std::uint64_t revision() const override { return inner_.revision(); }
  std::string describe() const override { return inner_.describe(); }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    const auto begin = Clock::now();
    inner_.evaluate(points, out, with_gradients);
    stats_.time_ms += ms_since(begin);
    ++stats_.calls;
    stats_.points += points.cols();
  }

 private:
  const DistanceField& inner_;
  FieldQueryStats& stats_;
};

PlanStatus goal_failure_status(const std::string& status) {
  if (status == "invalid_path") return PlanStatus::kInvalidPath;
  if (status == "no_waypoint_in_window") return PlanStatus::kNoWaypointInWindow;
  return PlanStatus::kNoSafeGoal;
}

template <class Interface>
std::unique_ptr<Interface> create(const PluginRegistry& registry, const std::string& name, const Params& params,
                                  const std::string& where) {
  try {
    return registry.create<Interface>(name, params);
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
}

}  // namespace

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk: return "ok";
    case PlanStatus::kAtGoal: return "at_goal";
    case PlanStatus::kInvalidStart: return "invalid_start";
    case PlanStatus::kStartInCollision: return "start_in_collision";
    case PlanStatus::kInvalidPath: return "invalid_path";
    case PlanStatus::kNoWaypointInWindow: return "no_waypoint_in_window";
    case PlanStatus::kNoSafeGoal: return "no_safe_goal";
    case PlanStatus::kSolverFailed: return "solver_failed";
    case PlanStatus::kInCollision: return "in_collision";
    case PlanStatus::kGoalNotReached: return "goal_not_reached";
    case PlanStatus::kDynamicLimits: return "dynamic_limits_exceeded";
  }
  return "?";
}

struct Planner::Impl {
  struct Stage {
    std::string name;
    std::unique_ptr<Optimizer> solver;
    std::unique_ptr<StageProblem> problem;
  };

  PipelineConfig config;
  PlannerOptions options;
  std::unique_ptr<Trajectory> trajectory;
  std::unique_ptr<GoalSelector> selector;
  std::vector<Stage> stages;

  // The pipeline's dynamic_limits (the last configured), checked in validation.
  double v_max = std::numeric_limits<double>::infinity();
  double a_max = std::numeric_limits<double>::infinity();

  // Reused across plans.
  PlanningContext context;
  Eigen::VectorXd x;
  Points points;
  FieldSamples samples;

  /// The in-window waypoints the trajectory should pass, local frame, ending with the goal.
  void collect_waypoints(const Vec3& start, const GlobalPath& path, const LocalGoal& goal) {
    context.waypoints.clear();
    const std::vector<Vec3>& w = path.waypoints;
    if (goal.waypoint_index >= 0) {
      std::size_t nearest = 0;
      for (std::size_t i = 1; i < w.size(); ++i) {
        if ((w[i] - start).squaredNorm() < (w[nearest] - start).squaredNorm()) nearest = i;
      }
      const auto goal_index = static_cast<std::size_t>(goal.waypoint_index);
      for (std::size_t i = nearest; i < goal_index; ++i) {
        // The nearest waypoint may lie behind the vehicle: fit it only when it is still ahead.
        const bool ahead = i > nearest || (w[i + 1] - w[i]).dot(w[i] - start) > 0.0;
        if (ahead && (w[i] - start).norm() > 1e-6) context.waypoints.push_back(w[i] - start);
      }
    }
    context.waypoints.push_back(goal.goal - start);
    context.waypoint_taus.resize(context.waypoints.size());
    double total = 0.0;
    Vec3 previous = Vec3::Zero();
    for (std::size_t i = 0; i < context.waypoints.size(); ++i) {
      total += (context.waypoints[i] - previous).norm();
      context.waypoint_taus[i] = total;
      previous = context.waypoints[i];
    }
    for (double& tau : context.waypoint_taus) tau /= total;
    context.waypoint_taus.back() = 1.0;
  }
};

Planner::Planner(const PipelineConfig& config, const PluginRegistry& registry, PlannerOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (options.validation_samples < 2) throw Error("planner: validation_samples must be >= 2");
  if (!(options.goal_tolerance > 0.0)) throw Error("planner: goal_tolerance must be > 0");
  if (!(options.nominal_speed > 0.0)) throw Error("planner: nominal_speed must be > 0");
  Impl& m = *impl_;
  m.config = config;
  m.options = options;
  m.trajectory = create<Trajectory>(registry, config.trajectory.plugin, config.trajectory.params, config.trajectory.where);
  m.selector = create<GoalSelector>(registry, config.goal_selector.plugin, config.goal_selector.params,
                                    config.goal_selector.where);
  for (const StageConfig& stage : config.stages) {
    std::vector<WeightedTerm> terms;
    for (const CostConfig& cost : stage.costs) {
      terms.push_back(WeightedTerm{cost.term, create<CostTerm>(registry, cost.term, cost.params, cost.where),
                                   cost.weight, cost.constraint});
    }
    m.stages.push_back(Impl::Stage{stage.name,
                                   create<Optimizer>(registry, stage.solver.plugin, stage.solver.params, stage.solver.where),
                                   std::make_unique<StageProblem>(std::move(terms))});
  }
  m.context.trajectory = m.trajectory.get();
  m.points.resize(3, options.validation_samples);
  for (const StageConfig& stage : config.stages) {
    for (const CostConfig& cost : stage.costs) {
      if (cost.term != "dynamic_limits") continue;
      m.v_max = cost.params.real("v_max");
      m.a_max = cost.params.real("a_max");
    }
  }
}

Planner::~Planner() = default;

const Trajectory& Planner::trajectory() const { return *impl_->trajectory; }
const PipelineConfig& Planner::config() const { return impl_->config; }
const PlannerOptions& Planner::options() const { return impl_->options; }

PlanResult Planner::plan(const Vec3& start, const GlobalPath& path, const DistanceField& planning_field) {
  VehicleState state;
  state.position = start;
  return plan_from(state, false, path, planning_field, WarmStart{});
}

PlanResult Planner::plan(const VehicleState& state, const GlobalPath& path, const DistanceField& planning_field,
                         const WarmStart& warm) {
  return plan_from(state, true, path, planning_field, warm);
}

PlanResult Planner::plan_from(const VehicleState& state, bool fixed_start, const GlobalPath& path,
                              const DistanceField& planning_field, const WarmStart& warm) {
  const auto begin = Clock::now();
  Impl& m = *impl_;
  const Vec3& start = state.position;
  PlanResult r;
  r.start = start;
  r.start_state = state;
  r.v_max = m.v_max;
  r.a_max = m.a_max;
  // The start constraint for the time scale T (tau units), set before every use of the trajectory.
  auto set_start = [&](double T) {
    TrajectoryStart s;
    // A non-finite state is reported below (invalid_start), never handed to the trajectory.
    s.fixed = fixed_start && state.velocity.allFinite() && state.acceleration.allFinite();
    if (s.fixed) {
      s.velocity = state.velocity * T;
      s.acceleration = state.acceleration * (T * T);
    }
    m.trajectory->set_start(s);
    r.trajectory_start = s;
  };
  set_start(1.0);
  r.parameters = Eigen::VectorXd::Zero(m.trajectory->num_parameters());
  CountingField field(planning_field, r.field);

  auto finish = [&](PlanStatus status, std::string message) {
    r.status = status;
    r.success = status == PlanStatus::kOk || status == PlanStatus::kAtGoal;
    r.message = std::move(message);
    if (!r.success || status == PlanStatus::kAtGoal) {
      // The fallback holds position: a free start with all parameters zero is p(tau) = 0.
      r.trajectory_start = TrajectoryStart{};
      m.trajectory->set_start(r.trajectory_start);
      r.parameters = Eigen::VectorXd::Zero(m.trajectory->num_parameters());
    }
    r.coefficients = m.trajectory->coefficients(r.parameters);
    r.loop_time_ms = ms_since(begin);
    return r;
  };

  if (!start.allFinite()) return finish(PlanStatus::kInvalidStart, "the start position is not finite");
  if (fixed_start && !(state.velocity.allFinite() && state.acceleration.allFinite())) {
    return finish(PlanStatus::kInvalidStart, "the start velocity or acceleration is not finite");
  }
  m.points.resize(3, 1);
  m.points.col(0) = start;
  field.evaluate(m.points, m.samples, false);
  if (!(m.samples.distance[0] >= 0.0)) {
    return finish(PlanStatus::kStartInCollision,
                  "the start lies inside an obstacle (field distance " + std::to_string(m.samples.distance[0]) + " m)");
  }

  const auto goal_begin = Clock::now();
  GoalQuery query;
  query.position = start;
  query.path = &path;
  query.window = Aabb::from_centre(start, m.config.local_window_size);
  query.field = &field;
  r.goal = m.selector->select(query);
  r.goal_selection_ms = ms_since(goal_begin);
  if (!r.goal.found) return finish(goal_failure_status(r.goal.status), r.goal.status + ": " + r.goal.message);

  const Vec3 goal_local = r.goal.goal - start;
  if (goal_local.norm() < 1e-6) return finish(PlanStatus::kAtGoal, "the vehicle is at the local goal: hold position");
  m.context.origin_world = start;
  m.context.goal = goal_local;
  m.collect_waypoints(start, path, r.goal);
  r.num_waypoints = static_cast<int>(m.context.waypoints.size());
  double chord = 0.0;
  Vec3 previous = Vec3::Zero();
  for (const Vec3& w : m.context.waypoints) {
    chord += (w - previous).norm();
    previous = w;
  }
  // The plan's one time scale: T from the chord at the nominal speed, raised once when the
  // optimised curve is much longer than its chord (a detour must not be flown fast).
  double T = std::max(chord, 1e-6) / m.options.nominal_speed;
  // The warm start's route: the unflown part of the previous plan, relative to this start.
  std::vector<Vec3> route;
  if (fixed_start && m.options.warm_start && warm.previous != nullptr && warm.previous->success &&
      warm.previous->duration_s > 0.0) {
    route = planner::remaining_positions(*m.trajectory, *warm.previous, warm.elapsed_s, 12);
    for (Vec3& p : route) p -= start;
  }
  const int n = m.options.validation_samples;
  for (int solve = 1;; ++solve) {
    set_start(T);
    r.duration_s = T;
    r.time_scale_solves = solve;
    m.context.duration = T;
    r.stages.clear();
    m.x = m.trajectory->straight_line(goal_local, 1.0);
    r.warm_started = !route.empty() && planner::fit_route(*m.trajectory, route, goal_local, m.x);
    for (Impl::Stage& stage : m.stages) {
      stage.problem->setup(m.context, field);
      StageResult s;
      s.name = stage.name;
      s.summary = stage.solver->solve(*stage.problem, m.x);
      s.field = stage.problem->field_stats();
      r.stages.push_back(std::move(s));
      if (!m.x.allFinite()) {
        r.attempted_parameters = m.x;
        return finish(PlanStatus::kSolverFailed, "stage '" + stage.name + "' (" + r.stages.back().summary.solver +
                                                     ") returned non-finite parameters: " +
                                                     r.stages.back().summary.message);
      }
    }
    r.attempted_parameters = m.x;
    double length = 0.0;
    Vec3 last = Vec3::Zero();
    for (int k = 1; k < n; ++k) {
      const Vec3 p = m.trajectory->derivative(m.x, static_cast<double>(k) / (n - 1), 0);
      length += (p - last).norm();
      last = p;
    }
    if (solve == 1 && length / T > 1.1 * m.options.nominal_speed) {
      T = length / m.options.nominal_speed;
      continue;
    }
    break;
  }

  const auto validation_begin = Clock::now();
  m.points.resize(3, n);
  r.max_speed = 0.0;
  r.max_acceleration = 0.0;
  for (int k = 0; k < n; ++k) {
    const TrajectoryPoint p = m.trajectory->point(m.x, static_cast<double>(k) / (n - 1));
    m.points.col(k) = start + p.position;
    r.max_speed = std::max(r.max_speed, p.velocity.norm() / T);
    r.max_acceleration = std::max(r.max_acceleration, p.acceleration.norm() / (T * T));
  }
  field.evaluate(m.points, m.samples, false);
  Eigen::Index worst = 0;
  r.min_clearance_planned = m.samples.distance.minCoeff(&worst);
  r.min_clearance_tau = static_cast<double>(worst) / (n - 1);
  r.goal_error_m = (m.trajectory->derivative(m.x, 1.0, 0) - goal_local).norm();
  r.validation_ms = ms_since(validation_begin);

  const std::string& termination = r.stages.empty() ? std::string("no stage") : r.stages.back().summary.termination;
  if (!(r.min_clearance_planned >= 0.0)) {
    return finish(PlanStatus::kInCollision, "the optimised trajectory enters an obstacle (field distance " +
                                                std::to_string(r.min_clearance_planned) + " m at tau " +
                                                std::to_string(r.min_clearance_tau) + "); last stage ended by " +
                                                termination + ": hold position");
  }
  if (!(r.goal_error_m <= m.options.goal_tolerance)) {
    return finish(PlanStatus::kGoalNotReached, "the trajectory ends " + std::to_string(r.goal_error_m) +
                                                   " m from the local goal (tolerance " +
                                                   std::to_string(m.options.goal_tolerance) + " m); last stage ended by " +
                                                   termination + ": hold position");
  }
  // Rounding of the sampled maximum: a limit met with equality is not a violation.
  if (r.max_speed > m.v_max * (1.0 + 1e-6) || r.max_acceleration > m.a_max * (1.0 + 1e-6)) {
    char text[200];
    std::snprintf(text, sizeof(text), "the trajectory breaks the dynamic limits: %.3f m/s (v_max %.3f), %.3f m/s^2 (a_max %.3f)",
                  r.max_speed, m.v_max, r.max_acceleration, m.a_max);
    return finish(PlanStatus::kDynamicLimits, std::string(text) + "; last stage ended by " + termination + ": hold position");
  }
  r.parameters = m.x;
  return finish(PlanStatus::kOk, "goal " + r.goal.status + ": " + r.goal.message);
}

std::vector<TrajectorySample> Planner::sample(const PlanResult& result, int count) const {
  if (count < 2) throw Error("planner: sample count must be >= 2");
  const double T = result.duration_s > 0.0 ? result.duration_s : 1.0;
  impl_->trajectory->set_start(result.trajectory_start);
  std::vector<TrajectorySample> samples(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    TrajectorySample& s = samples[static_cast<std::size_t>(k)];
    s.tau = static_cast<double>(k) / (count - 1);
    s.t = s.tau * T;
    const TrajectoryPoint p = impl_->trajectory->point(result.parameters, s.tau);
    s.position = result.start + p.position;
    s.velocity = p.velocity / T;
    s.acceleration = p.acceleration / (T * T);
    s.jerk = p.jerk / (T * T * T);
  }
  return samples;
}

TrajectorySample Planner::sample_at(const PlanResult& result, double t) const {
  const double T = result.duration_s > 0.0 ? result.duration_s : 1.0;
  impl_->trajectory->set_start(result.trajectory_start);
  TrajectorySample s;
  s.t = std::clamp(t, 0.0, T);
  s.tau = s.t / T;
  const TrajectoryPoint p = impl_->trajectory->point(result.parameters, s.tau);
  s.position = result.start + p.position;
  s.velocity = p.velocity / T;
  s.acceleration = p.acceleration / (T * T);
  s.jerk = p.jerk / (T * T * T);
  return s;
}

TrajectoryMetrics measure(const std::vector<TrajectorySample>& samples, const Vec3& goal, const World& world) {
  if (samples.size() < 2) throw Error("measure: needs at least two trajectory samples");
  TrajectoryMetrics m;
  m.min_clearance_m = std::numeric_limits<double>::infinity();
  double clearance_sum = 0.0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const TrajectorySample& s = samples[k];
    const double d = world.distance(s.position);
    m.min_clearance_m = std::min(m.min_clearance_m, d);
    clearance_sum += d;
    m.max_velocity = std::max(m.max_velocity, s.velocity.norm());
    m.max_acceleration = std::max(m.max_acceleration, s.acceleration.norm());
    if (k > 0) {
      const TrajectorySample& p = samples[k - 1];
      m.path_length_m += (s.position - p.position).norm();
      m.jerk_integral += 0.5 * (s.t - p.t) * (s.jerk.squaredNorm() + p.jerk.squaredNorm());
    }
  }
  m.mean_clearance_m = clearance_sum / static_cast<double>(samples.size());
  m.goal_error_m = (samples.back().position - goal).norm();
  return m;
}

}  // namespace c3to
