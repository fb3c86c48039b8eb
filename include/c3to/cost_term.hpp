#pragma once
// Cost terms: residual blocks with analytic Jacobians. A stage's objective is
//   cost(x) = sum over terms t of  weight_t * || r_t(x) ||^2
// (no factor 1/2 anywhere in c3to's reported costs). A term that needs the distance field says
// where, so that the problem gathers every field query of one evaluation into a single batched
// DistanceField::evaluate call.

#include "c3to/distance_field.hpp"
#include "c3to/interface_kind.hpp"
#include "c3to/trajectory.hpp"

#include <string>
#include <vector>

namespace c3to {

/// Everything fixed during one solve. Positions are in the local frame (origin = start); the
/// field is queried at `origin_world + p`.
struct PlanningContext {
  const Trajectory* trajectory = nullptr;
  Vec3 origin_world = Vec3::Zero();
  Vec3 goal = Vec3::Zero();            ///< local goal
  std::vector<Vec3> waypoints;         ///< in-window global waypoints after the start, last = goal
  std::vector<double> waypoint_taus;   ///< tau of each waypoint, by chord length, last = 1
  /// Length of the polyline origin -> waypoints (the planner computes it once per plan); 0 when
  /// not filled in, and terms that need it then compute it from `waypoints`.
  double chord_length = 0.0;
  /// The parameters the solve starts from (the planner sets them before each stage's setup),
  /// or null. Terms may size themselves from the initial trajectory (esdf_barrier's `spacing`).
  const Eigen::VectorXd* initial_parameters = nullptr;
  /// The plan's time scale T in seconds (t = tau * T), set once per solve by the planner; terms
  /// that need time units (dynamic_limits) read it here, so every part of a plan uses one T.
  double duration = 1.0;
  /// true when the local goal is the path's last waypoint (the end of the mission), not a point
  /// on the way; set by the planner for each solve. rest_at_goal acts only then.
  bool goal_is_final = false;
};

/// Field samples for one term's points, in the order the term asked for them. `gradient` holds
/// 3 values per point (column-major), or is null when the evaluation needs no Jacobian.
struct FieldView {
  const double* distance = nullptr;
  const double* gradient = nullptr;
  const PointStatus* status = nullptr;
  int count = 0;

  Eigen::Map<const Vec3> gradient_at(int i) const { return Eigen::Map<const Vec3>(gradient + 3 * i); }
};

class CostTerm {
 public:
  virtual ~CostTerm() = default;

  /// Called once per solve, before any other method.
  virtual void setup(const PlanningContext& context) = 0;
  /// Residuals of this term for the current context.
  virtual int num_residuals() const = 0;
  /// Number of field points this term needs (0: the term does not read the field).
  virtual int num_field_points() const { return 0; }
  /// The points (local frame), one per column of `points` (sized 3 x num_field_points()).
  virtual void field_points(const Eigen::VectorXd& /*parameters*/, Eigen::Ref<Points> /*points*/) const {}
  /// Unweighted residuals (sized num_residuals()) and, when `jacobian` is non-null, their
  /// derivative (sized num_residuals() x num_parameters()).
  virtual void evaluate(const Eigen::VectorXd& parameters, const FieldView& field,
                        Eigen::Ref<Eigen::VectorXd> residuals, Eigen::MatrixXd* jacobian) const = 0;
};

template <> struct InterfaceKind<CostTerm> { static constexpr const char* value = "cost_term"; };

}  // namespace c3to
