// ceres: solves a c3to Problem with Ceres Solver's nonlinear least squares.
//
// One ceres::CostFunction per objective block (one per cost term), all on the single parameter
// block x, with analytic Jacobians from the terms. An EvaluationCallback calls
// Problem::prepare(x) before Ceres evaluates a new point, so each evaluation makes exactly one
// batched field query however many terms read the field. Ceres reports 1/2 sum r^2; the summary
// converts to c3to's convention (sum r^2). Constraint terms are rejected: Ceres solves
// unconstrained least squares (use the nlopt solver for constraints).

#include "ceres_options.hpp"

#include <c3to/error.hpp>
#include <c3to/optimizer.hpp>
#include <c3to/plugin.hpp>

#include <ceres/ceres.h>

#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>

namespace {

/// The shared state of one solve: the c3to problem and the parameter memory Ceres moves.
struct Shared {
  c3to::Problem* problem = nullptr;
  Eigen::VectorXd x;
  bool prepared_ok = true;
  int evaluations = 0;  // new points prepared during the solve
};

class PrepareCallback final : public ceres::EvaluationCallback {
 public:
  explicit PrepareCallback(Shared& shared) : shared_(shared) {}
  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override {
    // Ceres also calls this for a point it evaluated before when it now wants Jacobians; the
    // problem caches, so only a real change (point or gradients) queries the field.
    shared_.prepared_ok = shared_.problem->prepare(shared_.x, evaluate_jacobians);
    if (new_evaluation_point) ++shared_.evaluations;
  }

 private:
  Shared& shared_;
};

class BlockCost final : public ceres::CostFunction {
 public:
  BlockCost(Shared& shared, int block, int residuals, int parameters) : shared_(shared), block_(block) {
    set_num_residuals(residuals);
    mutable_parameter_block_sizes()->assign(1, parameters);
  }

  bool Evaluate(double const* const* /*parameters*/, double* residuals, double** jacobians) const override {
    // With an EvaluationCallback Ceres evaluates at the user memory of the parameter block,
    // shared_.x, fixed from PrepareForEvaluation() until the next one; the callback prepared it.
    // Returning false (rather than non-finite values) makes Ceres reject the point quietly: it
    // prints a 60-line glog dump for non-finite residuals it finds itself.
    if (!shared_.prepared_ok) return false;
    const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    Eigen::Map<Eigen::VectorXd> r(residuals, num_residuals());
    shared_.problem->evaluate_block(block_, shared_.x, r, want_jacobian ? &jacobian_ : nullptr);
    if (!r.allFinite() || (want_jacobian && !jacobian_.allFinite())) return false;
    if (want_jacobian) {
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          jacobians[0], num_residuals(), parameter_block_sizes()[0]) = jacobian_;
    }
    return true;
  }

 private:
  Shared& shared_;
  int block_;
  mutable Eigen::MatrixXd jacobian_;
};

/// Ends the solve at the first iteration after the problem met a non-finite value: that is a
/// failure of the stage, not a step for the trust region to shrink from.
class NonFiniteAbort final : public ceres::IterationCallback {
 public:
  explicit NonFiniteAbort(Shared& shared) : shared_(shared) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return shared_.problem->non_finite() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

 private:
  Shared& shared_;
};

/// Ceres logs through glog, which writes every message raw to stderr until the program calls
/// InitGoogleLogging() (c3to's tools do not; a host that does keeps its own glog settings). Even
/// with logging_type SILENT, Ceres logs a failed solve at ERROR ("Terminating: Residual and
/// Jacobian evaluation failed."), which the stage's summary already carries and c3to reports
/// as the stage's termination and message: so everything below FATAL is dropped then.
void quiet_glog() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!google::IsGoogleLoggingInitialized()) FLAGS_minloglevel = google::GLOG_FATAL;
  });
}

class CeresSolver final : public c3to::Optimizer {
 public:
  static void declare(c3to::ParamSchema& s) { c3to_ceres::ceres_options().declare(s); }

  explicit CeresSolver(const c3to::Params& p) {
    using namespace ceres;
    const c3to_ceres::CeresOptions o = c3to_ceres::ceres_options().read(p);
    options_.minimizer_type = o.minimizer;
    options_.trust_region_strategy_type = o.trust_region_strategy;
    options_.linear_solver_type = o.linear_solver;
    options_.line_search_direction_type = o.line_search_direction;
    options_.max_num_iterations = static_cast<int>(o.max_iterations);
    options_.function_tolerance = o.function_tolerance;
    options_.gradient_tolerance = o.gradient_tolerance;
    options_.parameter_tolerance = o.parameter_tolerance;
    if (o.max_time_s > 0.0) options_.max_solver_time_in_seconds = o.max_time_s;
    options_.num_threads = static_cast<int>(o.num_threads);
    options_.logging_type = SILENT;
    options_.minimizer_progress_to_stdout = false;
    options_.callbacks.push_back(&abort_);
    quiet_glog();
    std::string error;
    if (!options_.IsValid(&error)) throw c3to::Error(p.origin() + ": ceres rejects these options: " + error);

    name_ = "ceres/" + (options_.minimizer_type == TRUST_REGION ? p.text("trust_region_strategy")
                                                                : "line_search_" + p.text("line_search_direction"));
  }

  c3to::SolveSummary solve(c3to::Problem& problem, Eigen::VectorXd& parameters) override {
    const auto begin = std::chrono::steady_clock::now();
    if (problem.num_constraints() > 0) {
      throw c3to::Error("ceres: the stage has " + std::to_string(problem.num_constraints()) +
                        " constraint rows (a cost term with 'constraint: true'); Ceres solves unconstrained least "
                        "squares: make the term a weighted cost or use a solver with constraints (nlopt)");
    }
    if (parameters.size() != problem.num_parameters()) {
      throw c3to::Error("ceres: " + std::to_string(parameters.size()) + " parameters given, the problem has " +
                        std::to_string(problem.num_parameters()));
    }
    shared_.problem = &problem;
    shared_.x = parameters;
    shared_.prepared_ok = true;
    shared_.evaluations = 0;
    rebuild_if_needed(problem);

    c3to::SolveSummary out;
    out.solver = name_;
    if (ceres_problem_->NumResidualBlocks() == 0) {
      out.termination = "no_residuals";
      out.message = "the stage has no residuals; parameters unchanged";
      out.converged = true;
      return out;
    }
    ceres::Solver::Summary summary;
    ceres::Solve(options_, ceres_problem_.get(), &summary);
    parameters = shared_.x;

    out.iterations = std::max(0, static_cast<int>(summary.iterations.size()) - 1);  // [0] is the start
    out.evaluations = shared_.evaluations;
    // Ceres leaves a cost it could not evaluate at -1: c3to says NaN, never a negative sum of squares.
    out.cost_initial = summary.initial_cost >= 0.0 ? 2.0 * summary.initial_cost : std::nan("");
    out.cost_final = summary.final_cost >= 0.0 ? 2.0 * summary.final_cost : std::nan("");
    out.converged = summary.termination_type == ceres::CONVERGENCE;
    out.termination = problem.non_finite() ? "non_finite" : termination(summary);
    out.message = summary.message;
    out.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
    return out;
  }

 private:
  /// The ceres::Problem is kept while the block structure stays the same (the usual case when
  /// one planner replans), which saves rebuilding it on every solve.
  void rebuild_if_needed(c3to::Problem& problem) {
    std::vector<int> sizes;
    sizes.reserve(static_cast<std::size_t>(problem.num_blocks()) + 1);
    sizes.push_back(problem.num_parameters());
    for (int b = 0; b < problem.num_blocks(); ++b) sizes.push_back(problem.block_size(b));
    if (ceres_problem_ && sizes == structure_) return;
    structure_ = sizes;
    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    po.evaluation_callback = &callback_;
    ceres_problem_ = std::make_unique<ceres::Problem>(po);
    costs_.clear();
    shared_.x.conservativeResize(problem.num_parameters());
    ceres_problem_->AddParameterBlock(shared_.x.data(), problem.num_parameters());
    for (int b = 0; b < problem.num_blocks(); ++b) {
      if (problem.block_size(b) == 0) continue;
      costs_.push_back(std::make_unique<BlockCost>(shared_, b, problem.block_size(b), problem.num_parameters()));
      ceres_problem_->AddResidualBlock(costs_.back().get(), nullptr, shared_.x.data());
    }
  }

  /// c3to's termination word from Ceres's TerminationType and the summary's numbers, never from
  /// its message text. Ceres does not record which tolerance ended a converged solve (it stops
  /// before recording the last candidate step), so that is "convergence"; the message has the
  /// detail in Ceres's words.
  std::string termination(const ceres::Solver::Summary& s) const {
    switch (s.termination_type) {
      case ceres::CONVERGENCE: return "convergence";
      case ceres::NO_CONVERGENCE:
        // Iteration 0 is the start point: a full run records max_num_iterations + 1 entries.
        return static_cast<int>(s.iterations.size()) - 1 >= options_.max_num_iterations ? "max_iterations"
                                                                                          : "max_time";
      case ceres::USER_SUCCESS: return "user_success";
      case ceres::USER_FAILURE: return "user_failure";
      case ceres::FAILURE: return "failure";
    }
    return "unknown";
  }

  ceres::Solver::Options options_;
  std::string name_;
  Shared shared_;
  PrepareCallback callback_{shared_};
  NonFiniteAbort abort_{shared_};
  std::vector<std::unique_ptr<BlockCost>> costs_;  // outlives ceres_problem_, which points to them
  std::unique_ptr<ceres::Problem> ceres_problem_;
  std::vector<int> structure_;
};

}  // namespace

C3TO_PLUGIN("ceres_solver",
            c3to::make_class<c3to::Optimizer, CeresSolver>(
                "ceres", "Ceres Solver nonlinear least squares (LM, dogleg or line search), one batched field query per evaluation"))
