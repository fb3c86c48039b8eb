#pragma once
// The C-3TO local planner: a start check, goal selection, then the pipeline's stages in order
// (the paper: an initial waypoint fit, then the main optimisation on the field), then
// validation: success means the planning field's distance (or a validation field's, where it
// observed) is at least the pipeline's robot_radius at points at most validation_spacing apart
// along the whole trajectory, in known space (unless the pipeline's unknown_is_free), and the
// end reaches the goal.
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
#include "c3to/trajectory.hpp"
#include "c3to/trajectory_metrics.hpp"
#include "c3to/world.hpp"

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace c3to {

/// Counters of the batched field queries made by a problem (or a whole plan).
struct FieldQueryStats {
  long calls = 0;       ///< DistanceField::evaluate calls
  long points = 0;      ///< points queried over all calls
  double time_ms = 0.0; ///< wall time inside those calls

  FieldQueryStats& operator+=(const FieldQueryStats& o) {
    calls += o.calls;
    points += o.points;
    time_ms += o.time_ms;
    return *this;
  }
};

/// The vehicle at the replanning instant (world frame; m, m/s, m/s^2).
struct VehicleState {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
};

struct PlannerOptions {
  /// Metres (default 0.05, > 0): validation samples the final trajectory on the planning field
  /// at points this far apart along its arc (both ends included), so that no stretch longer
  /// than this goes unchecked however long the trajectory is.
  double validation_spacing = 0.05;
  /// Metres (default 0.05): a plan whose end misses the local goal by more fails.
  double goal_tolerance = 0.05;
  /// m/s (default 1.0): the one time scale of a plan, t = tau * T. T starts as the chord length
  /// of the waypoint polyline start -> waypoints -> goal divided by this speed (the stages'
  /// `dynamic_limits` and a fixed start state use this T); while the optimised trajectory's mean
  /// speed (arc length / T) exceeds this speed by more than 10 %, or its speed or acceleration
  /// sampled at 65 taus (of the first limits_horizon_s) exceeds v_max / a_max, T is stretched by the factor that fixes it
  /// (speeds scale with 1 / T, accelerations with 1 / T^2) and the plan solved again, at most 4
  /// solves; the solve that needed the least stretch is kept. A short plan is not a fast one.
  double nominal_speed = 1.0;
  /// m/s and m/s^2 (defaults infinite: no limit): the dynamic limits of the time scale and of
  /// validation when the pipeline has no `dynamic_limits` term (with one, its v_max / a_max).
  /// A plan whose validation samples break them is kDynamicLimits, not a success.
  double v_max = std::numeric_limits<double>::infinity();
  double a_max = std::numeric_limits<double>::infinity();
  /// Seconds (default infinite: the whole plan): v_max / a_max are checked (for the time scale
  /// and in validation) on the plan's first limits_horizon_s only. A receding-horizon flight
  /// flies only the first replanning period of each plan (a failed next plan brakes within
  /// a_max), so the end of a plan it never flies need not keep the limits; PlanResult's
  /// max_speed / max_acceleration are then over that part.
  double limits_horizon_s = std::numeric_limits<double>::infinity();
  /// Warm start (default true): plan(state, ..., warm) with a previous plan starts the first
  /// stage from the unflown part of that plan (followed by the straight line to the new goal)
  /// instead of the straight line start -> goal.
  bool warm_start = true;
  /// Escape (default true): a start closer to obstacles than the pipeline's robot_radius but
  /// outside them (field distance d0 with 0 < d0 < robot_radius; where a braking manoeuvre can
  /// leave the vehicle) is planned from instead of failing kStartInCollision on every plan. The
  /// plan is flagged PlanResult::escape and validated by the escape rule (Validation::
  /// clearance_met): the samples before the first one that reaches robot_radius may be closer
  /// than it but none closer than d0 - escape_tolerance; from that sample on every sample keeps
  /// robot_radius. false: such a start is kStartInCollision (the paper's check).
  bool escape = true;
  /// Metres (default 0.01, >= 0): how much closer than the start an escape may come.
  double escape_tolerance = 0.01;
  /// Detours (default 2, 0 to 4; 0: off, the paper's single solve). When no solve keeps the
  /// clearance (Validation::clearance_met; the optimiser settled in a local minimum beside an
  /// obstacle, typically when the straight start runs into it), the plan is solved again with
  /// the first stage's waypoints bent through a via point beside the failed trajectory's closest
  /// sample: first level across the trajectory on the side the field's gradient points to (away
  /// from the obstacle), then on the far side, then (3 and 4) above or below it, away first
  /// (level first: a LiDAR's rings see beside the vehicle, seldom above or below it). A via point is the first point, marching out from that sample in 0.1 m steps up to
  /// detour_max_offset, whose field distance is at least robot_radius + detour_clearance; the
  /// march stops at the local window's border, where a local window around the point (90 % of
  /// its size) would no longer hold the path's waypoint nearest to it (the next plan would have
  /// none) and, unless unknown is free, at unknown space.
  /// Detours are solved in order until one keeps the clearance (PlanResult::detour); each costs
  /// about one more solve. A plan that passes needs none, so a successful plan's cost is unchanged.
  int detours = 2;
  /// Detour to the via point (default false): when no detour through a via point reaches the
  /// local goal with the clearance, the detours are solved again ending at their via points (the
  /// waypoints before it, then the via point as the goal). Such a plan is a success that stops
  /// short of the local goal (PlanResult::ends_at_via()): in a receding-horizon flight it can
  /// move the vehicle to where its sensor sees past the obstacle instead of hovering before it
  /// (FlightOptions::detour_to_via, off by default: see there). The default of the plans whose
  /// PlanRequest does not say (Planner::plan).
  bool detour_to_via = false;
  /// Metres (default 0.3, >= 0): the clearance a detour's via point keeps beyond robot_radius.
  double detour_clearance = 0.3;
  /// Metres (default 2.0, >= 0.1): how far from the closest sample a via point may lie.
  double detour_max_offset = 2.0;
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
  kStartUnknown,        ///< the field reports the start as unknown or outside its bounds
                        ///< (and the pipeline's unknown_is_free is false)
  kStartInCollision,    ///< the field distance at the start is <= 0 (inside an obstacle), or
                        ///< below the robot radius with PlannerOptions::escape off
  kInvalidPath,         ///< empty path or a non-finite waypoint
  kNoWaypointInWindow,  ///< the waypoint nearest the vehicle lies outside the local window
  kNoSafeGoal,          ///< no point of the in-window path is a safe goal in known space
  kNonFinite,           ///< a stage met a non-finite cost, Jacobian or field value (the message
                        ///< names the stage and the term)
  kSolverFailed,        ///< a stage returned non-finite parameters
  kInCollision,         ///< a validation sample is closer than the robot radius to an obstacle
                        ///< (an escape: breaks the escape rule, Validation::clearance_met)
  kEntersUnknown,       ///< a validation sample lies in unknown space or outside the field
                        ///< (and the pipeline's unknown_is_free is false)
  kGoalNotReached,      ///< the optimised trajectory ends further than goal_tolerance from the goal
  kDynamicLimits,       ///< the pipeline's dynamic_limits v_max / a_max are broken on the samples
};

/// "ok", "at_goal", "invalid_start", "start_unknown", "start_in_collision", "invalid_path",
/// "no_waypoint_in_window", "no_safe_goal", "non_finite", "solver_failed", "in_collision",
/// "enters_unknown", "goal_not_reached", "dynamic_limits_exceeded".
const char* to_string(PlanStatus status);

struct StageResult {
  std::string name;          ///< the pipeline's stage name
  SolveSummary summary;
  FieldQueryStats field;     ///< the stage problem's batched queries
  /// Empty, or what produced the stage's first non-finite value (StageProblem::non_finite_reason).
  std::string non_finite;
};

/// The planning-field check of one trajectory (PlanResult::validation).
struct Validation {
  int samples = 0;                      ///< points checked, at most validation_spacing apart along the arc
  double spacing_m = 0.0;               ///< the largest distance between consecutive sample points
  /// Smallest field distance over the samples (NaN when none ran), where it occurs (tau and the
  /// world position) and its status there.
  double min_clearance = std::numeric_limits<double>::quiet_NaN();
  double min_clearance_tau = 0.0;
  Vec3 min_clearance_position = Vec3::Zero();
  PointStatus min_clearance_status = PointStatus::kObserved;
  int unknown_samples = 0;              ///< samples whose status is kUnknown or kOutside
  double unknown_share = std::numeric_limits<double>::quiet_NaN();  ///< unknown_samples / samples
  double first_unknown_tau = -1.0;      ///< tau of the first of them, -1 when none
  /// Whether the samples keep the clearance the plan needs: robot_radius at every sample, or for
  /// an escape (PlanResult::escape) the escape rule of PlannerOptions::escape. first_short_tau:
  /// the tau of the first sample that breaks it (-1 when none).
  bool clearance_met = false;
  double first_short_tau = -1.0;
  /// With a validation field (Planner::plan's validation_field): the samples it decided (those it
  /// observed), and what clearance_met would have been on the planning field alone (without
  /// one: clearance_met).
  int judged_samples = 0;
  bool planning_field_clearance_met = false;
};

/// One plan. Positions are in the world frame unless said otherwise.
struct PlanResult {
  bool success = false;
  PlanStatus status = PlanStatus::kSolverFailed;
  std::string message;

  Vec3 start = Vec3::Zero();
  double start_clearance = std::numeric_limits<double>::quiet_NaN();  ///< field distance at the start
  /// The start lay within robot_radius (0 < start_clearance < robot_radius) and was planned from
  /// as an escape (PlannerOptions::escape).
  bool escape = false;
  double robot_radius = 0.0;            ///< the pipeline's robot_radius used for this plan
  VehicleState start_state;             ///< the state planned from (position = start)
  /// The start constraint of `parameters` (tau units): fixed for plan(VehicleState), free for
  /// the paper's plan(Vec3). sample() applies it.
  TrajectoryStart trajectory_start;
  bool warm_started = false;            ///< the first stage began from the previous plan
  /// 0: the trajectory fits the plan's own waypoints; k > 0: it came from the k-th detour
  /// (PlannerOptions::detours). detours_tried: how many detours were solved (0 when none was needed).
  int detour = 0;
  int detours_tried = 0;
  /// Where the trajectory ends, world frame: the local goal, or the via point of a detour that
  /// ends there (PlannerOptions::detour_to_via). NaN when no stage ran.
  Vec3 end = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  bool ends_at_via() const { return detour > 0 && goal.found && (end - goal.goal).norm() > 1e-9; }
  int time_scale_solves = 0;            ///< solves of the stages while T was stretched (1 to 4)
  /// The start constraint of `attempted_parameters` (equal to trajectory_start on success; on
  /// failure trajectory_start is the free hold and this keeps what the stages optimised).
  TrajectoryStart attempted_start;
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
  /// The validation of the attempted trajectory (samples 0 when none ran). On failure these stay
  /// the attempted trajectory's figures, not the fallback's.
  Validation validation;
  /// validation.min_clearance and validation.min_clearance_tau (kept for existing readers).
  double min_clearance_planned = std::numeric_limits<double>::quiet_NaN();
  double min_clearance_tau = 0.0;
  double goal_error_m = std::numeric_limits<double>::quiet_NaN();  ///< |p(1) - end| (attempted)
  /// Largest speed (m/s) and acceleration (m/s^2) over the validation samples of the attempted
  /// trajectory for the time scale duration_s (NaN when none ran); the limits checked against
  /// them are the pipeline's dynamic_limits v_max / a_max (without that term
  /// PlannerOptions::v_max / a_max, infinite by default).
  double max_speed = std::numeric_limits<double>::quiet_NaN();
  double max_acceleration = std::numeric_limits<double>::quiet_NaN();
  double v_max = std::numeric_limits<double>::infinity();
  double a_max = std::numeric_limits<double>::infinity();

  FieldQueryStats field;     ///< every field query of the plan (goal selection, stages, validation)
  double goal_selection_ms = 0.0;
  double validation_ms = 0.0;
  double loop_time_ms = 0.0; ///< the whole plan() call

  /// The parameterisation with trajectory_start (for `parameters`) and with attempted_start (for
  /// `attempted_parameters`; the same object when both starts agree): copies the planner made for
  /// this result (Trajectory::clone), never changed, so that the result samples itself after the
  /// planner is gone and from any thread. Null in a result no planner made (then sampling throws).
  std::shared_ptr<const Trajectory> trajectory;
  std::shared_ptr<const Trajectory> attempted_trajectory;

  /// `count` (>= 2) samples of `parameters`, evenly spaced in tau over [0, 1]; velocities per
  /// second for the time scale duration_s (1 s when it is not > 0).
  std::vector<TrajectorySample> sample(int count) const;
  /// One sample of `parameters` at time t (seconds, clamped to [0, duration_s]).
  TrajectorySample sample_at(double t) const;
  /// The same for other parameters on this result's time scale, e.g. attempted_parameters of a
  /// failed plan: sampled with trajectory_start when their count fits it, else with
  /// attempted_start (throws c3to::Error when neither fits).
  std::vector<TrajectorySample> sample(const Eigen::VectorXd& parameters, int count) const;
  /// The polynomial coefficients of `parameters` (as sample() picks their start constraint), as
  /// Trajectory::coefficients gives them; coefficients_of(parameters) is `coefficients`.
  std::vector<std::vector<double>> coefficients_of(const Eigen::VectorXd& parameters) const;

  /// A multi-line human summary in the manner of ceres::Solver::Summary::FullReport().
  std::string report() const;
};

/// What one plan() call asks beyond the planner's options (every member's default: the options').
struct PlanRequest {
  /// Whether detours may end at their via point in this plan (PlannerOptions::detour_to_via;
  /// default: unset, the option). flight::Replanner asks for it while the vehicle is stuck at rest.
  std::optional<bool> detour_to_via;
};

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
  ///
  /// `validation_field` (optional) judges the optimised trajectory where it has observed: there
  /// its distances replace the planning field's in the validation (both ways: a sample the
  /// planning field reads too close passes when the validation field reads it clear, and the
  /// reverse). The optimisation and the goal selection stay on `field`. c3to::fly gives a
  /// neural field's teacher (FlightOptions::teacher_guard): the voxel map the network learns
  /// from knows its walls to a voxel, where the network's fit can read a door narrower or a
  /// floor further away than it is.
  ///
  /// `request` asks this call for what differs from the options (PlanRequest), e.g. detours
  /// that end at their via point.
  PlanResult plan(const VehicleState& state, const GlobalPath& path, const DistanceField& field,
                  const WarmStart& warm = {}, const DistanceField* validation_field = nullptr,
                  const PlanRequest& request = {});

  /// The planning trajectory; its start constraint is that of the last plan().
  const Trajectory& trajectory() const;
  const PipelineConfig& config() const;
  const PlannerOptions& options() const;

 private:
  PlanResult plan_from(const VehicleState& state, bool fixed_start, const GlobalPath& path, const DistanceField& field,
                       const WarmStart& warm, const DistanceField* validation_field, const PlanRequest& request);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace c3to
