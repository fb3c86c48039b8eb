// esdf_barrier (f12): w/(n-1) * sum_j exp(-alpha (o_j - sigma)), o_j the field distance at
// tau_j = j/n for j = 1..n-1 (the whole open interval up to the goal; start and goal are fixed
// by other terms). Residual r_j = sqrt(1/(n-1)) exp(-alpha (o_j - sigma) / 2), so that
// weight * sum r_j^2 is exactly the paper's f12. The chain rule uses the field gradient in
// metres per metre: dr_j/dx = -alpha/2 r_j grad(o)^T dp(tau_j)/dx.

#include "terms.hpp"

#include <cmath>

namespace c3to::terms {

void EsdfBarrier::declare(ParamSchema& s) {
  s.real("alpha", 4.0, "steepness of the barrier, 1/m (the paper: 4)").min(1e-6);
  s.real("sigma", 1.5, "threshold distance in metres below which the cost rises quickly (the paper: 1.5)");
  s.integer("samples", 5, "n_ESDF: the samples are tau_j = j/n for j = 1..n-1 (the paper: 5)").range(2, 10000);
}

EsdfBarrier::EsdfBarrier(const Params& p)
    : alpha_(p.real("alpha")), sigma_(p.real("sigma")), samples_(static_cast<int>(p.integer("samples"))) {}

void EsdfBarrier::setup(const PlanningContext& context) { trajectory_ = context.trajectory; }

void EsdfBarrier::field_points(const Eigen::VectorXd& x, Eigen::Ref<Points> points) const {
  for (int j = 1; j < samples_; ++j) {
    points.col(j - 1) = trajectory_->derivative(x, static_cast<double>(j) / samples_, 0);
  }
}

void EsdfBarrier::evaluate(const Eigen::VectorXd& x, const FieldView& field, Eigen::Ref<Eigen::VectorXd> r,
                           Eigen::MatrixXd* jacobian) const {
  const double scale = std::sqrt(1.0 / (samples_ - 1));
  for (int j = 0; j < samples_ - 1; ++j) {
    r[j] = scale * std::exp(-0.5 * alpha_ * (field.distance[j] - sigma_));
    if (jacobian) {
      trajectory_->derivative(x, static_cast<double>(j + 1) / samples_, 0, &scratch_);
      jacobian->row(j) = (-0.5 * alpha_ * r[j]) * (field.gradient_at(j).transpose() * scratch_);
    }
  }
}

}  // namespace c3to::terms
