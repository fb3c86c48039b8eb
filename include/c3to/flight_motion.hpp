#pragma once
// What a vehicle follows between plans: a planned trajectory (perfect tracking of the planner's
// curve in time) or a braking manoeuvre. Times are seconds since the motion began. The flight
// (c3to::fly) and the ROS planner node use the same motions, so that a failed plan brakes the
// same way in simulation and on a robot.

#include "c3to/planner.hpp"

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

/// A successful plan: p(t) = start + p_local(t / T).
class PlannedMotion final : public Motion {
 public:
  PlannedMotion(const Planner& planner, PlanResult result) : planner_(planner), result_(std::move(result)) {}
  VehicleState at(double t) const override;
  double duration() const override { return result_.duration_s; }
  bool braking() const override { return false; }
  const PlanResult& result() const { return result_; }
  /// Positions from t to the end, `spacing` metres apart at most (the braking path).
  std::vector<Vec3> remaining_path(double t, double spacing) const;

 private:
  const Planner& planner_;
  PlanResult result_;
};

/// Decelerates at `deceleration` from the state's speed to rest, along `path` (a polyline that
/// starts at the state's position, e.g. the rest of the last safe trajectory) and beyond its
/// end along its last direction; with no path, straight along the velocity. A vehicle at rest
/// holds its position.
class BrakingMotion final : public Motion {
 public:
  BrakingMotion(const VehicleState& state, std::vector<Vec3> path, double deceleration);
  VehicleState at(double t) const override;
  double duration() const override;
  bool braking() const override { return true; }
  double stop_time() const { return stop_time_; }

 private:
  /// Position and unit tangent at arc length s along the path (extended straight beyond it).
  void along(double s, Vec3& position, Vec3& tangent) const;

  std::vector<Vec3> path_;
  std::vector<double> arc_;  // cumulative arc length of path_
  Vec3 direction_ = Vec3::UnitX();
  double speed_ = 0.0, deceleration_ = 1.0, stop_time_ = 0.0;
};

}  // namespace c3to::flight
