#include "warm_start.hpp"

#include <Eigen/QR>

#include <algorithm>

namespace c3to::planner {

std::vector<Vec3> remaining_positions(Trajectory& trajectory, const PlanResult& previous, double elapsed_s, int count) {
  std::vector<Vec3> points;
  const double T = previous.duration_s;
  if (!(T > 0.0) || previous.parameters.size() == 0 || count < 2) return points;
  trajectory.set_start(previous.trajectory_start);
  if (previous.parameters.size() != trajectory.num_parameters()) return points;
  const double tau0 = std::clamp(elapsed_s / T, 0.0, 1.0);
  for (int k = 0; k < count; ++k) {
    const double tau = tau0 + (1.0 - tau0) * k / (count - 1);
    points.push_back(previous.start + trajectory.derivative(previous.parameters, tau, 0));
  }
  return points;
}

bool fit_route(const Trajectory& trajectory, const std::vector<Vec3>& route, const Vec3& goal, Eigen::VectorXd& x) {
  // The targets: the route, then the goal; taus by cumulative chord length from the origin.
  std::vector<Vec3> targets(route);
  targets.push_back(goal);
  std::vector<double> taus(targets.size());
  double length = 0.0;
  Vec3 previous = Vec3::Zero();
  for (std::size_t i = 0; i < targets.size(); ++i) {
    length += (targets[i] - previous).norm();
    taus[i] = length;
    previous = targets[i];
  }
  if (!(length > 1e-9)) return false;
  for (double& tau : taus) tau /= length;
  taus.back() = 1.0;

  const int n = trajectory.num_parameters();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  const auto rows = static_cast<Eigen::Index>(3 * targets.size());
  Eigen::MatrixXd A(rows, n);
  Eigen::VectorXd b(rows);
  Eigen::Matrix3Xd jacobian;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    // The goal weighs as much as the whole route: the stages then need few steps to meet it.
    const double weight = i + 1 == targets.size() ? std::sqrt(static_cast<double>(targets.size())) : 1.0;
    const Vec3 offset = trajectory.derivative(zero, taus[i], 0, &jacobian);
    const auto row = static_cast<Eigen::Index>(3 * i);
    A.middleRows<3>(row) = weight * jacobian;
    b.segment<3>(row) = weight * (targets[i] - offset);
  }
  const Eigen::VectorXd solution = A.colPivHouseholderQr().solve(b);
  if (!solution.allFinite()) return false;
  x = solution;
  return true;
}

}  // namespace c3to::planner
