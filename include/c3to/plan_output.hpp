// The files of one plan (what `c3to plan` writes): DIR/result.json and DIR/trajectory.csv.

#pragma once

#include "c3to/planner.hpp"
#include "c3to/scenario.hpp"

#include <optional>
#include <string>
#include <vector>

namespace c3to {

/// The trajectory the last stage produced when the plan failed and the fallback is flown instead:
/// its planning-field validation is in PlanResult::validation, its ground truth here.
struct AttemptedTrajectory {
  std::vector<std::vector<double>> coefficients;  ///< per axis, highest order first
  TrajectoryMetrics metrics;                      ///< against the scenario's ground truth
  Vec3 start_velocity = Vec3::Zero();             ///< m/s at t = 0
  Vec3 start_acceleration = Vec3::Zero();         ///< m/s^2 at t = 0
};

/// One plan and what it was measured against.
struct PlanOutputs {
  std::string scenario;                            ///< the scenario's name
  std::string pipeline;                            ///< the pipeline's source (file or embedded name)
  PlanResult result;
  std::vector<TrajectorySample> samples;           ///< of the flown trajectory (the fallback on failure)
  TrajectoryMetrics metrics;                       ///< of `samples` against the ground truth
  std::optional<AttemptedTrajectory> attempted;    ///< set only on failure, when an attempt exists
  double robot_radius = 0.3;                       ///< the scenario's vehicle, for the ground-truth verdict

  /// The plan succeeded on its planning field, but `samples` come closer to the ground truth's
  /// obstacles than robot_radius: the ground truth refutes the success.
  bool refuted() const { return result.success && !(metrics.min_clearance_m >= robot_radius); }
};

/// Writes `directory`/result.json (every PlanResult figure plus the ground-truth metrics and
/// "ground_truth_safe": whether `samples` keep robot_radius on the ground truth; null for
/// non-finite numbers; "start_mode": "state" when the stages fixed the start velocity and
/// acceleration to PlanResult::start_state's, "free" for the paper's free start;
/// "start_velocity" / "start_acceleration": those of `samples` at t = 0, the trajectory's own, and
/// "start_state_velocity" the state planned from, null for a free start) and `directory`/trajectory.csv (t, position, velocity, acceleration per
/// sample). Creates the directory. Throws c3to::Error naming the file that cannot be written.
void write_plan_outputs(const PlanOutputs& outputs, const std::string& directory);

}  // namespace c3to
