#include "c3to/trajectory_metrics.hpp"

#include "c3to/error.hpp"

#include <algorithm>
#include <limits>

namespace c3to {

Points sample_positions(const std::vector<TrajectorySample>& samples) {
  Points points(3, static_cast<Eigen::Index>(samples.size()));
  for (std::size_t k = 0; k < samples.size(); ++k) points.col(static_cast<Eigen::Index>(k)) = samples[k].position;
  return points;
}

TrajectoryMetrics measure(const std::vector<TrajectorySample>& samples, const Vec3& goal, const GroundTruth& truth) {
  if (samples.size() < 2) throw Error("measure: needs at least two trajectory samples");
  Eigen::VectorXd clearance;
  truth.distance(sample_positions(samples), clearance);
  TrajectoryMetrics m;
  m.min_clearance_m = std::numeric_limits<double>::infinity();
  double clearance_sum = 0.0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const TrajectorySample& s = samples[k];
    const double d = clearance[static_cast<Eigen::Index>(k)];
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
