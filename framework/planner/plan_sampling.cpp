// PlanResult samples itself: on the parameterisation copies the planner made for it, which nobody
// changes, so that sampling needs no planner and may run on any thread.

#include "c3to/planner.hpp"

#include "c3to/error.hpp"

#include <algorithm>

namespace c3to {

namespace {

/// The sample at tau of a trajectory with time scale T (s), world frame.
TrajectorySample sample_of(const Trajectory& trajectory, const Eigen::VectorXd& parameters, const Vec3& start,
                           double T, double tau) {
  TrajectorySample s;
  s.tau = tau;
  s.t = tau * T;
  const TrajectoryPoint p = trajectory.point(parameters, tau);
  s.position = start + p.position;
  s.velocity = p.velocity / T;
  s.acceleration = p.acceleration / (T * T);
  s.jerk = p.jerk / (T * T * T);
  return s;
}

/// A result's time scale; 1 s for one without (a result before any plan).
double time_scale(const PlanResult& result) { return result.duration_s > 0.0 ? result.duration_s : 1.0; }

const Trajectory& checked(const std::shared_ptr<const Trajectory>& trajectory) {
  if (!trajectory) throw Error("plan result: no trajectory to sample (the result was not made by Planner::plan)");
  return *trajectory;
}

/// The parameterisation `parameters` of `result` belong to: its own, else its attempted one.
const Trajectory& trajectory_for(const PlanResult& result, const Eigen::VectorXd& parameters) {
  const Trajectory& own = checked(result.trajectory);
  if (parameters.size() == own.num_parameters()) return own;
  const Trajectory& attempted = checked(result.attempted_trajectory);
  if (parameters.size() == attempted.num_parameters()) return attempted;
  throw Error("plan result: " + std::to_string(parameters.size()) + " parameters to sample, the trajectory has " +
              std::to_string(attempted.num_parameters()));
}

}  // namespace

std::vector<TrajectorySample> PlanResult::sample(int count) const { return sample(parameters, count); }

std::vector<TrajectorySample> PlanResult::sample(const Eigen::VectorXd& of, int count) const {
  if (count < 2) throw Error("plan result: sample count must be >= 2");
  const Trajectory& shape = trajectory_for(*this, of);
  const double T = time_scale(*this);
  std::vector<TrajectorySample> samples(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    samples[static_cast<std::size_t>(k)] = sample_of(shape, of, start, T, static_cast<double>(k) / (count - 1));
  }
  return samples;
}

TrajectorySample PlanResult::sample_at(double t) const {
  const double T = time_scale(*this);
  const double tc = std::clamp(t, 0.0, T);
  TrajectorySample s = sample_of(checked(trajectory), parameters, start, T, tc / T);
  s.t = tc;  // exactly the clamped time, not tau * T rounded
  return s;
}

std::vector<std::vector<double>> PlanResult::coefficients_of(const Eigen::VectorXd& of) const {
  return trajectory_for(*this, of).coefficients(of);
}

}  // namespace c3to
