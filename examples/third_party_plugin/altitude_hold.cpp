// A third-party cost term: keep the trajectory at height `height` above the start, sampled at
// `samples` interior taus. Residual j is z(tau_j) - height (local frame), so the Jacobian row is
// the z row of the trajectory's position Jacobian.
#include <c3to/cost_term.hpp>
#include <c3to/plugin.hpp>

#include "example_classes.hpp"

namespace example {

void AltitudeHold::declare(c3to::ParamSchema& s) {
  s.real("height", 0.0, "metres above the start to hold");
  s.integer("samples", 10, "interior taus j / (samples + 1) the height is checked at").range(1, 1000);
}

AltitudeHold::AltitudeHold(const c3to::Params& p)
    : height_(p.real("height")), samples_(static_cast<int>(p.integer("samples"))) {}

void AltitudeHold::setup(const c3to::PlanningContext& context) { trajectory_ = context.trajectory; }

void AltitudeHold::evaluate(const Eigen::VectorXd& x, const c3to::FieldView&, Eigen::Ref<Eigen::VectorXd> r,
                            Eigen::MatrixXd* jacobian) const {
  Eigen::Matrix3Xd dp;
  for (int j = 0; j < samples_; ++j) {
    const double tau = static_cast<double>(j + 1) / (samples_ + 1);
    r[j] = trajectory_->derivative(x, tau, 0, jacobian ? &dp : nullptr).z() - height_;
    if (jacobian) jacobian->row(j) = dp.row(2);
  }
}

}  // namespace example
