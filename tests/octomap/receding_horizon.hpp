#pragma once
// A receding-horizon flight along a global path on a static field: plan a local trajectory from
// the vehicle's position, fly part of it, plan again, until the path's last waypoint is reached.

#include <c3to/planner.hpp>

#include <string>
#include <vector>

namespace c3to::test {

struct FlightOptions {
  /// The vehicle flies each plan to this tau, then replans (the whole plan when its goal is the
  /// path's last waypoint).
  double advance_tau = 0.5;
  int samples_per_plan = 101;    ///< trajectory samples per plan (the flown part is kept)
  double arrival_tolerance = 0.1;  ///< metres from the last waypoint that count as arrived
  int max_plans = 200;
};

struct Flight {
  bool arrived = false;
  int plans = 0;
  int failures = 0;
  std::string stop_reason;          ///< why the flight ended before arriving (empty when it arrived)
  std::vector<double> loop_time_ms; ///< Planner's loop time of every plan
  std::vector<Vec3> flown;          ///< positions along the flown path (world frame)
  Vec3 end = Vec3::Zero();
};

/// Flies from `start` along `path` on `field`. A failed plan is safe (the planner's fallback holds
/// position) and is counted; on a static field replanning from the same place gives the same
/// answer, so the flight stops there and says why instead of looping.
inline Flight fly_receding_horizon(Planner& planner, const Vec3& start, const GlobalPath& path, const DistanceField& field,
                                   const FlightOptions& options = {}) {
  Flight flight;
  Vec3 position = start;
  flight.flown.push_back(position);
  const Vec3 last = path.waypoints.back();
  while ((position - last).norm() > options.arrival_tolerance) {
    if (flight.plans == options.max_plans) {
      flight.stop_reason = "no arrival after " + std::to_string(options.max_plans) + " plans";
      break;
    }
    const PlanResult result = planner.plan(position, path, field);
    ++flight.plans;
    flight.loop_time_ms.push_back(result.loop_time_ms);
    if (!result.success) {
      ++flight.failures;
      flight.stop_reason = "plan " + std::to_string(flight.plans) + " failed (held position):\n" + result.report();
      break;
    }
    const bool final_leg = result.goal.found && (result.goal.goal - last).norm() < 1e-9;
    const double until = final_leg ? 1.0 : options.advance_tau;
    const std::vector<TrajectorySample> samples = planner.sample(result, options.samples_per_plan);
    for (const TrajectorySample& s : samples) {
      if (s.tau <= 0.0 || s.tau > until + 1e-12) continue;
      flight.flown.push_back(s.position);
    }
    const Vec3 next = flight.flown.back();
    if ((next - position).norm() < 1e-3) {
      flight.stop_reason = "plan " + std::to_string(flight.plans) + " did not move the vehicle (status " +
                           to_string(result.status) + ")";
      break;
    }
    position = next;
  }
  flight.end = position;
  flight.arrived = flight.stop_reason.empty();
  return flight;
}

}  // namespace c3to::test
