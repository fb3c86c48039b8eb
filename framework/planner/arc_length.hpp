#pragma once
// Arc length of a trajectory p(tau) and its inverse tau(s), from a table of positions at evenly
// spaced taus. Validation uses it to place samples a fixed distance apart along the curve; the
// barrier term uses it to space its samples by arc length.

#include "c3to/trajectory.hpp"

#include <vector>

namespace c3to::planner {

class ArcLengthTable {
 public:
  /// Tabulates p at `intervals` + 1 evenly spaced taus (the polyline through them is within
  /// (kappa h)^2 / 24 of the true length for curvature kappa and cell length h: far below a
  /// millimetre for the window-sized quintics the planner flies).
  void build(const Trajectory& trajectory, const Eigen::VectorXd& parameters, int intervals = 64);

  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  /// The tau at arc length `s` from the start (clamped to [0, length()]), by linear interpolation
  /// inside a table cell, where the speed is nearly constant.
  double tau_at(double s) const;

  /// taus[k] = tau_at(k L / n), k = 0..n, for the smallest n >= min_intervals with L / n <= spacing
  /// (at most max_intervals); the ends are exactly 0 and 1.
  void spaced_taus(double spacing, int min_intervals, int max_intervals, std::vector<double>& taus) const;

 private:
  std::vector<double> cumulative_;  // arc length at tau = i / intervals
};

}  // namespace c3to::planner
