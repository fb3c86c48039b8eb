#include "planner/validation.hpp"

#include "planner/time_scale.hpp"

#include "c3to/timing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace c3to::planner {

namespace {

/// At most this many validation intervals (1 km at 5 cm): a finite but absurd trajectory must not
/// exhaust memory; Validation::spacing_m then says how far apart the samples really were.
constexpr int kMaxValidationIntervals = 20000;

bool is_known(PointStatus status) { return status == PointStatus::kObserved; }

}  // namespace

bool clearance_met(const Eigen::VectorXd& distance, const std::vector<double>& taus, const ValidationRules& rules,
                   bool escape, double start_clearance, double& first_short_tau) {
  const Eigen::Index n = distance.size();
  bool outside_radius = !escape;
  const double escape_floor = start_clearance - rules.escape_tolerance;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double d = distance[k];
    if (d >= rules.robot_radius) {
      outside_radius = true;
      continue;
    }
    if (outside_radius || !(d >= escape_floor)) {
      first_short_tau = taus[static_cast<std::size_t>(k)];
      return false;
    }
  }
  return n > 0;
}

// The arc-length table interpolates tau linearly inside its cells, which can stretch a gap by a
// few per cent where the speed changes: the spacing then shrinks by what was measured and the
// samples are placed again.
void Validator::place_samples(const Trajectory& trajectory, const Eigen::VectorXd& x, const Vec3& start,
                              double& largest_gap) {
  arc_.build(trajectory, x);
  double spacing = rules_.spacing;
  for (int attempt = 0; attempt < 4; ++attempt) {
    arc_.spaced_taus(spacing, 1, kMaxValidationIntervals, taus_);
    const auto n = static_cast<Eigen::Index>(taus_.size());
    points_.resize(3, n);
    largest_gap = 0.0;
    for (Eigen::Index k = 0; k < n; ++k) {
      points_.col(k) = start + trajectory.derivative(x, taus_[static_cast<std::size_t>(k)], 0);
      if (k > 0) largest_gap = std::max(largest_gap, (points_.col(k) - points_.col(k - 1)).norm());
    }
    if (largest_gap <= rules_.spacing) return;
    spacing *= 0.999 * rules_.spacing / largest_gap;
  }
}

void Validator::judge(const DistanceField& validation_field, Validation& v) {
  validation_field.evaluate(points_, judged_, false);
  for (Eigen::Index k = 0; k < points_.cols(); ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (judged_.status[i] != PointStatus::kObserved) continue;
    samples_.distance[k] = judged_.distance[k];
    samples_.status[i] = PointStatus::kObserved;
    ++v.judged_samples;
  }
}

void Validator::dynamics(const Trajectory& trajectory, const Eigen::VectorXd& x, PlanResult& r) const {
  const double T = r.duration_s;
  const double tau_end = std::min(1.0, rules_.limits_horizon_s / T);
  const std::vector<double> flown(taus_.begin(), std::upper_bound(taus_.begin(), taus_.end(), tau_end));
  const DynamicPeaks peaks = dynamic_peaks(trajectory, x, flown, T, rules_.v_max, rules_.a_max);
  r.max_speed = peaks.speed;
  r.max_acceleration = peaks.acceleration;
}

void Validator::validate(const Trajectory& trajectory, const Eigen::VectorXd& x, const Vec3& goal,
                         const DistanceField& field, const DistanceField* validation_field, PlanResult& r) {
  const auto begin = std::chrono::steady_clock::now();
  Validation& v = r.validation;
  v = Validation{};
  place_samples(trajectory, x, r.start, v.spacing_m);
  const auto n = static_cast<Eigen::Index>(taus_.size());
  field.evaluate(points_, samples_, false);
  v.samples = static_cast<int>(n);
  if (validation_field) {
    double unused = -1.0;
    v.planning_field_clearance_met = clearance_met(samples_.distance, taus_, rules_, r.escape, r.start_clearance, unused);
    judge(*validation_field, v);
  }
  dynamics(trajectory, x, r);
  // A NaN distance ranks as the worst possible sample.
  const auto rank = [](double d) { return std::isnan(d) ? -std::numeric_limits<double>::infinity() : d; };
  Eigen::Index worst = 0;
  for (Eigen::Index k = 0; k < n; ++k) {
    if (rank(samples_.distance[k]) < rank(samples_.distance[worst])) worst = k;
    if (!is_known(samples_.status[static_cast<std::size_t>(k)])) {
      if (v.unknown_samples == 0) v.first_unknown_tau = taus_[static_cast<std::size_t>(k)];
      ++v.unknown_samples;
    }
  }
  v.clearance_met = clearance_met(samples_.distance, taus_, rules_, r.escape, r.start_clearance, v.first_short_tau);
  if (!validation_field) v.planning_field_clearance_met = v.clearance_met;
  v.min_clearance = samples_.distance[worst];
  v.min_clearance_tau = taus_[static_cast<std::size_t>(worst)];
  v.min_clearance_position = points_.col(worst);
  v.min_clearance_status = samples_.status[static_cast<std::size_t>(worst)];
  v.unknown_share = static_cast<double>(v.unknown_samples) / static_cast<double>(n);
  r.min_clearance_planned = v.min_clearance;
  r.min_clearance_tau = v.min_clearance_tau;
  r.goal_error_m = (trajectory.derivative(x, 1.0, 0) - goal).norm();
  r.validation_ms = ms_since(begin);
}

}  // namespace c3to::planner
