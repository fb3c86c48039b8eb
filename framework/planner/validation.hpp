#pragma once
// Validation of one optimised trajectory: samples every validation_spacing metres of arc on the
// planning field (the validation field where it observed), the clearance rule (robot_radius, or
// the escape rule for an escape), unknown samples, the speed and acceleration for the plan's time
// scale and the distance from the end to the goal. The figures go to the PlanResult whatever
// the verdict (verdict.hpp).

#include "planner/arc_length.hpp"

#include "c3to/planner.hpp"

#include <limits>
#include <vector>

namespace c3to::planner {

struct ValidationRules {
  double spacing = 0.05;           ///< PlannerOptions::validation_spacing
  double robot_radius = 0.0;
  double escape_tolerance = 0.0;   ///< PlannerOptions::escape_tolerance
  double limits_horizon_s = 0.0;   ///< PlannerOptions::limits_horizon_s: speeds are taken up to it
  /// The plan's dynamic limits (VerdictRules): speeds and accelerations near them are refined
  /// between the samples.
  double v_max = std::numeric_limits<double>::infinity();
  double a_max = std::numeric_limits<double>::infinity();
};

/// Whether the samples' `distance` (at `taus`) keep robot_radius: every sample, or for an escape
/// (`escape`, from a start `start_clearance` from obstacles) the samples from the first that
/// reaches it on (those before may be closer, but not closer than start_clearance -
/// escape_tolerance). `first_short_tau`: the tau of the first sample that breaks it (left alone
/// when none does). No samples never keep it.
bool clearance_met(const Eigen::VectorXd& distance, const std::vector<double>& taus, const ValidationRules& rules,
                   bool escape, double start_clearance, double& first_short_tau);

class Validator {
 public:
  explicit Validator(const ValidationRules& rules) : rules_(rules) {}

  /// Validates `x` of `trajectory` (its start constraint set) for the plan r: r.start, r.escape,
  /// r.start_clearance and r.duration_s are read; r.validation, max_speed, max_acceleration,
  /// min_clearance_planned / _tau, goal_error_m (from `goal`, local frame) and validation_ms
  /// written.
  void validate(const Trajectory& trajectory, const Eigen::VectorXd& x, const Vec3& goal, const DistanceField& field,
                const DistanceField* validation_field, PlanResult& r);

  /// The arc-length table of the last validated trajectory.
  const ArcLengthTable& arc() const { return arc_; }

 private:
  /// taus_ and world points_ along x no more than rules_.spacing apart (`largest_gap`: the
  /// largest distance between neighbours).
  void place_samples(const Trajectory& trajectory, const Eigen::VectorXd& x, const Vec3& start, double& largest_gap);
  /// The validation field's verdict where it observed replaces the planning field's in samples_.
  void judge(const DistanceField& validation_field, Validation& v);
  /// r.max_speed and r.max_acceleration up to the limits horizon, between the samples too.
  void dynamics(const Trajectory& trajectory, const Eigen::VectorXd& x, PlanResult& r) const;

  ValidationRules rules_;
  ArcLengthTable arc_;
  std::vector<double> taus_;
  Points points_;
  FieldSamples samples_;
  FieldSamples judged_;  // the validation field's reading of the samples
};

}  // namespace c3to::planner
