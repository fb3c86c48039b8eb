#pragma once
// Small analytic inputs for the planner's units (start_goal, time_scale, detour, validation,
// verdict, sampling): a field of spheres with unknown space beyond a plane, a quadratic
// trajectory with exact derivatives, and the PlanCall around them.

#include "planner/plan_call.hpp"

#include <c3to/distance_field.hpp>
#include <c3to/trajectory.hpp>

#include <limits>
#include <memory>
#include <vector>

namespace c3to::unit {

struct Sphere {
  Vec3 centre;
  double radius;
};

/// Distance to the nearest sphere (100 m with none), its gradient; status kUnknown where
/// x > unknown_beyond_x, kOutside beyond +-50 m.
class SpheresField final : public DistanceField {
 public:
  explicit SpheresField(std::vector<Sphere> spheres,
                        double unknown_beyond_x = std::numeric_limits<double>::infinity())
      : spheres_(std::move(spheres)), unknown_beyond_x_(unknown_beyond_x) {}
  Aabb bounds() const override { return Aabb{Vec3::Constant(-50.0), Vec3::Constant(50.0)}; }
  std::uint64_t revision() const override { return 1; }
  std::string describe() const override { return "spheres"; }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    for (Eigen::Index k = 0; k < points.cols(); ++k) {
      const Vec3 p = points.col(k);
      double d = 100.0;
      Vec3 g = Vec3::Zero();
      for (const Sphere& s : spheres_) {
        const double ds = (p - s.centre).norm() - s.radius;
        if (ds < d) {
          d = ds;
          g = (p - s.centre).normalized();
        }
      }
      out.distance[k] = d;
      if (with_gradients) out.gradient.col(k) = g;
      const auto i = static_cast<std::size_t>(k);
      out.status[i] = !bounds().contains(p) ? PointStatus::kOutside
                      : p.x() > unknown_beyond_x_ ? PointStatus::kUnknown
                                                  : PointStatus::kObserved;
    }
  }

 private:
  std::vector<Sphere> spheres_;
  double unknown_beyond_x_;
};

/// p(tau) = tau a + tau^2 b, parameters (a, b): a straight line when b = 0 (speed |a| / T),
/// acceleration 2 b / T^2. Free start only.
class QuadraticTrajectory final : public Trajectory {
 public:
  int num_parameters() const override { return 6; }
  Vec3 derivative(const Eigen::VectorXd& x, double tau, int order, Eigen::Matrix3Xd* jacobian) const override {
    const Vec3 a = x.head<3>(), b = x.tail<3>();
    const double ca = order == 0 ? tau : order == 1 ? 1.0 : 0.0;
    const double cb = order == 0 ? tau * tau : order == 1 ? 2.0 * tau : order == 2 ? 2.0 : 0.0;
    if (jacobian) {
      jacobian->setZero(3, 6);
      jacobian->leftCols<3>() = ca * Eigen::Matrix3d::Identity();
      jacobian->rightCols<3>() = cb * Eigen::Matrix3d::Identity();
    }
    return ca * a + cb * b;
  }
  Eigen::VectorXd straight_line(const Vec3& goal, double tau_goal) const override {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
    x.head<3>() = goal / tau_goal;
    return x;
  }
  std::vector<int> regularised_parameters() const override { return {3, 4, 5}; }
  std::vector<std::vector<double>> coefficients(const Eigen::VectorXd& x) const override {
    return {{x[3], x[0], 0.0}, {x[4], x[1], 0.0}, {x[5], x[2], 0.0}};
  }
  std::unique_ptr<Trajectory> clone() const override { return std::make_unique<QuadraticTrajectory>(*this); }
};

/// Parameters of QuadraticTrajectory.
inline Eigen::VectorXd quadratic(const Vec3& a, const Vec3& b = Vec3::Zero()) {
  Eigen::VectorXd x(6);
  x << a, b;
  return x;
}

/// A PlanCall from a standing start along `path` on `field`, writing to `result`.
struct Call {
  Call(const Vec3& start, std::vector<Vec3> waypoints, const DistanceField& field)
      : path{std::move(waypoints)}, state{start, Vec3::Zero(), Vec3::Zero()}, call{state.position, path, field, result,
                                                                                  state, false, warm, nullptr, false} {
    result.start = start;
  }
  GlobalPath path;
  VehicleState state;
  WarmStart warm;
  PlanResult result;
  planner::PlanCall call;
};

}  // namespace c3to::unit
