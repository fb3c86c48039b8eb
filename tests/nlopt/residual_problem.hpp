#pragma once
// Small c3to::Problem implementations with known answers, for solver tests and benchmarks.
// A subclass states its residuals r(x) (one block) and optionally constraints h(x); this base
// derives cost = ||r||^2, its gradient 2 J^T r, and counts evaluations.

#include <c3to/optimizer.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <string>

namespace c3to_test {

class ResidualProblem : public c3to::Problem {
 public:
  ResidualProblem(int num_parameters, int num_residuals, int num_constraints = 0)
      : n_(num_parameters), m_(num_residuals), k_(num_constraints) {}

  /// r(x) and, when `jacobian` is set, dr/dx (num_residuals x num_parameters).
  virtual void residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* jacobian) const = 0;
  /// h(x) and, when set, dh/dx; only called when num_constraints > 0.
  virtual void constraint_rows(const Eigen::VectorXd& x, Eigen::VectorXd& h, Eigen::MatrixXd* jacobian) const {}

  int num_parameters() const override { return n_; }
  int num_blocks() const override { return 1; }
  int block_size(int) const override { return m_; }
  const std::string& block_name(int) const override { return name_; }
  int num_residuals() const override { return m_; }
  int num_constraints() const override { return k_; }

  bool prepare(const Eigen::VectorXd& x, bool) override { return x.allFinite(); }
  void evaluate_block(int, const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> r, Eigen::MatrixXd* jacobian) override {
    Eigen::VectorXd values(m_);
    residuals(x, values, jacobian);
    r = values;
  }
  bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* r, Eigen::MatrixXd* jacobian) override {
    Eigen::VectorXd values(m_);
    residuals(x, values, jacobian);
    if (r != nullptr) *r = values;
    return values.allFinite() && (jacobian == nullptr || jacobian->allFinite());
  }
  bool evaluate_constraints(const Eigen::VectorXd& x, Eigen::VectorXd* values, Eigen::MatrixXd* jacobian) override {
    ++constraint_evaluations;
    Eigen::VectorXd h(k_);
    constraint_rows(x, h, jacobian);
    if (values != nullptr) *values = h;
    return h.allFinite() && (jacobian == nullptr || jacobian->allFinite());
  }
  double cost(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) override {
    ++cost_evaluations;
    Eigen::VectorXd r(m_);
    Eigen::MatrixXd jacobian;
    residuals(x, r, gradient != nullptr ? &jacobian : nullptr);
    if (gradient != nullptr) *gradient = 2.0 * jacobian.transpose() * r;
    const double value = r.squaredNorm();
    return std::isfinite(value) ? value : std::numeric_limits<double>::quiet_NaN();
  }

  int cost_evaluations = 0;
  int constraint_evaluations = 0;

 private:
  int n_, m_, k_;
  std::string name_ = "residuals";
};

/// r = A x - b with a fixed, well-conditioned A (6 x 3); minimiser (A^T A)^-1 A^T b.
class LinearLeastSquares : public ResidualProblem {
 public:
  LinearLeastSquares() : ResidualProblem(3, 6), a_(6, 3), b_(6) {
    a_ << 2, 0, 1,  //
        1, 3, 0,    //
        0, 1, 4,    //
        1, 1, 1,    //
        -1, 2, 0,   //
        0, -1, 2;
    b_ << 1, -2, 3, 0.5, 4, -1;
  }
  void residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* jacobian) const override {
    r = a_ * x - b_;
    if (jacobian != nullptr) *jacobian = a_;
  }
  Eigen::VectorXd minimiser() const { return (a_.transpose() * a_).ldlt().solve(a_.transpose() * b_); }
  double minimum() const { return (a_ * minimiser() - b_).squaredNorm(); }

 private:
  Eigen::MatrixXd a_;
  Eigen::VectorXd b_;
};

/// Rosenbrock as residuals: r = (10 (y - x^2), 1 - x); minimum 0 at (1, 1).
class Rosenbrock : public ResidualProblem {
 public:
  Rosenbrock() : ResidualProblem(2, 2) {}
  void residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* jacobian) const override {
    r << 10.0 * (x[1] - x[0] * x[0]), 1.0 - x[0];
    if (jacobian != nullptr) {
      jacobian->resize(2, 2);
      *jacobian << -20.0 * x[0], 10.0, -1.0, 0.0;
    }
  }
};

/// The point of the unit sphere nearest p: minimise ||x - p||^2 subject to ||x||^2 - 1 = 0.
/// Closed form x* = p / ||p||, cost (||p|| - 1)^2.
class NearestOnSphere : public ResidualProblem {
 public:
  explicit NearestOnSphere(Eigen::Vector3d p) : ResidualProblem(3, 3, 1), p_(std::move(p)) {}
  void residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* jacobian) const override {
    r = x - p_;
    if (jacobian != nullptr) *jacobian = Eigen::MatrixXd::Identity(3, 3);
  }
  void constraint_rows(const Eigen::VectorXd& x, Eigen::VectorXd& h, Eigen::MatrixXd* jacobian) const override {
    h[0] = x.squaredNorm() - 1.0;
    if (jacobian != nullptr) *jacobian = 2.0 * x.transpose();
  }
  Eigen::VectorXd minimiser() const { return p_ / p_.norm(); }
  double minimum() const { return std::pow(p_.norm() - 1.0, 2); }

 private:
  Eigen::Vector3d p_;
};

/// r = x - (1, 1), but NaN wherever x[0] > 0.5: every solver walking towards the minimiser from
/// the origin meets the NaN region.
class NanBeyondHalf : public ResidualProblem {
 public:
  NanBeyondHalf() : ResidualProblem(2, 2) {}
  void residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd* jacobian) const override {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const bool bad = x[0] > 0.5;
    r << (bad ? nan : x[0] - 1.0), x[1] - 1.0;
    if (jacobian != nullptr) *jacobian = Eigen::MatrixXd::Identity(2, 2);
  }
};

}  // namespace c3to_test
