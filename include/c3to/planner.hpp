#pragma once
// The C-3TO local planner: goal selection, then the pipeline's stages in order (the paper:
// an initial waypoint fit, then the main optimisation on the field), then validation.
//
//   PluginRegistry registry;
//   PipelineConfig config = load_pipeline("ceres.yaml", registry);
//   Planner planner(config, registry);
//   PlanResult result = planner.plan(start, global_path, *field->snapshot());
//   std::cout << result.report();
//
// The planner creates its trajectory, goal selector, solvers and cost terms once and reuses them
// (and all their buffers) for every plan. One plan at a time: a Planner is not thread-safe.

#include "c3to/goal_selector.hpp"
#include "c3to/optimizer.hpp"
#include "c3to/pipeline.hpp"
#include "c3to/stage_problem.hpp"
#include "c3to/trajectory.hpp"
#include "c3to/world.hpp"

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace c3to {

/// The vehicle at the replanning instant (world frame; m, m/s, m/s^2).
struct VehicleState {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
};

struct PlannerOptions {
  /// Taus checked on the planning field after the last stage, evenly spaced over [0, 1]
  /// (default 101). A plan whose smallest sampled distance is below zero never succeeds.
  int validation_samples = 101;
  /// Metres (default 0.05): a plan whose end misses the local goal by more fails.
  double goal_tolerance = 0.05;
  /// m/s (default 1.0): the one time scale of a plan, t = tau * T. T is set before the stages
  /// run as the chord length of the waypoint polyline start -> waypoints -> goal divided by this
  /// speed (the stages' `dynamic_limits` and a fixed start state use this T); when the optimised
  /// trajectory is longer than the chord, so that its mean speed would exceed this speed by more
  /// than 10 %, the plan is solved again once with T = arc length / speed, so a short plan with
  /// a long detour is not a fast one.
  double nominal_speed = 1.0;
  /// Warm start (default true): plan(state, ..., warm) with a previous plan starts the first
  /// stage from the unflown part of that plan (followed by the straight line to the new goal)
  /// instead of the straight line start -> goal.
  bool warm_start = true;
};

struct PlanResult;

/// The previous plan and how far the vehicle has flown along it, for a warm start.
struct WarmStart {
  const PlanResult* previous = nullptr;  ///< null: no warm start
  double elapsed_s = 0.0;                       ///< time flown along `previous` (t = tau * T)
};

enum class PlanStatus {
  kOk,                  ///< the trajectory is safe on the planning field and reaches the goal
  kAtGoal,              ///< the vehicle already is at the local goal: hold position (success)
  kInvalidStart,        ///< the start is not finite
  kStartInCollision,    ///< the field distance at the start is below zero
  kInvalidPath,         ///< empty path or a non-finite waypoint
  kNoWaypointInWindow,  ///< the waypoint nearest the vehicle lies outside the local window
  kNoSafeGoal,          ///< no point of the in-window path is outside obstacles
  kSolverFailed,        ///< a stage returned non-finite parameters or the field failed
  kInCollision,         ///< the optimised trajectory's sampled clearance is below zero
  kGoalNotReached,      ///< the optimised trajectory ends further than goal_tolerance from the goal
  kDynamicLimits,       ///< the pipeline's dynamic_limits v_max / a_max are broken on the samples
};

/// "ok", "at_goal", "invalid_start", "start_in_collision", "invalid_path",
/// "no_waypoint_in_window", "no_safe_goal", "solver_failed", "in_collision", "goal_not_reached",
/// "dynamic_limits_exceeded".
const char* to_string(PlanStatus status);

struct StageResult {
  std::string name;          ///< the pipeline's stage name
  SolveSummary summary;
  FieldQueryStats field;     ///< the stage problem's batched queries
};

/// One plan. Positions are in the world frame unless said otherwise.
struct PlanResult {
  bool success = false;
  PlanStatus status = PlanStatus::kSolverFailed;
  std::string message;

  Vec3 start = Vec3::Zero();
  VehicleState start_state;             ///< the state planned from (position = start)
  /// The start constraint of `parameters` (tau units): fixed for plan(VehicleState), free for
  /// the paper's plan(Vec3). Planner::sample() applies it.
  TrajectoryStart trajectory_start;
  bool warm_started = false;            ///< the first stage began from the previous plan
  int time_scale_solves = 0;            ///< 1, or 2 when T was raised after the first solve
  LocalGoal goal;                       ///< the goal selector's answer
  int num_waypoints = 0;                ///< waypoints fitted (the last is the goal)

  /// The trajectory to fly, in the local frame whose origin is `start`. On failure this is the
  /// safe fallback: all parameters zero, i.e. hold position at the start (p(tau) = 0).
  Eigen::VectorXd parameters;
  /// What the last stage produced, kept also on failure for diagnosis (empty when no stage ran).
  Eigen::VectorXd attempted_parameters;
  std::vector<std::vector<double>> coefficients;  ///< of `parameters`, per axis, highest order first
  double duration_s = 0.0;                        ///< T: t = tau * T

  std::vector<StageResult> stages;
  /// Smallest field distance over the validation samples of the attempted trajectory (NaN when
  /// none ran), and the tau where it occurs.
  double min_clearance_planned = std::numeric_limits<double>::quiet_NaN();
  double min_clearance_tau = 0.0;
  double goal_error_m = std::numeric_limits<double>::quiet_NaN();  ///< |p(1) - goal| (attempted)
  /// Largest speed (m/s) and acceleration (m/s^2) over the validation samples of the attempted
  /// trajectory for the time scale duration_s (NaN when none ran); the limits checked against
  /// them are the pipeline's dynamic_limits v_max / a_max (infinite without that term).
  double max_speed = std::numeric_limits<double>::quiet_NaN();
  double max_acceleration = std::numeric_limits<double>::quiet_NaN();
  double v_max = std::numeric_limits<double>::infinity();
  double a_max = std::numeric_limits<double>::infinity();

  FieldQueryStats field;     ///< every field query of the plan (goal selection, stages, validation)
  double goal_selection_ms = 0.0;
  double validation_ms = 0.0;
  double loop_time_ms = 0.0; ///< the whole plan() call

  /// A multi-line human summary in the manner of ceres::Solver::Summary::FullReport().
  std::string report() const;
};

/// One sample of a trajectory in time units (t in seconds, derivatives per second).
struct TrajectorySample {
  double tau = 0.0;
  double t = 0.0;
  Vec3 position = Vec3::Zero();  ///< world frame
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
  Vec3 jerk = Vec3::Zero();
};

/// Quality of a trajectory measured against exact geometry.
struct TrajectoryMetrics {
  double min_clearance_m = 0.0;
  double mean_clearance_m = 0.0;
  double path_length_m = 0.0;    ///< polyline through the samples
  double goal_error_m = 0.0;     ///< |last sample - goal|
  double max_velocity = 0.0;     ///< m/s
  double max_acceleration = 0.0; ///< m/s^2
  double jerk_integral = 0.0;    ///< integral of |jerk|^2 dt, m^2/s^5 (trapezoid over the samples)
};

/// Metrics of `samples` (at least two, as from Planner::sample) against `world`.
TrajectoryMetrics measure(const std::vector<TrajectorySample>& samples, const Vec3& goal, const World& world);

class Planner {
 public:
  /// Creates every component of `config` from `registry` (which must hold its classes; the
  /// field is not created: plan() takes a snapshot). Throws c3to::Error naming the pipeline
  /// entry for a component that cannot be created.
  Planner(const PipelineConfig& config, const PluginRegistry& registry, PlannerOptions options = {});
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// Plans from `start` (world frame) along `path` on `field`. Never throws for bad input
  /// (that is a status); throws c3to::Error only when a component rejects the configuration
  /// (e.g. a constraint term given to a solver without constraints).
  ///
  /// This is the paper's single plan from a standing start: the trajectory's start velocity and
  /// acceleration are free parameters (15 for the quintic), so the optimiser picks the initial
  /// velocity. A vehicle that must join the plan smoothly calls plan(VehicleState) instead (a
  /// state at rest fixes both at zero).
  PlanResult plan(const Vec3& start, const GlobalPath& path, const DistanceField& field);

  /// Plans from the vehicle's full state: the trajectory starts at state.position with
  /// velocity state.velocity and acceleration state.acceleration at t = 0 (fixed, not
  /// optimised: p'(0) = v T, p''(0) = a T^2 in tau units), so consecutive plans join with
  /// continuous velocity and acceleration. `warm` (optional) starts the first stage from the
  /// unflown part of the previous plan. Needs a parameterisation that supports a fixed start
  /// (quintic_polynomial with degree >= 3); otherwise throws c3to::Error.
  PlanResult plan(const VehicleState& state, const GlobalPath& path, const DistanceField& field,
                  const WarmStart& warm = {});

  /// `count` (>= 2) samples of result.parameters (with result.trajectory_start), evenly spaced
  /// in tau over [0, 1]; velocities per second for the time scale result.duration_s.
  std::vector<TrajectorySample> sample(const PlanResult& result, int count) const;
  /// One sample of result.parameters at time t (seconds, clamped to [0, duration_s]).
  TrajectorySample sample_at(const PlanResult& result, double t) const;

  const Trajectory& trajectory() const;
  const PipelineConfig& config() const;
  const PlannerOptions& options() const;

 private:
  PlanResult plan_from(const VehicleState& state, bool fixed_start, const GlobalPath& path, const DistanceField& field,
                       const WarmStart& warm);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace c3to
