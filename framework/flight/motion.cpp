#include "c3to/flight_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace c3to::flight {

VehicleState PlannedMotion::at(double t) const {
  const TrajectorySample s = result_.sample_at(std::min(t, result_.duration_s));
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

BrakingMotion::BrakingMotion(const VehicleState& state, std::vector<Vec3> path, double deceleration, double jerk)
    : path_(std::move(path)) {
  const double v0 = state.velocity.norm();
  const bool smooth = std::isfinite(jerk);
  if (v0 > 1e-9) {
    direction_ = state.velocity / v0;
  } else if (smooth && state.acceleration.norm() > 1e-9) {
    direction_ = state.acceleration.normalized();
  }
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

  // The speed profile along the path: phases of constant jerk that end at rest.
  const double d = deceleration;
  const double a0 = smooth ? std::max(state.acceleration.dot(direction_), -d) : -d;
  if (v0 <= 1e-9 && a0 <= 0.0) return;  // at rest: hold
  if (!smooth) {
    add_phase_from({0.0, 0.0, 0.0, v0, a0}, v0 / d);
    return;
  }
  // With the peak deceleration p: a0 -> -p at -jerk, hold, -p -> 0 at +jerk loses
  // (2 p^2 - a0^2) / (2 jerk) of speed before the hold, so p^2 = jerk v0 + a0^2 / 2 when no hold fits.
  const double peak = std::sqrt(jerk * v0 + 0.5 * a0 * a0);
  if (peak < -a0) {
    // Already decelerating harder than this stop needs: ease off to rest at once.
    add_phase_from({0.0, a0 * a0 / (2.0 * v0), 0.0, v0, a0}, -2.0 * v0 / a0);
    return;
  }
  const double p = std::min(d, peak);
  Phase next{0.0, -jerk, 0.0, v0, a0};
  next = add_phase_from(next, (a0 + p) / jerk);
  next.jerk = 0.0;
  next = add_phase_from(next, std::max(0.0, (next.v - p * p / (2.0 * jerk)) / p));
  next.jerk = jerk;
  add_phase_from(next, p / jerk);
}

BrakingMotion::Phase BrakingMotion::add_phase_from(const Phase& phase, double duration) {
  const double T = duration;
  if (T > 0.0) phases_.push_back(phase);
  stop_time_ = phase.begin + std::max(T, 0.0);
  Phase end = phase;
  end.begin = stop_time_;
  if (T > 0.0) {
    end.s = phase.s + phase.v * T + 0.5 * phase.a * T * T + phase.jerk * T * T * T / 6.0;
    end.v = phase.v + phase.a * T + 0.5 * phase.jerk * T * T;
    end.a = phase.a + phase.jerk * T;
  }
  return end;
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
  VehicleState state;
  Vec3 tangent;
  if (phases_.empty()) {
    along(0.0, state.position, tangent);
    return state;
  }
  const double tc = std::clamp(t, 0.0, stop_time_);
  const auto next = std::upper_bound(phases_.begin(), phases_.end(), tc,
                                     [](double time, const Phase& phase) { return time < phase.begin; });
  const Phase& p = *(next == phases_.begin() ? next : next - 1);
  const double tau = tc - p.begin;
  const double s = p.s + p.v * tau + 0.5 * p.a * tau * tau + p.jerk * tau * tau * tau / 6.0;
  along(s, state.position, tangent);
  if (t < stop_time_) {
    state.velocity = std::max(0.0, p.v + p.a * tau + 0.5 * p.jerk * tau * tau) * tangent;
    state.acceleration = (p.a + p.jerk * tau) * tangent;
  }
  return state;
}

}  // namespace c3to::flight
