#include "planner/time_scale.hpp"

#include <algorithm>
#include <cmath>

namespace c3to::planner {

DynamicPeaks dynamic_peaks(const Trajectory& trajectory, const Eigen::VectorXd& parameters,
                           const std::vector<double>& taus, double T, double v_max, double a_max) {
  std::vector<double> speeds(taus.size()), accelerations(taus.size());
  for (std::size_t k = 0; k < taus.size(); ++k) {
    speeds[k] = trajectory.derivative(parameters, taus[k], 1).norm();
    accelerations[k] = trajectory.derivative(parameters, taus[k], 2).norm();
  }
  const auto norm_of = [&](int order) {
    return [&trajectory, &parameters, order](double tau) { return trajectory.derivative(parameters, tau, order).norm(); };
  };
  DynamicPeaks peaks;
  peaks.speed = refined_peak(taus, speeds, kRefineNearLimit * v_max * T, norm_of(1)) / T;
  peaks.acceleration = refined_peak(taus, accelerations, kRefineNearLimit * a_max * T * T, norm_of(2)) / (T * T);
  return peaks;
}

SpeedProfile speed_profile(const Trajectory& trajectory, const Eigen::VectorXd& parameters, double arc_length, double T,
                           double horizon_s, const TimeScaleLimits& limits, int samples) {
  const double tau_end = std::min(1.0, horizon_s / T);
  std::vector<double> taus(static_cast<std::size_t>(samples));
  for (std::size_t k = 0; k < taus.size(); ++k) taus[k] = tau_end * static_cast<double>(k) / (samples - 1);
  const DynamicPeaks peaks = dynamic_peaks(trajectory, parameters, taus, T, limits.v_max, limits.a_max);
  return SpeedProfile{arc_length / T, peaks.speed, peaks.acceleration};
}

double stretch_factor(const SpeedProfile& profile, const TimeScaleLimits& limits) {
  double f = std::max(1.0, profile.mean_speed / (1.1 * limits.nominal_speed));
  if (std::isfinite(limits.v_max)) f = std::max(f, profile.max_speed / limits.v_max);
  if (std::isfinite(limits.a_max)) f = std::max(f, std::sqrt(profile.max_acceleration / limits.a_max));
  return f;
}

double initial_time_scale(double chord_length, const TimeScaleLimits& limits) {
  return std::max(chord_length, 1e-6) / std::min(limits.nominal_speed, limits.v_max);
}

bool search_time_scale(double T0, const std::function<bool(double T, int n, double& stretch)>& solve) {
  double T = T0;
  for (int n = 1; n <= kMaxTimeScaleSolves; ++n) {
    double stretch = 1.0;
    if (!solve(T, n, stretch)) return false;
    if (stretch <= 1.0) break;
    T *= 1.02 * stretch;
  }
  return true;
}

}  // namespace c3to::planner
