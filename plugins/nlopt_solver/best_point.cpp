#include "best_point.hpp"

#include <algorithm>

namespace c3to_nlopt {

BestPoint::BestPoint(int num_parameters, bool has_constraints, double constraint_tolerance)
    : has_constraints_(has_constraints),
      tolerance_(constraint_tolerance),
      pending_x_(num_parameters),
      best_x_(num_parameters) {}

void BestPoint::start_pending(const double* x) {
  const Eigen::Index n = pending_x_.size();
  if (pending_started_ && std::equal(x, x + n, pending_x_.data())) return;
  pending_x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  pending_started_ = true;
  pending_has_cost_ = false;
  // Without constraints every point is feasible, so the cost alone completes it.
  pending_has_violation_ = !has_constraints_;
  pending_violation_ = 0.0;
}

void BestPoint::record_cost(const double* x, double cost) {
  start_pending(x);
  pending_cost_ = cost;
  pending_has_cost_ = true;
  offer_if_complete();
}

void BestPoint::record_violation(const double* x, double violation) {
  start_pending(x);
  pending_violation_ = violation;
  pending_has_violation_ = true;
  offer_if_complete();
}

void BestPoint::replace(const double* x, double cost, double violation) {
  best_x_ = Eigen::Map<const Eigen::VectorXd>(x, best_x_.size());
  best_cost_ = cost;
  best_violation_ = violation;
  found_ = true;
}

bool BestPoint::better(double cost, double violation) const {
  if (!found_) return true;
  const bool feasible = violation <= tolerance_;
  const bool best_feasible = best_violation_ <= tolerance_;
  if (feasible != best_feasible) return feasible;
  return feasible ? cost < best_cost_ : violation < best_violation_;
}

void BestPoint::offer_if_complete() {
  if (!pending_has_cost_ || !pending_has_violation_) return;
  if (better(pending_cost_, pending_violation_)) {
    best_x_ = pending_x_;
    best_cost_ = pending_cost_;
    best_violation_ = pending_violation_;
    found_ = true;
  }
  pending_started_ = false;
}

}  // namespace c3to_nlopt
