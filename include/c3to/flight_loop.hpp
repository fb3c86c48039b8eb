#pragma once
// The closed loop's core: what a vehicle does at each replanning instant and between them,
// whoever drives it. c3to::fly (the simulator), `c3to replay` (a recording) and the ROS planner
// node (a robot) each build one LocalLoop and feed it their clock, their vehicle's state and
// their newest field snapshot; the rules below are therefore the same in simulation, in a
// replay and on a robot:
//   - replanning: flight::Replanner along the global route (nearer local goals, via points and a
//     new global path for a stuck vehicle, the guard field), warm-started from the motion flown;
//   - following: a successful plan is flown from the instant it was made; a failed plan brakes
//     along the rest of the last safe trajectory (one braking manoeuvre stands until a plan
//     succeeds); a plan that runs out before the next one brakes from its end state;
//   - progress: the path length left along the global route, from which the stall rule (no
//     progress for FlightOptions::stall_time_s) and the stalling signal of the replanner (half
//     of it) are derived. A loop's straight-line distance to its goal grows on the way out;
//     the path length left does not.
// The driver keeps what is its own: sensing and mapping, the ground truth and the recording
// (flight::FlightRecord), and when a flight ends.

#include "c3to/flight.hpp"
#include "c3to/flight_motion.hpp"

#include <memory>
#include <optional>
#include <string>

namespace c3to::flight {

class GlobalRoute;  // the route's keeper (framework/flight/global_route.hpp)

/// The dynamic limits a loop flies with: the pipeline's `dynamic_limits` term's v_max and a_max
/// when it has one (and then the braking deceleration is that a_max), else FlightOptions' v_max,
/// a_max and braking_deceleration.
struct LoopLimits {
  double v_max = 0.0, a_max = 0.0, braking_deceleration = 0.0;
  static LoopLimits of(const PipelineConfig& config, const FlightOptions& options);
};

/// The stall rule's verdict (LocalLoop::track).
struct Stall {
  FlightStatus status = FlightStatus::kNoProgress;  ///< kNoProgress, or kOscillation when the
                                                    ///< vehicle flew more than 4 stall_progress_m meanwhile
  std::string message;
};

class LocalLoop {
 public:
  /// A loop along a given global path (the ROS planner node, a replay): a new path comes through
  /// set_path(). The pipeline's global_planner, when it has one, may replace the path for a
  /// stuck vehicle (FlightOptions::global_replan_when_stuck). Throws c3to::Error for options out
  /// of range (FlightOptions) or a component that cannot be created.
  LocalLoop(const PipelineConfig& config, const PluginRegistry& registry, const GlobalPath& path,
            const FlightOptions& options);
  /// A loop along a scenario's route: its path, or for a goal-only scenario the path the
  /// pipeline's global_planner plans on the prior map (plan_on_prior_map) and again whenever the
  /// map shows it blocked; the search box grows by FlightOptions::global_planning_margin_m.
  LocalLoop(const PipelineConfig& config, const PluginRegistry& registry, const Scenario& scenario,
            const FlightOptions& options);
  ~LocalLoop();
  LocalLoop(const LocalLoop&) = delete;
  LocalLoop& operator=(const LocalLoop&) = delete;

  /// Plans the first path of a goal-only scenario on its prior map (see GlobalRoute); false when
  /// there is none (route() says why). A scenario that gives its path keeps it.
  bool plan_on_prior_map(const Scenario& scenario);
  /// Replaces the global path (a new one on the ROS path topic); progress starts on it from `position`.
  void set_path(const GlobalPath& path, const Vec3& position);

  /// One replanning step at time `t` (seconds on the driver's clock, never decreasing) from
  /// `state` on `field` (null: no snapshot yet, no plan), with `guard` (null: none) judging the
  /// trajectory where it observed (Replanner::set_guard). The vehicle then follows the plan, or
  /// brakes, as the rules at the top say; before the first plan it holds. The record has the
  /// plan, its window, age, jumps and the recovery rules' figures; not its ground-truth figures
  /// (FlightRecord::add_plan measures them).
  FlightPlan replan(const VehicleState& state, double t, const FieldPtr& field, const FieldPtr& guard,
                    double snapshot_age_s);
  /// Whether the plan being flown has become unsafe on `field`, a snapshot newer than the one
  /// it was planned on (FlightOptions::replan_when_invalidated): a point of the trajectory's rest
  /// from `t` on, 5 cm apart, that the field reads closer to an obstacle than the planning
  /// radius (the pipeline's robot_radius), or that is unknown where the pipeline reads unknown
  /// space as occupied (PipelineConfig::unknown_is_free), as the planner's validation judges.
  /// A driver that gets a new snapshot between plans asks this and, when true, replans at once.
  /// False while braking, before the first plan, when the option is off, and on a snapshot the
  /// plan was already judged on (made on it, or checked against it before: a driver may ask at
  /// every step, and each snapshot is checked once).
  bool plan_invalidated(const DistanceField& field, double t);
  /// Brakes from `state` at `t` without planning (a driver's reason, e.g. a stale map), along the
  /// rest of the last safe trajectory; nothing while a braking manoeuvre stands.
  void brake(const VehicleState& state, double t);

  /// The commanded state at `t` (at or after the last step): a motion that has run out before
  /// `t` is continued by braking from its end state (counted in brakes()).
  VehicleState state_at(double t);
  /// The motion flown (null before the first replan or brake) and the time it began.
  const Motion* motion() const;
  double motion_begin() const;

  /// Moves the vehicle's projection on the global path to `position` at `t`, `flown_m` being the
  /// distance flown since take-off, and applies the stall rule: a Stall when the path length
  /// left has not shrunk by FlightOptions::stall_progress_m for stall_time_s. A new global path
  /// restarts the count from its own length, within the same stall time.
  std::optional<Stall> track(const Vec3& position, double t, double flown_m);
  /// Metres left along the global path from `position`: from its projection to the end, plus
  /// the way to the projection (a vehicle beside the path's end still has that to fly).
  double path_left(const Vec3& position) const;

  const GlobalPath& path() const;
  /// The limits the loop flies with (LoopLimits::of its pipeline and options).
  const LoopLimits& limits() const;
  const GlobalRoute& route() const;
  /// Braking manoeuvres begun: after failed plans, at brake(), and when a plan ran out.
  int brakes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace c3to::flight
