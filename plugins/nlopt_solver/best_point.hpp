#pragma once
// The best point an NLopt run has evaluated. NLopt's own result is lost when it stops by an
// exception (forced stop, roundoff), so the plugin keeps the best point itself.

#include <Eigen/Core>

namespace c3to_nlopt {

/// Pairs the objective and the constraint values NLopt asks for separately at the same x, and
/// keeps the best complete point: a feasible point (max |h| <= tolerance) beats an infeasible
/// one; among feasible points the lower cost wins, among infeasible ones the lower violation.
class BestPoint {
 public:
  BestPoint(int num_parameters, bool has_constraints, double constraint_tolerance);

  void record_cost(const double* x, double cost);
  void record_violation(const double* x, double violation);

  /// Makes (x, cost, violation) the best point regardless of the rule.
  void replace(const double* x, double cost, double violation);

  bool found() const { return found_; }
  const Eigen::VectorXd& x() const { return best_x_; }
  double cost() const { return best_cost_; }
  double violation() const { return best_violation_; }

 private:
  void start_pending(const double* x);
  void offer_if_complete();
  bool better(double cost, double violation) const;

  bool has_constraints_;
  double tolerance_;
  Eigen::VectorXd pending_x_;
  bool pending_started_ = false;
  bool pending_has_cost_ = false;
  bool pending_has_violation_ = false;
  double pending_cost_ = 0.0;
  double pending_violation_ = 0.0;

  bool found_ = false;
  Eigen::VectorXd best_x_;
  double best_cost_ = 0.0;
  double best_violation_ = 0.0;
};

}  // namespace c3to_nlopt
