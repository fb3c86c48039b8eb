#pragma once
// A stand-in for the planner's stage-2 problem, with the same shape: a quintic per axis with the
// constant term fixed at the origin (15 parameters), and 25 residuals: goal (3, weight 1e4),
// exponential barrier to a sphere at 5 samples (alpha 4, sigma 1.5, weight 3), path length over 5
// chords (weight 1) and smoothness of the orders >= 2 coefficients (12, weight 0.1). With
// `goal_as_constraint` the goal is the equality constraint p(1) = goal instead (22 residuals).

#include "residual_problem.hpp"

namespace c3to_test {

class PlannerShapedProblem : public ResidualProblem {
 public:
  static constexpr int kDegree = 5;
  static constexpr int kSamples = 5;
  static constexpr int kChords = 5;

  explicit PlannerShapedProblem(bool goal_as_constraint)
      : ResidualProblem(3 * kDegree, (goal_as_constraint ? 0 : 3) + kSamples + kChords + 12,
                        goal_as_constraint ? 3 : 0),
        goal_as_constraint_(goal_as_constraint) {
    goal_basis_ = basis(1.0);
    for (int j = 0; j < kSamples; ++j) sample_basis_[j] = basis(double(j + 1) / (kSamples + 1));
    for (int k = 0; k < kChords; ++k) chord_basis_[k] = basis(double(k + 1) / kChords) - basis(double(k) / kChords);
  }

  /// The straight line to the goal: only the linear coefficients are non-zero.
  Eigen::VectorXd straight_line() const {
    Eigen::VectorXd c = Eigen::VectorXd::Zero(3 * kDegree);
    for (int axis = 0; axis < 3; ++axis) c[axis * kDegree + kDegree - 1] = goal_[axis];
    return c;
  }
  Eigen::Vector3d position(const Eigen::VectorXd& c, double tau) const { return basis(tau) * c; }

  using Basis = Eigen::Matrix<double, 3, 3 * kDegree>;
  const Eigen::Vector3d& goal() const { return goal_; }

  void residuals(const Eigen::VectorXd& c, Eigen::VectorXd& r, Eigen::MatrixXd* jacobian) const override {
    if (jacobian != nullptr) jacobian->setZero(num_residuals(), num_parameters());
    int row = 0;
    if (!goal_as_constraint_) {
      const Basis& b = goal_basis_;
      r.segment<3>(row) = kGoalScale * (b * c - goal_);
      if (jacobian != nullptr) jacobian->middleRows(row, 3) = kGoalScale * b;
      row += 3;
    }
    for (int j = 0; j < kSamples; ++j) {
      const Basis& b = sample_basis_[j];
      const Eigen::Vector3d offset = b * c - obstacle_centre_;
      const double distance = offset.norm() - obstacle_radius_;
      const double value = kBarrierScale * std::exp(-0.5 * kAlpha * (distance - kSigma));
      r[row] = value;
      if (jacobian != nullptr) {
        jacobian->row(row) = -0.5 * kAlpha * value * (offset / offset.norm()).transpose() * b;
      }
      ++row;
    }
    for (int k = 0; k < kChords; ++k) {
      const Basis& db = chord_basis_[k];
      const Eigen::Vector3d chord = db * c;
      r[row] = chord.norm();
      if (jacobian != nullptr) jacobian->row(row) = (chord / chord.norm()).transpose() * db;
      ++row;
    }
    for (int axis = 0; axis < 3; ++axis) {
      for (int k = 0; k < kDegree - 1; ++k) {
        const int index = axis * kDegree + k;
        r[row] = kSmoothScale * c[index];
        if (jacobian != nullptr) (*jacobian)(row, index) = kSmoothScale;
        ++row;
      }
    }
  }

  void constraint_rows(const Eigen::VectorXd& c, Eigen::VectorXd& h, Eigen::MatrixXd* jacobian) const override {
    h = goal_basis_ * c - goal_;
    if (jacobian != nullptr) *jacobian = goal_basis_;
  }

 private:
  /// Row `axis` maps the 15 coefficients to that axis's position at tau.
  static Basis basis(double tau) {
    Basis b = Basis::Zero();
    for (int axis = 0; axis < 3; ++axis) {
      for (int k = 0; k < kDegree; ++k) b(axis, axis * kDegree + k) = std::pow(tau, kDegree - k);
    }
    return b;
  }

  static constexpr double kAlpha = 4.0;
  static constexpr double kSigma = 1.5;
  // Residual scales are square roots of the paper's weights (cost = sum of squared residuals).
  static constexpr double kGoalScale = 100.0;               // w14 = 1e4
  static constexpr double kBarrierScale = 1.7320508075688772;  // w12 = 3
  static constexpr double kSmoothScale = 0.31622776601683794;  // w13 = 0.1

  bool goal_as_constraint_;
  Basis goal_basis_;
  Basis sample_basis_[kSamples];
  Basis chord_basis_[kChords];
  Eigen::Vector3d goal_{5.0, 0.0, 0.0};
  // Slightly off the straight line, so that the barrier pushes the path to one side.
  Eigen::Vector3d obstacle_centre_{2.5, 0.2, 0.0};
  double obstacle_radius_ = 0.8;
};

}  // namespace c3to_test
