// quintic_polynomial: the paper's parameterisation. Per axis
//   p(tau) = c0 tau^5 + c1 tau^4 + c2 tau^3 + c3 tau^2 + c4 tau + d,
// with d fixed at the start (0 in the local frame), so 5 free coefficients per axis, 15 in all,
// ordered x (c0..c4), y (c5..c9), z (c10..c14) as in the paper.
//
// With a fixed start (TrajectoryStart::fixed) the two lowest coefficients are no longer free:
// c4 = p'(0) and c3 = p''(0) / 2 come from the vehicle's state and the time scale, leaving
// degree - 2 free coefficients per axis (9 for the quintic), ordered x (c0..c2), y, z.

#include "quintic_options.hpp"

#include <c3to/error.hpp>
#include <c3to/plugin.hpp>
#include <c3to/trajectory.hpp>

#include <cmath>
#include <memory>

namespace {

constexpr int kAxes = 3;

class QuinticPolynomial final : public c3to::Trajectory {
 public:
  static void declare(c3to::ParamSchema& s) { c3to_quintic::quintic_options().declare(s); }

  explicit QuinticPolynomial(const c3to::Params& p)
      : degree_(static_cast<int>(c3to_quintic::quintic_options().read(p).degree)) {}

  void check_start(const c3to::TrajectoryStart& start) const override {
    if (start.fixed && degree_ < 3) {
      throw c3to::Error("quintic_polynomial: a fixed start velocity and acceleration needs degree >= 3 (have " +
                        std::to_string(degree_) + ")");
    }
    if (start.fixed && !(start.velocity.allFinite() && start.acceleration.allFinite())) {
      throw c3to::Error("quintic_polynomial: the start velocity or acceleration is not finite");
    }
  }

  int num_parameters() const override { return kAxes * free_per_axis(); }

  c3to::Vec3 derivative(const Eigen::VectorXd& c, double tau, int order,
                        Eigen::Matrix3Xd* jacobian) const override {
    check_size(c);
    if (order < 0) throw c3to::Error("quintic_polynomial: derivative order must be >= 0");
    // basis[k] = d^order/dtau^order of tau^(degree - k), the power of coefficient k of an axis.
    // Fixed capacity keeps this hot path free of heap allocation.
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 9, 1> basis(degree_);
    for (int k = 0; k < degree_; ++k) {
      const int power = degree_ - k;
      if (order > power) {
        basis[k] = 0.0;
        continue;
      }
      double factor = 1.0;
      for (int m = 0; m < order; ++m) factor *= power - m;
      basis[k] = factor * std::pow(tau, power - order);
    }
    const int n = free_per_axis();
    c3to::Vec3 value;
    for (int axis = 0; axis < kAxes; ++axis) {
      value[axis] = basis.head(n).dot(c.segment(axis * n, n));
      if (start().fixed) {
        value[axis] += basis[degree_ - 2] * 0.5 * start().acceleration[axis] + basis[degree_ - 1] * start().velocity[axis];
      }
    }
    if (jacobian) {
      jacobian->setZero(3, num_parameters());
      for (int axis = 0; axis < kAxes; ++axis) jacobian->block(axis, axis * n, 1, n) = basis.head(n).transpose();
    }
    return value;
  }

  Eigen::VectorXd straight_line(const c3to::Vec3& goal, double tau_goal) const override {
    if (!(tau_goal > 0.0)) throw c3to::Error("quintic_polynomial: tau_goal must be > 0");
    Eigen::VectorXd c = Eigen::VectorXd::Zero(num_parameters());
    const int n = free_per_axis();
    for (int axis = 0; axis < kAxes; ++axis) {
      if (!start().fixed) {
        c[axis * n + n - 1] = goal[axis] / tau_goal;
        continue;
      }
      // The lowest free power (tau^3) closes the gap the fixed terms leave at tau_goal.
      const double fixed = start().velocity[axis] * tau_goal + 0.5 * start().acceleration[axis] * tau_goal * tau_goal;
      c[axis * n + n - 1] = (goal[axis] - fixed) / std::pow(tau_goal, 3);
    }
    return c;
  }

  std::vector<int> regularised_parameters() const override {
    // Every free coefficient but the lowest: with a free start the paper's orders >= 2 (the
    // linear term, which alone draws the straight line, is free); with a fixed start the cubic
    // term plays that part (it alone closes the gap to the goal), so orders >= 4.
    const int n = free_per_axis();
    const int regularised = n - 1;
    std::vector<int> indices;
    for (int axis = 0; axis < kAxes; ++axis) {
      for (int k = 0; k < regularised; ++k) indices.push_back(axis * n + k);
    }
    return indices;
  }

  std::unique_ptr<c3to::Trajectory> clone() const override { return std::make_unique<QuinticPolynomial>(*this); }

  std::vector<std::vector<double>> coefficients(const Eigen::VectorXd& c) const override {
    check_size(c);
    const int n = free_per_axis();
    std::vector<std::vector<double>> axes(kAxes);
    for (int axis = 0; axis < kAxes; ++axis) {
      for (int k = 0; k < n; ++k) axes[axis].push_back(c[axis * n + k]);
      if (start().fixed) {
        axes[axis].push_back(0.5 * start().acceleration[axis]);
        axes[axis].push_back(start().velocity[axis]);
      }
      axes[axis].push_back(0.0);  // the fixed constant term: the local origin
    }
    return axes;
  }

 private:
  int free_per_axis() const { return start().fixed ? degree_ - 2 : degree_; }

  void check_size(const Eigen::VectorXd& c) const {
    if (c.size() != num_parameters()) {
      throw c3to::Error("quintic_polynomial: expected " + std::to_string(num_parameters()) + " parameters, got " +
                        std::to_string(c.size()));
    }
  }

  int degree_;
};

}  // namespace

C3TO_PLUGIN("quintic_polynomial",
            c3to::make_class<c3to::Trajectory, QuinticPolynomial>(
                "quintic_polynomial",
                "The paper's trajectory: one polynomial per axis (default quintic, 15 parameters), start fixed; "
                "with a fixed start state 9 parameters"))
