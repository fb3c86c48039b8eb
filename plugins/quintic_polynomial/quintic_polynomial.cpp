// quintic_polynomial: the paper's parameterisation. Per axis
//   p(tau) = c0 tau^5 + c1 tau^4 + c2 tau^3 + c3 tau^2 + c4 tau + d,
// with d fixed at the start (0 in the local frame), so 5 free coefficients per axis, 15 in all,
// ordered x (c0..c4), y (c5..c9), z (c10..c14) as in the paper.

#include <c3to/error.hpp>
#include <c3to/plugin.hpp>

#include <cmath>

namespace {

constexpr int kAxes = 3;

class QuinticPolynomial final : public c3to::Trajectory {
 public:
  static void declare(c3to::ParamSchema& s) {
    s.integer("degree", 5, "polynomial degree per axis (the paper: 5); the constant term is fixed").range(1, 9);
  }

  explicit QuinticPolynomial(const c3to::Params& p) : degree_(static_cast<int>(p.integer("degree"))) {}

  int num_parameters() const override { return kAxes * degree_; }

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
    c3to::Vec3 value;
    for (int axis = 0; axis < kAxes; ++axis) value[axis] = basis.dot(c.segment(axis * degree_, degree_));
    if (jacobian) {
      jacobian->setZero(3, num_parameters());
      for (int axis = 0; axis < kAxes; ++axis) jacobian->block(axis, axis * degree_, 1, degree_) = basis.transpose();
    }
    return value;
  }

  Eigen::VectorXd straight_line(const c3to::Vec3& goal, double tau_goal) const override {
    if (!(tau_goal > 0.0)) throw c3to::Error("quintic_polynomial: tau_goal must be > 0");
    Eigen::VectorXd c = Eigen::VectorXd::Zero(num_parameters());
    for (int axis = 0; axis < kAxes; ++axis) c[axis * degree_ + degree_ - 1] = goal[axis] / tau_goal;
    return c;
  }

  std::vector<int> regularised_parameters() const override {
    std::vector<int> indices;
    for (int axis = 0; axis < kAxes; ++axis) {
      for (int k = 0; k < degree_ - 1; ++k) indices.push_back(axis * degree_ + k);
    }
    return indices;
  }

  std::vector<std::vector<double>> coefficients(const Eigen::VectorXd& c) const override {
    check_size(c);
    std::vector<std::vector<double>> axes(kAxes);
    for (int axis = 0; axis < kAxes; ++axis) {
      for (int k = 0; k < degree_; ++k) axes[axis].push_back(c[axis * degree_ + k]);
      axes[axis].push_back(0.0);  // the fixed constant term: the local origin
    }
    return axes;
  }

 private:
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
                "quintic_polynomial", "The paper's trajectory: one polynomial per axis (default quintic, 15 parameters), start fixed"))
