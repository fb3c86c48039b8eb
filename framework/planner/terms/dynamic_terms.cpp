// Beyond the paper: dynamic feasibility for a time scale t = tau * T (dynamic_limits) and the
// jerk integral (jerk_smoothness).

#include "terms.hpp"

#include <algorithm>
#include <cmath>

namespace c3to::terms {

void DynamicLimits::declare(ParamSchema& s) {
  s.real("v_max", 2.0, "speed limit in m/s (for the plan's time scale T, PlanningContext::duration)").min(0.0);
  s.real("a_max", 3.0, "acceleration limit in m/s^2").min(0.0);
  s.integer("samples", 11, "taus checked, evenly spaced over [0, 1] including both ends").range(2, 10000);
}

DynamicLimits::DynamicLimits(const Params& p)
    : v_max_(p.real("v_max")), a_max_(p.real("a_max")), samples_(static_cast<int>(p.integer("samples"))) {}

void DynamicLimits::setup(const PlanningContext& context) {
  trajectory_ = context.trajectory;
  // The planner's T: the same time scale as the plan's result, its start state and validation.
  duration_ = std::max(context.duration, 1e-6);
}

void DynamicLimits::evaluate(const Eigen::VectorXd& x, const FieldView&, Eigen::Ref<Eigen::VectorXd> r,
                             Eigen::MatrixXd* jacobian) const {
  if (jacobian) jacobian->setZero();
  const double scale[2] = {1.0 / duration_, 1.0 / (duration_ * duration_)};
  const double limit[2] = {v_max_, a_max_};
  for (int k = 0; k < samples_; ++k) {
    const double tau = static_cast<double>(k) / (samples_ - 1);
    for (int order = 1; order <= 2; ++order) {
      const int row = 2 * k + order - 1;
      const Vec3 value = scale[order - 1] * trajectory_->derivative(x, tau, order, jacobian ? &scratch_ : nullptr);
      const double norm = value.norm();
      r[row] = std::max(0.0, norm - limit[order - 1]);
      if (jacobian && r[row] > 0.0) {
        jacobian->row(row) = (scale[order - 1] / norm) * (value.transpose() * scratch_);
      }
    }
  }
}

void RestAtGoal::declare(ParamSchema&) {}
RestAtGoal::RestAtGoal(const Params&) {}

void RestAtGoal::setup(const PlanningContext& context) {
  trajectory_ = context.trajectory;
  active_ = context.goal_is_final;
  duration_ = std::max(context.duration, 1e-6);
}

void RestAtGoal::evaluate(const Eigen::VectorXd& x, const FieldView&, Eigen::Ref<Eigen::VectorXd> r,
                          Eigen::MatrixXd* jacobian) const {
  if (!active_) return;
  const double scale[2] = {1.0 / duration_, 1.0 / (duration_ * duration_)};
  for (int order = 1; order <= 2; ++order) {
    const Eigen::Index row = 3 * (order - 1);
    r.segment<3>(row) = scale[order - 1] * trajectory_->derivative(x, 1.0, order, jacobian ? &scratch_ : nullptr);
    if (jacobian) jacobian->middleRows<3>(row) = scale[order - 1] * scratch_;
  }
}

void JerkSmoothness::declare(ParamSchema& s) {
  s.integer("nodes", 3, "Gauss-Legendre nodes; exact for polynomial trajectories of degree <= nodes + 3").range(1, 100);
}

JerkSmoothness::JerkSmoothness(const Params& p) : quadrature_(gauss_legendre(static_cast<int>(p.integer("nodes")))) {}

void JerkSmoothness::setup(const PlanningContext& context) { trajectory_ = context.trajectory; }

void JerkSmoothness::evaluate(const Eigen::VectorXd& x, const FieldView&, Eigen::Ref<Eigen::VectorXd> r,
                              Eigen::MatrixXd* jacobian) const {
  for (std::size_t k = 0; k < quadrature_.nodes.size(); ++k) {
    const double root_weight = std::sqrt(quadrature_.weights[k]);
    const Eigen::Index row = 3 * static_cast<Eigen::Index>(k);
    r.segment<3>(row) = root_weight * trajectory_->derivative(x, quadrature_.nodes[k], 3, jacobian ? &scratch_ : nullptr);
    if (jacobian) jacobian->middleRows<3>(row) = root_weight * scratch_;
  }
}

}  // namespace c3to::terms
