#pragma once
// What a vehicle follows between plans: a planned trajectory (perfect tracking of the planner's
// curve in time) or a braking manoeuvre. Times are seconds since the motion began. The flight
// (c3to::fly) and the ROS planner node use the same motions, so that a failed plan brakes the
// same way in simulation and on a robot.

#include "c3to/planner.hpp"

#include <limits>
#include <memory>
#include <vector>

namespace c3to::flight {

class Motion {
 public:
  virtual ~Motion() = default;
  /// The vehicle's state `t` seconds after the motion began (t >= 0).
  virtual VehicleState at(double t) const = 0;
  /// Seconds the motion is defined for (+infinity for a braking manoeuvre, which ends at rest).
  virtual double duration() const = 0;
  virtual bool braking() const = 0;
};

/// A successful plan: p(t) = start + p_local(t / T) (the result samples itself).
class PlannedMotion final : public Motion {
 public:
  explicit PlannedMotion(PlanResult result) : result_(std::move(result)) {}
  VehicleState at(double t) const override;
  double duration() const override { return result_.duration_s; }
  bool braking() const override { return false; }
  const PlanResult& result() const { return result_; }
  /// Positions from t to the end, `spacing` metres apart at most (the braking path).
  std::vector<Vec3> remaining_path(double t, double spacing) const;

 private:
  PlanResult result_;
};

/// Decelerates from the state's speed to rest, along `path` (a polyline that starts at the
/// state's position, e.g. the rest of the last safe trajectory) and beyond its end along its
/// last direction; with no path, straight along the velocity (at rest: along the acceleration).
/// The acceleration along the path starts from the state's (its part along the velocity, at
/// least -deceleration), changes at most at `jerk` (m/s^3) to -deceleration, holds it, and
/// returns to 0 as the vehicle comes to rest, so that it has no step when braking begins or
/// ends (a stop too short for the full deceleration peaks lower; an infinite jerk steps to
/// -deceleration at once). A vehicle at rest with no acceleration holds its position.
class BrakingMotion final : public Motion {
 public:
  BrakingMotion(const VehicleState& state, std::vector<Vec3> path, double deceleration,
                double jerk = std::numeric_limits<double>::infinity());
  VehicleState at(double t) const override;
  double duration() const override;
  bool braking() const override { return true; }
  double stop_time() const { return stop_time_; }

 private:
  /// One phase of constant jerk along the path, from its start time on.
  struct Phase {
    double begin, jerk, s, v, a;  // start time, jerk, arc length, speed and acceleration at begin
  };
  /// Appends `phase` lasting `duration` (nothing when <= 0), sets stop_time_ to its end and
  /// returns the state there (as a phase beginning at that time, with the same jerk).
  Phase add_phase_from(const Phase& phase, double duration);
  /// Position and unit tangent at arc length s along the path (extended straight beyond it).
  void along(double s, Vec3& position, Vec3& tangent) const;

  std::vector<Vec3> path_;
  std::vector<double> arc_;  // cumulative arc length of path_
  Vec3 direction_ = Vec3::UnitX();
  std::vector<Phase> phases_;  // the last one ends at stop_time_ at rest
  double stop_time_ = 0.0;
};

}  // namespace c3to::flight
