#include "planner/arc_length.hpp"

#include <algorithm>
#include <cmath>

namespace c3to::planner {

void ArcLengthTable::build(const Trajectory& trajectory, const Eigen::VectorXd& parameters, int intervals) {
  cumulative_.assign(static_cast<std::size_t>(intervals) + 1, 0.0);
  Vec3 previous = trajectory.derivative(parameters, 0.0, 0);
  for (int i = 1; i <= intervals; ++i) {
    const Vec3 p = trajectory.derivative(parameters, static_cast<double>(i) / intervals, 0);
    cumulative_[static_cast<std::size_t>(i)] = cumulative_[static_cast<std::size_t>(i) - 1] + (p - previous).norm();
    previous = p;
  }
}

double ArcLengthTable::tau_at(double s) const {
  const auto intervals = static_cast<double>(cumulative_.size() - 1);
  if (!(s > 0.0) || length() <= 0.0) return 0.0;
  if (s >= length()) return 1.0;
  // The first table entry >= s; the cell before it contains s.
  const auto upper = std::lower_bound(cumulative_.begin(), cumulative_.end(), s);
  const auto i = static_cast<double>(upper - cumulative_.begin());
  const double cell = *upper - *(upper - 1);
  const double within = cell > 0.0 ? (*upper - s) / cell : 0.0;
  return (i - within) / intervals;
}

void ArcLengthTable::spaced_taus(double spacing, int min_intervals, int max_intervals, std::vector<double>& taus) const {
  const double wanted = std::ceil(length() / spacing);
  const int n = static_cast<int>(std::clamp(std::isfinite(wanted) ? wanted : static_cast<double>(max_intervals),
                                            static_cast<double>(min_intervals), static_cast<double>(max_intervals)));
  taus.resize(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) taus[static_cast<std::size_t>(k)] = tau_at(length() * k / n);
  taus.front() = 0.0;
  taus.back() = 1.0;
}

}  // namespace c3to::planner
