#pragma once
// The framework's Problem: one optimisation stage built from weighted cost terms. Private to
// c3to_core (the planner builds one per stage); solvers see it as a c3to::Problem (optimizer.hpp).
//
//   cost(x) = sum over objective terms t of  weight_t * || r_t(x) ||^2     (no factor 1/2)
//   h(x)    = the stacked residuals of the constraint terms (weight ignored), to be = 0
//
// prepare(x) gathers the field points of every term (objective and constraint) into one Points
// matrix, moves them from the local frame to the world frame (adding the context's origin), and
// makes exactly one batched DistanceField::evaluate call; each term then reads its slice of the
// result. Repeated prepare calls at the same x are free (NLopt asks for the objective and the
// constraints at one point). Buffers are sized in setup(), so evaluations allocate nothing.
// The first non-finite value since setup() (a field sample, a term's residuals or Jacobian) is
// recorded with the term that produced it, and every later evaluation at a non-finite point
// fails: see non_finite_reason().

#include "c3to/cost_term.hpp"
#include "c3to/optimizer.hpp"
#include "c3to/planner.hpp"

#include <memory>
#include <string>
#include <vector>

namespace c3to {

/// One term of a stage as the pipeline configures it.
struct WeightedTerm {
  std::string name;                ///< the term's class name, reported as the block name
  std::unique_ptr<CostTerm> term;
  double weight = 1.0;             ///< > 0; multiplies the squared residuals
  bool constraint = false;         ///< true: the residuals are equality constraints h(x) = 0
};

class StageProblem final : public Problem {
 public:
  explicit StageProblem(std::vector<WeightedTerm> terms);

  /// Sets up every term for one solve on `field` (which must outlive the solve) and sizes the
  /// buffers. Resets the field counters.
  void setup(const PlanningContext& context, const DistanceField& field);

  const FieldQueryStats& field_stats() const { return stats_; }
  const std::vector<WeightedTerm>& terms() const { return terms_; }

  int num_parameters() const override { return num_parameters_; }
  int num_blocks() const override { return static_cast<int>(objective_.size()); }
  int block_size(int block) const override { return sizes_[objective_[block]]; }
  const std::string& block_name(int block) const override { return terms_[objective_[block]].name; }
  int num_residuals() const override { return num_residuals_; }
  int num_constraints() const override { return num_constraints_; }

  bool prepare(const Eigen::VectorXd& x, bool with_jacobians) override;
  void evaluate_block(int block, const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> residuals,
                      Eigen::MatrixXd* jacobian) override;
  bool evaluate(const Eigen::VectorXd& x, Eigen::VectorXd* residuals, Eigen::MatrixXd* jacobian) override;
  bool evaluate_constraints(const Eigen::VectorXd& x, Eigen::VectorXd* values, Eigen::MatrixXd* jacobian) override;
  double cost(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) override;
  bool non_finite() const override { return !non_finite_reason_.empty(); }

  /// Empty while every evaluation since setup() was finite; otherwise what produced the first
  /// non-finite value, naming the term, e.g. "term 'esdf_barrier': non-finite residual".
  const std::string& non_finite_reason() const { return non_finite_reason_; }

 private:
  /// prepare() unless the field samples at x (with gradients when needed) are already there.
  bool ensure_prepared(const Eigen::VectorXd& x, bool with_jacobians);
  /// The terms `indices` stacked into `values` (rows long) and optionally their Jacobian.
  bool stack(const std::vector<int>& indices, int rows, const Eigen::VectorXd& x, Eigen::VectorXd& values,
             Eigen::MatrixXd* jacobian);
  void evaluate_term(int index, const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> residuals,
                     Eigen::MatrixXd* jacobian);
  void record_non_finite(int index, const std::string& what);

  std::vector<WeightedTerm> terms_;
  std::vector<int> objective_, constraints_;  // indices into terms_
  std::vector<int> sizes_, point_offsets_;    // per term
  std::vector<double> root_weights_;
  std::vector<FieldView> views_;
  int num_parameters_ = 0, num_residuals_ = 0, num_constraints_ = 0, num_points_ = 0;

  const DistanceField* field_ = nullptr;
  Vec3 origin_ = Vec3::Zero();
  Points points_;
  FieldSamples samples_;
  Eigen::VectorXd prepared_x_, residuals_, constraint_values_;
  Eigen::MatrixXd jacobian_, block_jacobian_;
  bool prepared_ = false, prepared_with_jacobians_ = false, prepared_ok_ = false;
  FieldQueryStats stats_;
  std::string non_finite_reason_;
};

}  // namespace c3to
