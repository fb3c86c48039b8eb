#include "planner/time_scale.hpp"

#include <algorithm>
#include <cmath>

namespace c3to::planner {

namespace {

// Golden-section search for the largest of norm over [a, b], where the samples say it peaks once.
template <typename Norm>
double refine_peak(const Norm& norm, double a, double b) {
  constexpr double kInverseGolden = 0.6180339887498949;
  constexpr int kIterations = 24;  // shrinks [a, b] to 1e-5 of its width
  double c = b - kInverseGolden * (b - a), d = a + kInverseGolden * (b - a);
  double fc = norm(c), fd = norm(d);
  for (int i = 0; i < kIterations; ++i) {
    if (fc > fd) {
      b = d, d = c, fd = fc;
      c = b - kInverseGolden * (b - a), fc = norm(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + kInverseGolden * (b - a), fd = norm(d);
    }
  }
  return std::max(fc, fd);
}

}  // namespace

double peak_derivative_norm(const Trajectory& trajectory, const Eigen::VectorXd& parameters, int order,
                            const std::vector<double>& taus) {
  const auto norm = [&](double tau) { return trajectory.derivative(parameters, tau, order).norm(); };
  std::vector<double> values(taus.size());
  for (std::size_t k = 0; k < taus.size(); ++k) values[k] = norm(taus[k]);
  const double sampled = values.empty() ? 0.0 : *std::max_element(values.begin(), values.end());
  double peak = sampled;
  for (std::size_t k = 0; k < taus.size(); ++k) {
    const std::size_t before = k == 0 ? k : k - 1, after = k + 1 == taus.size() ? k : k + 1;
    if (values[k] < 0.9 * sampled || values[k] < values[before] || values[k] < values[after]) continue;
    if (before == after) continue;
    peak = std::max(peak, refine_peak(norm, taus[before], taus[after]));
  }
  return peak;
}

SpeedProfile speed_profile(const Trajectory& trajectory, const Eigen::VectorXd& parameters, double arc_length, double T,
                           double horizon_s, int samples) {
  SpeedProfile p;
  p.mean_speed = arc_length / T;
  const double tau_end = std::min(1.0, horizon_s / T);
  std::vector<double> taus(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k) taus[static_cast<std::size_t>(k)] = tau_end * static_cast<double>(k) / (samples - 1);
  p.max_speed = peak_derivative_norm(trajectory, parameters, 1, taus) / T;
  p.max_acceleration = peak_derivative_norm(trajectory, parameters, 2, taus) / (T * T);
  return p;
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
