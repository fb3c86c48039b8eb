#pragma once
// Checking a cost term's analytic Jacobian against central finite differences, for plugin
// authors' tests:
//
//   term->setup(context);
//   const c3to::JacobianCheck check = c3to::check_jacobian(*term, x, &field, context.origin_world);
//   EXPECT_LT(check.max_error, 1e-6) << "worst entry (" << check.worst_row << ", " << check.worst_col << ")";
//
// Column k of the numeric Jacobian is (r(x + h e_k) - r(x - h e_k)) / 2h with h = step *
// max(1, |x_k|). A term that reads the field is evaluated the way the planner does it: its
// field_points(x), shifted by origin_world, are queried in one batch with gradients, so the
// check covers the term's use of the field gradient as well (use a smooth field for it).
// Header-only: it uses only the public interfaces.

#include "c3to/cost_term.hpp"
#include "c3to/error.hpp"

#include <algorithm>
#include <cmath>

namespace c3to {

struct JacobianCheck {
  Eigen::MatrixXd analytic;   ///< num_residuals x num_parameters, from CostTerm::evaluate
  Eigen::MatrixXd numeric;    ///< the same by central differences
  double max_error = 0.0;     ///< max over entries of |analytic - numeric| / max(1, |numeric|)
  int worst_row = -1;         ///< the entry of max_error (-1 for an empty Jacobian)
  int worst_col = -1;
};

namespace detail {
inline void evaluate_term(const CostTerm& term, const Eigen::VectorXd& x, const DistanceField* field,
                          const Vec3& origin_world, Eigen::VectorXd& residuals, Eigen::MatrixXd* jacobian) {
  const int n = term.num_field_points();
  FieldSamples samples;
  FieldView view;
  if (n > 0) {
    if (field == nullptr) throw Error("check_jacobian: the term reads the field; pass one");
    Points points(3, n);
    term.field_points(x, points);
    points.colwise() += origin_world;
    field->evaluate(points, samples, true);
    view = FieldView{samples.distance.data(), samples.gradient.data(), samples.status.data(), n};
  }
  residuals.resize(term.num_residuals());
  if (jacobian) jacobian->resize(term.num_residuals(), x.size());
  term.evaluate(x, view, residuals, jacobian);
}
}  // namespace detail

/// Compares `term`'s Jacobian at `x` with central differences. `term` must have been set up
/// (CostTerm::setup). `field` is needed when the term reads the field (num_field_points() > 0).
inline JacobianCheck check_jacobian(const CostTerm& term, const Eigen::VectorXd& x, const DistanceField* field = nullptr,
                                    const Vec3& origin_world = Vec3::Zero(), double step = 1e-6) {
  JacobianCheck check;
  Eigen::VectorXd r;
  detail::evaluate_term(term, x, field, origin_world, r, &check.analytic);
  check.numeric.resize(r.size(), x.size());
  Eigen::VectorXd plus, minus;
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double h = step * std::max(1.0, std::abs(x[k]));
    Eigen::VectorXd xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    detail::evaluate_term(term, xp, field, origin_world, plus, nullptr);
    detail::evaluate_term(term, xm, field, origin_world, minus, nullptr);
    check.numeric.col(k) = (plus - minus) / (2.0 * h);
  }
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    for (Eigen::Index k = 0; k < x.size(); ++k) {
      const double error = std::abs(check.analytic(i, k) - check.numeric(i, k)) / std::max(1.0, std::abs(check.numeric(i, k)));
      if (check.worst_row < 0 || error > check.max_error) {
        check.max_error = error;
        check.worst_row = static_cast<int>(i);
        check.worst_col = static_cast<int>(k);
      }
    }
  }
  return check;
}

}  // namespace c3to
