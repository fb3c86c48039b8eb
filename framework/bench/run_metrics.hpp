#pragma once
// Ground-truth quality of one trajectory, shared by the bench modes.

#include "c3to/bench.hpp"
#include "c3to/distance_field.hpp"
#include "c3to/planner.hpp"

namespace c3to::bench {

struct TrajectoryQuality {
  TrajectoryMetrics metrics;
  /// Entries within the robot radius of the ground truth's solids along the samples (a flight's
  /// collision rule: clearance below the scenario's robot_radius).
  int collisions = 0;
  int dynamic_violations = 0;      ///< samples above the bench's velocity or acceleration limit
  double field_error_mean_m = 0.0; ///< mean |field - truth| over the observed samples
  double field_error_max_m = 0.0;
  int field_unobserved = 0;        ///< samples the field reports as unknown or outside
};

/// Measures `samples` (world frame) against the exact `truth` (Scenario::truth()) for a vehicle of
/// `robot_radius`, and `field` against it along them.
TrajectoryQuality measure_trajectory(const std::vector<TrajectorySample>& samples, const Vec3& goal,
                                     const GroundTruth& truth, double robot_radius, const DistanceField& field,
                                     const BenchSpec& spec);

/// Writes the quality into record.metrics under the names of bench_metric_names().
void store(const TrajectoryQuality& quality, RunRecord& record);

/// Median, 95th percentile (nearest rank), mean, min and max of `values` into record.metrics
/// as <prefix>_median_ms ...; NaN for an empty list.
void store_timing(const std::vector<double>& values, const std::string& prefix, RunRecord& record);

}  // namespace c3to::bench
