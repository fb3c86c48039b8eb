#pragma once
// What a closed loop records of its vehicle, sample by sample, and the figures of a FlightResult
// it makes of them. c3to::fly and `c3to replay` record through it, so that a flight and a
// replayed recording report their clearance, speed and timings alike.

#include "c3to/flight.hpp"
#include "c3to/ground_truth.hpp"

#include <chrono>
#include <vector>

namespace c3to::flight {

/// The vehicle's sample at `t`: its clearance on `truth` (without one: the distance `field`
/// reads, 0 without either) and its status in `field` (kUnknown without one).
FlightSample observe(double t, const VehicleState& state, const GroundTruth* truth, const DistanceField* field);

class FlightRecord {
 public:
  /// Records into `result` (which must outlive this), whose v_max and a_max are the limits the
  /// samples are checked against; min_clearance_m starts at +infinity.
  explicit FlightRecord(FlightResult& result);

  /// Appends `sample` to result.samples and counts it: its ground-truth clearance (minimum and
  /// mean), its planning-field status (the unknown share), its speed and acceleration (maxima and
  /// samples above v_max or a_max, with a relative tolerance of 1e-6), and result.time_s.
  void add(const FlightSample& sample);
  /// Appends `plan` to result.plan_log and counts it (plans, failures, the recovery rules'
  /// figures, the largest jumps, loop time and snapshot age). A plan with a trajectory (its own,
  /// or the fallback of a failed one with a time scale) is sampled 41 times (PlanResult::sample)
  /// and measured: its smallest clearance on `truth` (without one: on `field`, the planning
  /// field), and with both, the planning field's largest error and overestimate against the
  /// truth there.
  void add_plan(FlightPlan plan, const GroundTruth* truth, const DistanceField* field);

  FlightResult& result() { return result_; }

  /// Wall times and ages, one value per event, summarised by finish().
  std::vector<double> loop_ms;          ///< per plan: Planner::plan (FlightResult::loop_time_ms)
  std::vector<double> map_update_ms;    ///< per scan: MapUpdater::integrate
  std::vector<double> training_ms;      ///< per scan: wait_until_current
  std::vector<double> snapshot_age_s;   ///< per plan
  std::vector<double> region_update_ms; ///< per region of interest update

  /// Writes the mean clearance, the unknown share, the series' statistics and the wall time since
  /// `wall_begin` into the result. Needs at least one sample.
  void finish(std::chrono::steady_clock::time_point wall_begin);

 private:
  FlightResult& result_;
  double clearance_sum_ = 0.0;
  int unknown_samples_ = 0;
};

}  // namespace c3to::flight
