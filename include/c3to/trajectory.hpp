#pragma once
// The trajectory parameterisation: a parameter vector that the optimiser moves, mapped to a
// curve p(tau), tau in [0, 1], expressed in the local frame whose origin is the start.

#include "c3to/types.hpp"

#include <string>
#include <vector>

namespace c3to {

/// Position and its first three derivatives with respect to tau at one tau.
struct TrajectoryPoint {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 acceleration = Vec3::Zero();
  Vec3 jerk = Vec3::Zero();
};

/// Stateless mapping parameters -> curve. The start of the curve is fixed at the local origin
/// (p(0) = 0): a planner expresses goals and waypoints relative to the start.
class Trajectory {
 public:
  virtual ~Trajectory() = default;

  /// Length of the parameter vector.
  virtual int num_parameters() const = 0;

  /// Derivative `order` (0 = position, 1 = velocity, 2 = acceleration, 3 = jerk, all with respect
  /// to tau) at `tau`. When `jacobian` is given it is resized to 3 x num_parameters() and filled
  /// with d(value)/d(parameters).
  virtual Vec3 derivative(const Eigen::VectorXd& parameters, double tau, int order,
                          Eigen::Matrix3Xd* jacobian = nullptr) const = 0;

  /// The straight line from the origin that reaches `goal` (local frame) at tau = `tau_goal`.
  virtual Eigen::VectorXd straight_line(const Vec3& goal, double tau_goal = 1.0) const = 0;

  /// Indices of the parameters that a coefficient-smoothness term penalises (for polynomials:
  /// every coefficient of order >= 2).
  virtual std::vector<int> regularised_parameters() const = 0;

  /// Coefficients per axis, highest order first, ending with the fixed constant term; the form
  /// written to result files.
  virtual std::vector<std::vector<double>> coefficients(const Eigen::VectorXd& parameters) const = 0;

  /// Everything at once; the default calls derivative() four times.
  virtual TrajectoryPoint point(const Eigen::VectorXd& parameters, double tau) const {
    return {derivative(parameters, tau, 0), derivative(parameters, tau, 1),
            derivative(parameters, tau, 2), derivative(parameters, tau, 3)};
  }
};

}  // namespace c3to
