#pragma once
// The flight loop's replanning policy: one plan from the vehicle's state on the newest
// snapshot, with the recovery rules that keep a vehicle going where the paper's single plan
// would hover:
//   - nearer local goals: when the optimised trajectory fails (it cuts a corner, enters unknown
//     space, misses its goal), the plan is made again towards nearer points of the path — the
//     furthest waypoint in sight, half way to the failed goal, then the next waypoint — before
//     the vehicle brakes; a nearer plan is flown only when it stays in observed space;
//   - a vehicle stuck at rest (failed plans in a row, below 0.05 m/s) may end its plan at a
//     detour's via point beside the obstacle (FlightOptions::detour_to_via_when_stuck);
//   - a vehicle stuck (failed plans in a row at rest, or no progress along the path for half the
//     stall time) has the global path planned again from where it is on the current map, once
//     per stop (FlightOptions::global_replan_when_stuck), when the pipeline has a global_planner.
//   - a guard field (set_guard: c3to fly gives the pipeline's field.teacher, the voxel ESDF a
//     SIREN learns from) judges every trajectory where it has observed (Planner::plan's
//     validation_field): a trajectory that comes closer than robot_radius to what the guard
//     observed is refused, one the network reads too close where the guard reads it clear
//     passes, so that a network's error where its teacher knows better neither flies the
//     vehicle into a wall nor holds it before a door (FlightOptions::teacher_guard).
// The paper's behaviour is one plan and nothing else: nearer_goal_attempts = 0,
// detour_to_via_when_stuck = 0, global_replan_when_stuck = 0, teacher_guard = false. c3to::fly and the ROS planner node
// replan through it, so that a vehicle recovers the same way in simulation and on a robot.

#include "c3to/flight.hpp"
#include "c3to/planner.hpp"

namespace c3to::flight {

class GlobalRoute;   // the flight's global path (framework/flight/global_route.hpp)
class PathProgress;  // the vehicle's projection onto it (framework/flight/path_progress.hpp)

/// Trajectories whose verdict the guard field changed (Replanner::set_guard).
struct GuardCounts {
  int vetoes = 0;  ///< refused, where the planning field read them clear
  int passes = 0;  ///< passed, where the planning field read them closer than robot_radius
};

/// What one replanning step did.
struct Replan {
  PlanResult result;
  bool stuck = false;                ///< planned for a vehicle stuck at rest (via points allowed)
  int nearer_goal_attempts = 0;      ///< plans towards nearer local goals after the first failed
  bool global_replan = false;        ///< the global path was planned again for the stuck vehicle
  GuardCounts guard;                 ///< trajectories of this step the guard field decided
};

class Replanner {
 public:
  Replanner(const PipelineConfig& config, const PluginRegistry& registry, const PlannerOptions& planner_options,
            const FlightOptions& options);

  /// Plans from `state` along `path` on `field` with the local recovery rules (nearer goals,
  /// via points for a vehicle stuck at rest); the global path is the caller's.
  Replan plan(const VehicleState& state, const GlobalPath& path, const DistanceField& field, const WarmStart& warm);
  /// The same along `route`'s path, which is first replanned when the map shows it blocked, or
  /// from the vehicle when it is stuck at rest (FlightOptions::global_replan_when_stuck). The
  /// plan aims along the stretch of the path ahead of the vehicle's projection that stays in the
  /// local window (PathProgress::ahead), so that a loop's later leg, or one behind a wall, that
  /// passes near the vehicle is not taken for the way on; `progress` follows a new path.
  /// `stalling`: the flight has made no progress along the path for half its stall time (a
  /// vehicle that hovers before a stepped-back goal plans successfully and is stuck all the
  /// same); it asks for a new global path as a failed vehicle at rest does.
  Replan plan(const VehicleState& state, GlobalRoute& route, PathProgress& progress, const DistanceField& field,
              const WarmStart& warm, bool stalling = false);

  /// The field that judges every trajectory where it has observed (null: none), for the plans
  /// that follow: its distances replace the planning field's in the validation (Planner::plan's
  /// validation_field). A refused trajectory is kInCollision, and the nearer local goals are
  /// tried as for any failed trajectory.
  void set_guard(FieldPtr guard) { guard_ = std::move(guard); }

  int failed_in_a_row() const { return failed_in_a_row_; }

 private:
  /// Whether a plan failed in its trajectory (not before it: start, goal selection), so that a
  /// nearer goal may pass where the goal selector's did not.
  static bool trajectory_failed(const PlanResult& result);
  /// Plans towards nearer points of `path` than `failed`'s goal; returns the first that succeeds
  /// (or `failed` when none does) and counts the attempts.
  PlanResult plan_nearer(const VehicleState& state, const GlobalPath& path, const DistanceField& field,
                         const WarmStart& warm, const PlanRequest& request, PlanResult failed, int& attempts,
                         GuardCounts& guard);
  /// planner_.plan() validated by the guard field where it observed, the verdicts it changed
  /// counted in `counts`.
  PlanResult guarded_plan(const VehicleState& state, const GlobalPath& path, const DistanceField& field,
                          const WarmStart& warm, const PlanRequest& request, GuardCounts& counts);

  FlightOptions options_;
  double robot_radius_;
  Vec3 window_size_;
  Planner planner_;  // a stuck vehicle's plans ask it for detours that end at their via point
  FieldPtr guard_;
  int failed_in_a_row_ = 0;
  bool replanned_while_stuck_ = false;
};

}  // namespace c3to::flight
