#pragma once
// The plan's one time scale T (t = tau * T): how much longer T must be for a trajectory to fly
// within the nominal speed and the dynamic limits. The planner starts from T = chord / nominal
// speed and stretches T by this factor until the trajectory passes (search_time_scale).

#include "c3to/trajectory.hpp"

#include <algorithm>
#include <functional>
#include <vector>

namespace c3to::planner {

struct SpeedProfile {
  double mean_speed = 0.0;        ///< arc length / T, m/s
  double max_speed = 0.0;         ///< over the profile, refined between samples near a limit, m/s
  double max_acceleration = 0.0;  ///< m/s^2
};

struct TimeScaleLimits {
  double nominal_speed = 1.0;  ///< the mean speed may exceed it by 10 %
  double v_max = 0.0;          ///< infinite: no limit
  double a_max = 0.0;
};

/// Golden-section search for the largest of norm(tau) over [a, b], where it peaks once.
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

/// The largest of `values` (a derivative's norm at the ascending `taus`), each local maximum of
/// the samples at or above `refine_from` refined by a golden-section search between its
/// neighbouring samples (`norm(tau)` evaluates the derivative there): the vehicle flies the peak
/// between two samples, and a limit met only at the samples is broken there. Only peaks near a
/// limit need it (refine_from 90 % of the limit; infinite: none), since between two samples the
/// norm exceeds the samples' by far less.
template <typename Norm>
double refined_peak(const std::vector<double>& taus, const std::vector<double>& values, double refine_from,
                    const Norm& norm) {
  double peak = 0.0;
  for (double v : values) peak = std::max(peak, v);
  if (!(peak >= refine_from)) return peak;
  for (std::size_t k = 0; k < taus.size(); ++k) {
    const std::size_t before = k == 0 ? k : k - 1, after = k + 1 == taus.size() ? k : k + 1;
    if (before == after || values[k] < refine_from || values[k] < values[before] || values[k] < values[after]) continue;
    peak = std::max(peak, refine_peak(norm, taus[before], taus[after]));
  }
  return peak;
}

/// The sampled norm of the `order`-th derivative of `parameters` within this fraction of its
/// limit is refined between samples (refined_peak).
constexpr double kRefineNearLimit = 0.9;

struct DynamicPeaks {
  double speed = 0.0;         ///< m/s
  double acceleration = 0.0;  ///< m/s^2
};

/// The largest speed and acceleration of `parameters` on time scale T at the ascending `taus`,
/// those within kRefineNearLimit of v_max / a_max refined between the samples (refined_peak).
DynamicPeaks dynamic_peaks(const Trajectory& trajectory, const Eigen::VectorXd& parameters,
                           const std::vector<double>& taus, double T, double v_max, double a_max);

/// Speed and acceleration of `parameters` on time scale T at `samples` evenly spaced taus over
/// [0, min(1, horizon_s / T)] (both ends included), peaks near `limits` refined between the
/// samples (refined_peak): the part of the plan flown before the next one; `arc_length` in
/// metres gives the mean speed of the whole plan.
SpeedProfile speed_profile(const Trajectory& trajectory, const Eigen::VectorXd& parameters, double arc_length, double T,
                           double horizon_s, const TimeScaleLimits& limits, int samples = 65);

/// The factor f >= 1 by which T must grow for the profile to keep within the limits: speeds
/// scale with 1 / T and accelerations with 1 / T^2 for a fixed shape, so
/// f = max(1, mean / (1.1 nominal), max_speed / v_max, sqrt(max_acceleration / a_max)).
/// 1 means the profile passes.
double stretch_factor(const SpeedProfile& profile, const TimeScaleLimits& limits);

/// Solves per plan while its time scale is stretched.
constexpr int kMaxTimeScaleSolves = 4;

/// T of a plan's first solve: the waypoint chord (at least 1e-6 m) at the nominal speed, or at
/// v_max when that is lower.
double initial_time_scale(double chord_length, const TimeScaleLimits& limits);

/// The series of time scales of one plan: solve(T, n) for T = T0 (n = 1, the solve's number);
/// while the stretch factor the solve returns through `stretch` exceeds 1, T grows by
/// 1.02 * stretch (a little beyond: the samples between the profile's may be faster) and the
/// plan is solved again, at most kMaxTimeScaleSolves times. `solve` returns false to end the
/// series (a failed solve), and the search then returns false.
bool search_time_scale(double T0, const std::function<bool(double T, int n, double& stretch)>& solve);

}  // namespace c3to::planner
