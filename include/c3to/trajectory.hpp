#pragma once
// The trajectory parameterisation: a parameter vector that the optimiser moves, mapped to a
// curve p(tau), tau in [0, 1], expressed in the local frame whose origin is the start.

#include "c3to/interface_kind.hpp"
#include "c3to/types.hpp"

#include <memory>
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

/// What the curve must honour at tau = 0 besides p(0) = 0, in tau units: for a time scale T
/// (t = tau * T) and a vehicle moving with velocity v and acceleration a,
/// velocity = v * T and acceleration = a * T^2.
struct TrajectoryStart {
  /// false (default): p'(0) and p''(0) are free parameters, as in the paper's single plan from
  /// a standing start (the optimiser chooses the initial velocity). true: both are fixed to the
  /// values below and are no longer parameters, so consecutive plans join with continuous
  /// velocity and acceleration.
  bool fixed = false;
  Vec3 velocity = Vec3::Zero();      ///< dp/dtau at tau = 0 (used when fixed)
  Vec3 acceleration = Vec3::Zero();  ///< d2p/dtau2 at tau = 0 (used when fixed)
};

/// Mapping parameters -> curve. The start of the curve is fixed at the local origin
/// (p(0) = 0): a planner expresses goals and waypoints relative to the start. The only state is
/// the start constraint (set_start), which may change num_parameters(); the owner sets it before
/// each solve, so one object serves one planner.
class Trajectory {
 public:
  virtual ~Trajectory() = default;

  /// Sets the start constraint for the following calls, once check_start() accepted it (a
  /// refused constraint throws c3to::Error and leaves the last one set).
  void set_start(const TrajectoryStart& start);
  /// The constraint last set (default: free).
  const TrajectoryStart& start() const { return start_; }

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

  /// A copy of this object with its start constraint. A plan result keeps one, shared and never
  /// changed, to sample itself after the planner has moved on (PlanResult::sample): the const
  /// members of an object nobody changes must be safe to call from several threads at once.
  virtual std::unique_ptr<Trajectory> clone() const = 0;

  /// Everything at once; the default calls derivative() four times.
  virtual TrajectoryPoint point(const Eigen::VectorXd& parameters, double tau) const {
    return {derivative(parameters, tau, 0), derivative(parameters, tau, 1),
            derivative(parameters, tau, 2), derivative(parameters, tau, 3)};
  }

 protected:
  /// Throws c3to::Error when this parameterisation cannot honour `start`. The default, for
  /// parameterisations that cannot fix their start derivatives, refuses `start.fixed`.
  virtual void check_start(const TrajectoryStart& start) const;

 private:
  TrajectoryStart start_;  // set only through set_start(), so it is always a checked constraint
};

template <> struct InterfaceKind<Trajectory> { static constexpr const char* value = "trajectory"; };

}  // namespace c3to
