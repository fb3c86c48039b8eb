#include "bench/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace c3to {

const std::vector<std::string>& bench_metric_names() {
  static const std::vector<std::string> names = {
      "plans",          "loop_median_ms",        "loop_p95_ms",        "loop_max_ms",
      "loop_mean_ms",   "loop_min_ms",           "cpu_median_ms",      "gt_min_clearance_m",
      "gt_mean_clearance_m", "path_length_m",    "goal_error_m",       "jerk_integral",
      "max_velocity",   "max_acceleration",      "dynamic_violations", "collisions",
      "field_error_mean_m", "field_error_max_m", "field_unobserved_samples", "planned_min_clearance_m",
      "main_iterations", "field_points",         "map_update_ms",      "field_setup_ms",
      "field_memory_bytes", "flight_time_s",      "plans_failed",       "brakes",
      "survey_scans",   "accuracy_grid_points",  "accuracy_in_range_points",
      "accuracy_points", "accuracy_mae_m",       "accuracy_rmse_m",    "accuracy_bias_m",
      "accuracy_p95_m", "accuracy_max_m",        "accuracy_strict_points", "accuracy_strict_mae_m",
      "accuracy_strict_rmse_m", "accuracy_strict_bias_m", "accuracy_strict_p95_m", "accuracy_strict_max_m",
      "accuracy_swept_points", "accuracy_swept_mae_m", "accuracy_swept_rmse_m", "accuracy_swept_bias_m",
      "accuracy_swept_p95_m", "accuracy_swept_max_m", "nearer_goal_plans", "stuck_global_replans",
      "teacher_vetoes", "teacher_passes", "field_overestimate_max_m"};
  return names;
}

namespace bench {

TrajectoryQuality measure_trajectory(const std::vector<TrajectorySample>& samples, const Vec3& goal,
                                     const GroundTruth& truth, double robot_radius, const DistanceField& field,
                                     const BenchSpec& spec) {
  TrajectoryQuality q;
  q.metrics = measure(samples, goal, truth);
  const Points points = sample_positions(samples);
  Eigen::VectorXd clearance;
  truth.distance(points, clearance);
  bool inside = false;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const TrajectorySample& s = samples[i];
    const bool now_inside = !(clearance[static_cast<Eigen::Index>(i)] >= robot_radius);
    if (now_inside && !inside) ++q.collisions;
    inside = now_inside;
    if (s.velocity.norm() > spec.max_velocity || s.acceleration.norm() > spec.max_acceleration) ++q.dynamic_violations;
  }
  FieldSamples values;
  field.evaluate(points, values, false);
  double sum = 0.0;
  int observed = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (values.status[i] != PointStatus::kObserved) {
      ++q.field_unobserved;
      continue;
    }
    const double error = std::abs(values.distance[static_cast<Eigen::Index>(i)] - clearance[static_cast<Eigen::Index>(i)]);
    sum += error;
    q.field_error_max_m = std::max(q.field_error_max_m, error);
    ++observed;
  }
  q.field_error_mean_m = observed ? sum / observed : std::numeric_limits<double>::quiet_NaN();
  if (!observed) q.field_error_max_m = std::numeric_limits<double>::quiet_NaN();
  return q;
}

void store(const TrajectoryQuality& q, RunRecord& r) {
  r.metrics["gt_min_clearance_m"] = q.metrics.min_clearance_m;
  r.metrics["gt_mean_clearance_m"] = q.metrics.mean_clearance_m;
  r.metrics["path_length_m"] = q.metrics.path_length_m;
  r.metrics["goal_error_m"] = q.metrics.goal_error_m;
  r.metrics["jerk_integral"] = q.metrics.jerk_integral;
  r.metrics["max_velocity"] = q.metrics.max_velocity;
  r.metrics["max_acceleration"] = q.metrics.max_acceleration;
  r.metrics["dynamic_violations"] = q.dynamic_violations;
  r.metrics["collisions"] = q.collisions;
  r.metrics["field_error_mean_m"] = q.field_error_mean_m;
  r.metrics["field_error_max_m"] = q.field_error_max_m;
  r.metrics["field_unobserved_samples"] = q.field_unobserved;
}

void store_timing(const std::vector<double>& values, const std::string& prefix, RunRecord& r) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (values.empty()) {
    for (const char* s : {"_median_ms", "_p95_ms", "_mean_ms", "_min_ms", "_max_ms"}) r.metrics[prefix + s] = nan;
    return;
  }
  std::vector<double> v = values;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  r.metrics[prefix + "_median_ms"] = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  // Nearest-rank percentile: the smallest value with at least 95 % of the values at or below it.
  r.metrics[prefix + "_p95_ms"] = v[static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(n))) - 1];
  double sum = 0.0;
  for (double x : v) sum += x;
  r.metrics[prefix + "_mean_ms"] = sum / static_cast<double>(n);
  r.metrics[prefix + "_min_ms"] = v.front();
  r.metrics[prefix + "_max_ms"] = v.back();
}

}  // namespace bench
}  // namespace c3to
