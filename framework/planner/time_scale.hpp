#pragma once
// The plan's one time scale T (t = tau * T): how much longer T must be for a trajectory to fly
// within the nominal speed and the dynamic limits. The planner starts from T = chord / nominal
// speed and stretches T by this factor until the trajectory passes (Planner::Impl::fit).

#include "c3to/trajectory.hpp"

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

/// Speed and acceleration of `parameters` on time scale T at `samples` evenly spaced taus over
/// [0, min(1, horizon_s / T)] (both ends included): the part of the plan flown before the next
/// one; `arc_length` in metres gives the mean speed of the whole plan.
SpeedProfile speed_profile(const Trajectory& trajectory, const Eigen::VectorXd& parameters, double arc_length, double T,
                           double horizon_s, int samples = 65);

/// The factor f >= 1 by which T must grow for the profile to keep within the limits: speeds
/// scale with 1 / T and accelerations with 1 / T^2 for a fixed shape, so
/// f = max(1, mean / (1.1 nominal), max_speed / v_max, sqrt(max_acceleration / a_max)).
/// 1 means the profile passes.
double stretch_factor(const SpeedProfile& profile, const TimeScaleLimits& limits);

}  // namespace c3to::planner
