// esdf_barrier (f12): w/m * sum_j exp(-alpha (o_j - sigma)), o_j the field distance at m interior
// samples tau_j. The paper's sampling (`samples` n): tau_j = j/n for j = 1..n-1 (the whole open
// interval up to the goal; start and goal are fixed by other terms). With `spacing` s > 0 the
// samples lie every ~s metres along the arc of the trajectory the solve starts from (n = ceil(L/s)
// intervals of its length L), so that an obstacle thinner than the gap between the paper's five
// points is still seen on a long trajectory; the taus then stay fixed for the solve, which keeps
// the cost smooth in x (moving samples would add a d(tau)/dx term that a fixed count cannot
// express). Residual r_j = sqrt(1/m) exp(-alpha (o_j - sigma) / 2), so that weight * sum r_j^2 is
// exactly the paper's f12 for any m. The chain rule uses the field gradient in metres per metre:
// dr_j/dx = -alpha/2 r_j grad(o)^T dp(tau_j)/dx.

#include "terms.hpp"

#include <cmath>

namespace c3to::terms {

void EsdfBarrier::declare(ParamSchema& s) {
  s.real("alpha", 4.0, "steepness of the barrier, 1/m (the paper: 4)").min(1e-6);
  s.real("sigma", 1.5, "threshold distance in metres below which the cost rises quickly (the paper: 1.5)");
  s.integer("samples", 5, "n_ESDF: the samples are tau_j = j/n for j = 1..n-1 (the paper: 5); unused when spacing > 0")
      .range(2, 10000);
  s.real("spacing", 0.0,
         "metres between samples along the arc of each solve's initial trajectory (at least one sample); "
         "0 (default): the paper's fixed `samples`")
      .min(0.0);
  s.integer("max_samples", 1000, "upper bound on the sample count when spacing > 0").range(1, 10000);
}

EsdfBarrier::EsdfBarrier(const Params& p)
    : alpha_(p.real("alpha")),
      sigma_(p.real("sigma")),
      spacing_(p.real("spacing")),
      samples_(static_cast<int>(p.integer("samples"))),
      max_samples_(static_cast<int>(p.integer("max_samples"))) {}

void EsdfBarrier::setup(const PlanningContext& context) {
  trajectory_ = context.trajectory;
  if (spacing_ > 0.0) {
    // Arc length of the solve's initial trajectory, or the straight line to the goal.
    const Eigen::VectorXd initial =
        context.initial_parameters != nullptr ? *context.initial_parameters : trajectory_->straight_line(context.goal);
    table_.build(*trajectory_, initial);
    table_.spaced_taus(spacing_, 2, max_samples_ + 1, taus_);
    taus_.pop_back();                // the goal (tau = 1) and the start (tau = 0) are fixed by
    taus_.erase(taus_.begin());      // other terms: only interior samples
    return;
  }
  taus_.resize(static_cast<std::size_t>(samples_ - 1));
  for (int j = 1; j < samples_; ++j) taus_[static_cast<std::size_t>(j - 1)] = static_cast<double>(j) / samples_;
}

void EsdfBarrier::field_points(const Eigen::VectorXd& x, Eigen::Ref<Points> points) const {
  for (std::size_t j = 0; j < taus_.size(); ++j) {
    points.col(static_cast<Eigen::Index>(j)) = trajectory_->derivative(x, taus_[j], 0);
  }
}

void EsdfBarrier::evaluate(const Eigen::VectorXd& x, const FieldView& field, Eigen::Ref<Eigen::VectorXd> r,
                           Eigen::MatrixXd* jacobian) const {
  const double scale = std::sqrt(1.0 / static_cast<double>(taus_.size()));
  for (int j = 0; j < static_cast<int>(taus_.size()); ++j) {
    r[j] = scale * std::exp(-0.5 * alpha_ * (field.distance[j] - sigma_));
    if (jacobian) {
      trajectory_->derivative(x, taus_[static_cast<std::size_t>(j)], 0, &scratch_);
      jacobian->row(j) = (-0.5 * alpha_ * r[j]) * (field.gradient_at(j).transpose() * scratch_);
    }
  }
}

}  // namespace c3to::terms
