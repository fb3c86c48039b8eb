#pragma once
// A trajectory as samples in time, and its quality measured against the exact ground truth.

#include "c3to/ground_truth.hpp"
#include "c3to/types.hpp"

#include <vector>

namespace c3to {

/// One sample of a trajectory in time units (t in seconds, derivatives per second).
struct TrajectorySample {
  double tau = 0.0;
  double t = 0.0;
  Vec3 position = Vec3::Zero();  ///< world frame
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
  Vec3 jerk = Vec3::Zero();
};

/// Quality of a trajectory measured against the exact ground truth.
struct TrajectoryMetrics {
  double min_clearance_m = 0.0;  ///< least ground-truth distance over the samples
  double mean_clearance_m = 0.0;
  double path_length_m = 0.0;    ///< polyline through the samples
  double goal_error_m = 0.0;     ///< |last sample - goal|
  double max_velocity = 0.0;     ///< m/s
  double max_acceleration = 0.0; ///< m/s^2
  double jerk_integral = 0.0;    ///< integral of |jerk|^2 dt, m^2/s^5 (trapezoid over the samples)
};

/// Metrics of `samples` (at least two, as from PlanResult::sample; else c3to::Error) against
/// `truth`, e.g. Scenario::truth(): primitives, mesh or OctoMap alike.
TrajectoryMetrics measure(const std::vector<TrajectorySample>& samples, const Vec3& goal, const GroundTruth& truth);

/// The sample positions as the columns of a matrix, for batched distance queries.
Points sample_positions(const std::vector<TrajectorySample>& samples);

}  // namespace c3to
