#pragma once
// The optimisation problem as solvers see it, and the solver interface.

#include "c3to/interface_kind.hpp"

#include <Eigen/Core>

#include <string>

namespace c3to {

/// A weighted sum of squared residual blocks (one block per cost term), optionally with
/// equality constraints h(x) = 0 (terms marked `constraint: true` in the pipeline).
/// Implemented by the framework; solver plugins only call it.
///
/// Evaluation protocol: prepare(x) once per new point (this makes the single batched field
/// query), then any evaluate_block() calls at that x. evaluate() does both for all blocks.
class Problem {
 public:
  virtual ~Problem() = default;

  virtual int num_parameters() const = 0;
  /// Objective blocks, each one term's weighted residuals.
  virtual int num_blocks() const = 0;
  virtual int block_size(int block) const = 0;
  virtual const std::string& block_name(int block) const = 0;
  virtual int num_residuals() const = 0;
  /// Rows of h(x) = 0; zero when the stage has no constraint term.
  virtual int num_constraints() const = 0;

  /// Queries the field for every term at `x`; returns false when the field returned a
  /// non-finite value there.
  virtual bool prepare(const Eigen::VectorXd& x, bool with_jacobians) = 0;
  /// Weighted residuals of one block (and Jacobian, block_size x num_parameters) at the prepared x.
  virtual void evaluate_block(int block, const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> residuals,
                              Eigen::MatrixXd* jacobian) = 0;

  /// All residuals (num_residuals) and optionally the stacked Jacobian. Returns false on a
  /// non-finite result.
  virtual bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* residuals, Eigen::MatrixXd* jacobian) = 0;
  /// h(x) and optionally its Jacobian (num_constraints x num_parameters).
  virtual bool evaluate_constraints(const Eigen::VectorXd& x, Eigen::VectorXd* values,
                                    Eigen::MatrixXd* jacobian) = 0;
  /// cost(x) = ||residuals||^2 and optionally its gradient 2 J^T r. Returns NaN on failure.
  virtual double cost(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) = 0;

  /// True once any evaluation since the stage began produced a non-finite field value, residual,
  /// Jacobian or sum of squares. Solvers stop the solve as soon as they see it: a non-finite cost
  /// is a failure of the stage (the planner reports `non_finite`, naming the term), not a step
  /// to shrink. Default false, for problems that do not track it.
  virtual bool non_finite() const { return false; }
};

/// What a solve did. Costs follow the c3to convention (sum of weighted squared residuals).
struct SolveSummary {
  std::string solver;           ///< e.g. "ceres/levenberg_marquardt", "nlopt/LD_SLSQP"
  int iterations = 0;
  int evaluations = 0;          ///< objective evaluations (each one batched field query)
  double cost_initial = 0.0;    ///< >= 0, or NaN when it could not be evaluated (never negative)
  double cost_final = 0.0;      ///< >= 0, or NaN when it could not be evaluated (never negative)
  double constraint_violation = 0.0;  ///< max |h(x)| at the result; 0 without constraints
  bool converged = false;       ///< a convergence criterion was met (not a limit)
  /// Why the solve ended: "function_tolerance", "gradient_tolerance", "parameter_tolerance",
  /// "max_iterations", "max_time", "non_finite" (Problem::non_finite() was set), "failure", ...
  std::string termination;
  std::string message;          ///< the solver's own words
  double time_ms = 0.0;
};

/// A solver instance is configured from its parameters at creation; solve() may be called many
/// times, not concurrently.
class Optimizer {
 public:
  virtual ~Optimizer() = default;
  /// Minimises `problem` starting from `parameters`, which holds the result on return (the
  /// best point found, also when the solver fails). Throws c3to::Error when the problem needs
  /// something this solver cannot do (e.g. constraints on an unconstrained solver).
  virtual SolveSummary solve(Problem& problem, Eigen::VectorXd& parameters) = 0;
};

template <> struct InterfaceKind<Optimizer> { static constexpr const char* value = "solver"; };

}  // namespace c3to
