#pragma once
// The warm start of a plan from the vehicle's state: the first stage starts from the curve that
// best fits the unflown part of the previous plan, followed by the straight line from its end to
// the new local goal, instead of from the straight line start -> goal.

#include "c3to/planner.hpp"

#include <vector>

namespace c3to::planner {

/// `count` (>= 2) world positions of `previous` from `elapsed_s` to its end. Sets `trajectory`'s
/// start to previous.trajectory_start (the caller sets its own afterwards).
std::vector<Vec3> remaining_positions(Trajectory& trajectory, const PlanResult& previous, double elapsed_s, int count);

/// Least-squares parameters (for the trajectory's current start constraint) whose curve passes
/// `route` (local frame, starting near the origin) spread over tau by arc length and ends at
/// `goal`. Exact for parameterisations linear in their parameters (one Gauss-Newton step from
/// zero). Returns false, leaving `x` alone, when the fit is not finite.
bool fit_route(const Trajectory& trajectory, const std::vector<Vec3>& route, const Vec3& goal, Eigen::VectorXd& x);

}  // namespace c3to::planner
