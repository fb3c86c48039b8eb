// The paper's geometric terms: waypoint_fit (f01), coefficient_smoothness (f02, f13),
// path_length (f11) and goal (f14).

#include "terms.hpp"

#include "c3to/error.hpp"

#include <cmath>

namespace c3to::terms {

void WaypointFit::declare(ParamSchema&) {}
WaypointFit::WaypointFit(const Params&) {}

void WaypointFit::setup(const PlanningContext& context) {
  if (context.waypoints.size() != context.waypoint_taus.size()) {
    throw Error("waypoint_fit: the context has " + std::to_string(context.waypoints.size()) + " waypoints but " +
                std::to_string(context.waypoint_taus.size()) + " taus");
  }
  trajectory_ = context.trajectory;
  waypoints_ = context.waypoints;
  taus_ = context.waypoint_taus;
}

void WaypointFit::evaluate(const Eigen::VectorXd& x, const FieldView&, Eigen::Ref<Eigen::VectorXd> r,
                           Eigen::MatrixXd* jacobian) const {
  for (std::size_t i = 0; i < waypoints_.size(); ++i) {
    const Eigen::Index row = 3 * static_cast<Eigen::Index>(i);
    r.segment<3>(row) = trajectory_->derivative(x, taus_[i], 0, jacobian ? &scratch_ : nullptr) - waypoints_[i];
    if (jacobian) jacobian->middleRows<3>(row) = scratch_;
  }
}

void CoefficientSmoothness::declare(ParamSchema& s) {
  s.text("norm", "l2",
         "l2: the sum of squared coefficients (c3to's default, a plain least-squares residual); l1: the paper's sum "
         "of absolute values, smoothed as sum (sqrt(c^2 + eps^2) - eps) (the Charbonnier / pseudo-Huber form: |c| - eps "
         "for |c| >> eps, c^2 / (2 eps) near 0, so its residual and Jacobian stay finite and smooth at c = 0)")
      .one_of({"l2", "l1"});
  s.real("l1_epsilon", 1e-3, "eps of norm l1, in the coefficients' units (metres); smaller is closer to |c| but stiffer")
      .range(1e-9, 1e3);
}

CoefficientSmoothness::CoefficientSmoothness(const Params& p)
    : l1_(p.text("norm") == "l1"), epsilon_(p.real("l1_epsilon")) {}

void CoefficientSmoothness::setup(const PlanningContext& context) {
  indices_ = context.trajectory->regularised_parameters();
}

void CoefficientSmoothness::evaluate(const Eigen::VectorXd& x, const FieldView&, Eigen::Ref<Eigen::VectorXd> r,
                                     Eigen::MatrixXd* jacobian) const {
  if (jacobian) jacobian->setZero();
  for (std::size_t k = 0; k < indices_.size(); ++k) {
    const double c = x[indices_[k]];
    const auto row = static_cast<Eigen::Index>(k);
    if (!l1_) {
      r[row] = c;
      if (jacobian) (*jacobian)(row, indices_[k]) = 1.0;
      continue;
    }
    // r = c / sqrt(s + eps), s = sqrt(c^2 + eps^2), so r^2 = c^2 / (s + eps) = s - eps: the
    // smoothed |c|, written without the cancellation of s - eps and with the sign of c, which
    // keeps r smooth through 0 (an unsigned sqrt(s - eps) would have a kink there).
    const double root = std::sqrt(c * c + epsilon_ * epsilon_);
    const double scale = 1.0 / std::sqrt(root + epsilon_);
    r[row] = c * scale;
    if (jacobian) (*jacobian)(row, indices_[k]) = scale * (1.0 - c * c / (2.0 * root * (root + epsilon_)));
  }
}

void PathLength::declare(ParamSchema& s) {
  s.integer("samples", 5, "n_len: equal subdivisions of tau in [0, 1] (chords), or quadrature nodes (arc length)")
      .range(1, 1000);
  s.text("mode", "squared_chords",
         "squared_chords: the paper's sum of squared chords; arc_length: the true length by Gauss-Legendre "
         "quadrature of |p'(tau)| (cost = weight * length)")
      .one_of({"squared_chords", "arc_length"});
}

PathLength::PathLength(const Params& p)
    : samples_(static_cast<int>(p.integer("samples"))), arc_length_(p.text("mode") == "arc_length") {
  if (arc_length_) quadrature_ = gauss_legendre(samples_);
}

void PathLength::setup(const PlanningContext& context) { trajectory_ = context.trajectory; }

void PathLength::evaluate(const Eigen::VectorXd& x, const FieldView&, Eigen::Ref<Eigen::VectorXd> r,
                          Eigen::MatrixXd* jacobian) const {
  if (arc_length_) {
    // r = sqrt(L) so that weight * r^2 = weight * L; the small floor keeps dr/dx finite at L = 0.
    double length = 0.0;
    if (jacobian) jacobian->setZero();
    for (std::size_t k = 0; k < quadrature_.nodes.size(); ++k) {
      const Vec3 v = trajectory_->derivative(x, quadrature_.nodes[k], 1, jacobian ? &scratch_ : nullptr);
      const double speed = v.norm();
      length += quadrature_.weights[k] * speed;
      if (jacobian && speed > 0.0) jacobian->row(0) += quadrature_.weights[k] / speed * (v.transpose() * scratch_);
    }
    r[0] = std::sqrt(length + 1e-12);
    if (jacobian) jacobian->row(0) *= 0.5 / r[0];
    return;
  }
  Vec3 previous = trajectory_->derivative(x, 0.0, 0, jacobian ? &previous_ : nullptr);
  for (int j = 1; j <= samples_; ++j) {
    const Vec3 p = trajectory_->derivative(x, static_cast<double>(j) / samples_, 0, jacobian ? &scratch_ : nullptr);
    r.segment<3>(3 * (j - 1)) = p - previous;
    if (jacobian) {
      jacobian->middleRows<3>(3 * (j - 1)) = scratch_ - previous_;
      previous_.swap(scratch_);
    }
    previous = p;
  }
}

void GoalTerm::declare(ParamSchema&) {}
GoalTerm::GoalTerm(const Params&) {}

void GoalTerm::setup(const PlanningContext& context) {
  trajectory_ = context.trajectory;
  goal_ = context.goal;
}

void GoalTerm::evaluate(const Eigen::VectorXd& x, const FieldView&, Eigen::Ref<Eigen::VectorXd> r,
                        Eigen::MatrixXd* jacobian) const {
  r.head<3>() = trajectory_->derivative(x, 1.0, 0, jacobian ? &scratch_ : nullptr) - goal_;
  if (jacobian) *jacobian = scratch_;
}

}  // namespace c3to::terms
