#pragma once
// The plan's one time scale T (t = tau * T): how much longer T must be for a trajectory to fly
// within the nominal speed and the dynamic limits. The planner starts from T = chord / nominal
// speed and stretches T by this factor until the trajectory passes (search_time_scale).

#include "c3to/trajectory.hpp"

#include <functional>
#include <vector>

namespace c3to::planner {

struct SpeedProfile {
  double mean_speed = 0.0;        ///< arc length / T, m/s
  double max_speed = 0.0;         ///< over the profile's samples, m/s
  double max_acceleration = 0.0;  ///< m/s^2
};

struct TimeScaleLimits {
  double nominal_speed = 1.0;  ///< the mean speed may exceed it by 10 %
  double v_max = 0.0;          ///< infinite: no limit
  double a_max = 0.0;
};

/// The largest |d^order p / dtau^order| of `parameters` over the ascending `taus`, each local
/// maximum of the samples within 10 % of the largest refined by a golden-section search between
/// its neighbouring samples: the vehicle flies the peak between two samples, and a limit met
/// only at the samples is broken there.
double peak_derivative_norm(const Trajectory& trajectory, const Eigen::VectorXd& parameters, int order,
                            const std::vector<double>& taus);

/// Speed and acceleration of `parameters` on time scale T, the peaks between `samples` evenly
/// spaced taus over [0, min(1, horizon_s / T)] (both ends included): the part of the plan flown
/// before the next one; `arc_length` in metres gives the mean speed of the whole plan.
SpeedProfile speed_profile(const Trajectory& trajectory, const Eigen::VectorXd& parameters, double arc_length, double T,
                           double horizon_s, int samples = 65);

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
