#include "c3to/flight_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace c3to::flight {

VehicleState PlannedMotion::at(double t) const {
  const TrajectorySample s = planner_.sample_at(result_, std::min(t, result_.duration_s));
  return {s.position, s.velocity, s.acceleration};
}

std::vector<Vec3> PlannedMotion::remaining_path(double t, double spacing) const {
  const double T = result_.duration_s;
  std::vector<Vec3> path{at(t).position};
  if (!(T > t)) return path;
  // Sample densely enough for `spacing` at the plan's own speeds.
  const int count = std::clamp(static_cast<int>(std::ceil((T - t) * 4.0 / spacing)), 2, 2000);
  for (int k = 1; k <= count; ++k) path.push_back(at(t + (T - t) * k / count).position);
  return path;
}

BrakingMotion::BrakingMotion(const VehicleState& state, std::vector<Vec3> path, double deceleration)
    : path_(std::move(path)), deceleration_(deceleration) {
  speed_ = state.velocity.norm();
  if (speed_ > 1e-9) direction_ = state.velocity / speed_;
  if (path_.empty() || (path_.front() - state.position).norm() > 1e-6) path_.insert(path_.begin(), state.position);
  // Drop repeated points so that every tangent is defined.
  std::vector<Vec3> unique{path_.front()};
  for (const Vec3& p : path_) {
    if ((p - unique.back()).norm() > 1e-9) unique.push_back(p);
  }
  path_ = std::move(unique);
  if (path_.size() == 1) path_.push_back(state.position + direction_);  // straight along the velocity
  arc_.assign(path_.size(), 0.0);
  for (std::size_t i = 1; i < path_.size(); ++i) arc_[i] = arc_[i - 1] + (path_[i] - path_[i - 1]).norm();
  stop_time_ = speed_ / deceleration_;
}

double BrakingMotion::duration() const { return std::numeric_limits<double>::infinity(); }

void BrakingMotion::along(double s, Vec3& position, Vec3& tangent) const {
  const std::size_t n = path_.size();
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - arc_.begin()));
  if (i >= n) i = n - 1;
  tangent = (path_[i] - path_[i - 1]).normalized();
  position = path_[i - 1] + tangent * (s - arc_[i - 1]);
}

VehicleState BrakingMotion::at(double t) const {
  const double tc = std::clamp(t, 0.0, stop_time_);
  const double s = speed_ * tc - 0.5 * deceleration_ * tc * tc;
  VehicleState state;
  Vec3 tangent;
  along(s, state.position, tangent);
  if (t < stop_time_) {
    state.velocity = (speed_ - deceleration_ * t) * tangent;
    state.acceleration = -deceleration_ * tangent;
  }
  return state;
}

}  // namespace c3to::flight
