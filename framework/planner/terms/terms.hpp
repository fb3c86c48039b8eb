#pragma once
// The built-in cost terms (see c3to/builtin.hpp for the list). Each class has the plugin-class
// shape: a constructor from Params and a static declare(ParamSchema&).
//
// Terms keep scratch buffers for their trajectory Jacobians, so that evaluations allocate
// nothing: one term object is evaluated by one thread at a time.

#include "c3to/cost_term.hpp"
#include "c3to/params.hpp"
#include "planner/arc_length.hpp"
#include "quadrature.hpp"

#include <vector>

namespace c3to::terms {

/// f01: the trajectory passes the in-window waypoints at their chord-length taus.
class WaypointFit final : public CostTerm {
 public:
  static void declare(ParamSchema& schema);
  explicit WaypointFit(const Params& params);
  void setup(const PlanningContext& context) override;
  int num_residuals() const override { return 3 * static_cast<int>(waypoints_.size()); }
  void evaluate(const Eigen::VectorXd& x, const FieldView& field, Eigen::Ref<Eigen::VectorXd> r,
                Eigen::MatrixXd* jacobian) const override;

 private:
  const Trajectory* trajectory_ = nullptr;
  std::vector<Vec3> waypoints_;
  std::vector<double> taus_;
  mutable Eigen::Matrix3Xd scratch_;
};

/// f02 / f13: the regularised parameters themselves (for polynomials, orders >= 2).
class CoefficientSmoothness final : public CostTerm {
 public:
  static void declare(ParamSchema& schema);
  explicit CoefficientSmoothness(const Params& params);
  void setup(const PlanningContext& context) override;
  int num_residuals() const override { return static_cast<int>(indices_.size()); }
  void evaluate(const Eigen::VectorXd& x, const FieldView& field, Eigen::Ref<Eigen::VectorXd> r,
                Eigen::MatrixXd* jacobian) const override;

 private:
  bool l1_ = false;       // norm: l1 (smoothed, see declare) instead of l2
  double epsilon_ = 1e-3;
  std::vector<int> indices_;
};

/// f11: squared chords over `samples` equal subdivisions, or sqrt of the true arc length.
class PathLength final : public CostTerm {
 public:
  static void declare(ParamSchema& schema);
  explicit PathLength(const Params& params);
  void setup(const PlanningContext& context) override;
  int num_residuals() const override { return arc_length_ ? 1 : 3 * samples_; }
  void evaluate(const Eigen::VectorXd& x, const FieldView& field, Eigen::Ref<Eigen::VectorXd> r,
                Eigen::MatrixXd* jacobian) const override;

 private:
  int samples_;
  bool arc_length_;
  Quadrature quadrature_;
  const Trajectory* trajectory_ = nullptr;
  mutable Eigen::Matrix3Xd scratch_, previous_;
};

/// f12: exponential barrier on the field distance at tau_j = j/n, j = 1..n-1, or (`spacing` > 0)
/// at interior points spaced by arc length along the solve's initial trajectory.
class EsdfBarrier final : public CostTerm {
 public:
  static void declare(ParamSchema& schema);
  explicit EsdfBarrier(const Params& params);
  void setup(const PlanningContext& context) override;
  int num_residuals() const override { return static_cast<int>(taus_.size()); }
  int num_field_points() const override { return static_cast<int>(taus_.size()); }
  void field_points(const Eigen::VectorXd& x, Eigen::Ref<Points> points) const override;
  void evaluate(const Eigen::VectorXd& x, const FieldView& field, Eigen::Ref<Eigen::VectorXd> r,
                Eigen::MatrixXd* jacobian) const override;
  /// The taus of the current solve (fixed from setup() on, so the cost is smooth in x).
  const std::vector<double>& taus() const { return taus_; }

 private:
  double alpha_, sigma_, spacing_;
  int samples_, max_samples_;
  std::vector<double> taus_;
  planner::ArcLengthTable table_;
  const Trajectory* trajectory_ = nullptr;
  mutable Eigen::Matrix3Xd scratch_;
};

/// f14: the end of the trajectory at the local goal.
class GoalTerm final : public CostTerm {
 public:
  static void declare(ParamSchema& schema);
  explicit GoalTerm(const Params& params);
  void setup(const PlanningContext& context) override;
  int num_residuals() const override { return 3; }
  void evaluate(const Eigen::VectorXd& x, const FieldView& field, Eigen::Ref<Eigen::VectorXd> r,
                Eigen::MatrixXd* jacobian) const override;

 private:
  const Trajectory* trajectory_ = nullptr;
  Vec3 goal_ = Vec3::Zero();
  mutable Eigen::Matrix3Xd scratch_;
};

/// Velocity and acceleration limits for the plan's time scale t = tau * T (PlanningContext::duration): hinge residuals
/// max(0, |p'(tau)| / T - v_max) and max(0, |p''(tau)| / T^2 - a_max) at `samples` taus.
class DynamicLimits final : public CostTerm {
 public:
  static void declare(ParamSchema& schema);
  explicit DynamicLimits(const Params& params);
  void setup(const PlanningContext& context) override;
  int num_residuals() const override { return 2 * samples_; }
  void evaluate(const Eigen::VectorXd& x, const FieldView& field, Eigen::Ref<Eigen::VectorXd> r,
                Eigen::MatrixXd* jacobian) const override;
  double duration() const { return duration_; }

 private:
  double v_max_, a_max_;
  int samples_;
  double duration_ = 1.0;
  const Trajectory* trajectory_ = nullptr;
  mutable Eigen::Matrix3Xd scratch_;
};

/// Arrive at the final goal at rest: residuals p'(1) / T and p''(1) / T^2 (velocity in m/s and
/// acceleration in m/s^2 at the end) when PlanningContext::goal_is_final, none otherwise. Without
/// it the last plans of a flight end at the goal with speed, each is flown for one replanning
/// period, and the vehicle can circle the goal.
class RestAtGoal final : public CostTerm {
 public:
  static void declare(ParamSchema& schema);
  explicit RestAtGoal(const Params& params);
  void setup(const PlanningContext& context) override;
  int num_residuals() const override { return active_ ? 6 : 0; }
  void evaluate(const Eigen::VectorXd& x, const FieldView& field, Eigen::Ref<Eigen::VectorXd> r,
                Eigen::MatrixXd* jacobian) const override;

 private:
  bool active_ = false;
  double duration_ = 1.0;
  const Trajectory* trajectory_ = nullptr;
  mutable Eigen::Matrix3Xd scratch_;
};

/// The jerk integral over tau in [0, 1], by Gauss-Legendre quadrature (3 nodes are exact for a
/// quintic): residuals sqrt(w_k) p'''(tau_k).
class JerkSmoothness final : public CostTerm {
 public:
  static void declare(ParamSchema& schema);
  explicit JerkSmoothness(const Params& params);
  void setup(const PlanningContext& context) override;
  int num_residuals() const override { return 3 * static_cast<int>(quadrature_.nodes.size()); }
  void evaluate(const Eigen::VectorXd& x, const FieldView& field, Eigen::Ref<Eigen::VectorXd> r,
                Eigen::MatrixXd* jacobian) const override;

 private:
  Quadrature quadrature_;
  const Trajectory* trajectory_ = nullptr;
  mutable Eigen::Matrix3Xd scratch_;
};

}  // namespace c3to::terms
