// nlopt_solver: the c3to Problem through NLopt's C++ API. The objective is Problem::cost (its
// gradient from the same analytic terms), equality constraints are Problem::evaluate_constraints
// through add_equality_mconstraint. Nothing NLopt throws leaves solve(): every stop becomes a
// SolveSummary, and the parameters hold the best point evaluated.

#include "algorithms.hpp"
#include "best_point.hpp"
#include "nlopt_options.hpp"
#include "termination.hpp"

#include <c3to/error.hpp>
#include <c3to/optimizer.hpp>
#include <c3to/plugin.hpp>

#include <nlopt.hpp>

#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

namespace {

using c3to_nlopt::Algorithm;
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// One solve's callbacks and bookkeeping, handed to NLopt as the callbacks' data pointer.
class Run {
 public:
  Run(c3to::Problem& problem, nlopt::opt& opt, const Eigen::VectorXd& x0, int max_evaluations,
      double constraint_tolerance)
      : problem_(problem),
        opt_(opt),
        x0_(x0),
        max_evaluations_(max_evaluations),
        x_(x0.size()),
        gradient_(x0.size()),
        best_(static_cast<int>(x0.size()), problem.num_constraints() > 0, constraint_tolerance) {}

  static double objective(unsigned n, const double* x, double* grad, void* self) {
    return static_cast<Run*>(self)->cost(n, x, grad);
  }
  static void constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* self) {
    static_cast<Run*>(self)->constraint_values(m, result, n, x, grad);
  }

  int evaluations() const { return evaluations_; }
  const std::optional<double>& cost_initial() const { return cost_initial_; }
  /// Why the run was stopped from inside a callback; empty when it was not.
  const std::string& failure() const { return failure_; }
  const c3to_nlopt::BestPoint& best() const { return best_; }
  /// True when an algorithm asked for more evaluations than max_iterations and was stopped.
  bool budget_exhausted() const { return budget_exhausted_; }

  /// Makes NLopt's converged answer of a constrained run the result when it is feasible. The
  /// best-point rule (lowest cost within constraint_tolerance) can prefer an earlier point that
  /// spends the tolerance as slack; the converged answer is the more accurate one. Not used after
  /// a limit: COBYLA then returns its last point, not its best (stevengj/nlopt#57). Costs one
  /// more evaluation when the answer is not the tracked best.
  void adopt_converged(const double* x, double constraint_tolerance) {
    const Eigen::Index n = x_.size();
    if (best_.found() && std::equal(x, x + n, best_.x().data())) return;
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    ++evaluations_;
    try {
      const double f = problem_.cost(x_, nullptr);
      if (!std::isfinite(f) || !problem_.evaluate_constraints(x_, &h_, nullptr) || !h_.allFinite()) return;
      const double violation = h_.cwiseAbs().maxCoeff();
      if (violation <= constraint_tolerance) best_.replace(x, f, violation);
    } catch (const std::exception&) {
      // Keep the tracked best: it was evaluated without failure.
    }
  }

 private:
  double cost(unsigned n, const double* x, double* grad) {
    if (!failure_.empty() || budget_exhausted_) return HUGE_VAL;
    // Some algorithms (LD_LBFGS's line search) check maxeval only between iterations; the limit
    // bounds field queries, so it is enforced here.
    if (evaluations_ >= max_evaluations_) {
      budget_exhausted_ = true;
      opt_.force_stop();
      return HUGE_VAL;
    }
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    const int evaluation = ++evaluations_;
    double f = 0.0;
    try {
      f = problem_.cost(x_, grad != nullptr ? &gradient_ : nullptr);
    } catch (const std::exception& e) {
      return stop("the problem failed at evaluation " + std::to_string(evaluation) + ": " + e.what());
    }
    if (evaluation == 1 && x_ == x0_) cost_initial_ = f;
    if (!std::isfinite(f)) {
      return stop("the problem returned a non-finite cost at evaluation " + std::to_string(evaluation));
    }
    if (grad != nullptr) {
      if (gradient_.size() != x_.size() || !gradient_.allFinite()) {
        return stop("the problem returned a non-finite or mis-sized gradient at evaluation " +
                    std::to_string(evaluation));
      }
      Eigen::Map<Eigen::VectorXd>(grad, n) = gradient_;
    }
    best_.record_cost(x, f);
    return f;
  }

  void constraint_values(unsigned m, double* result, unsigned n, const double* x, double* grad) {
    Eigen::Map<Eigen::VectorXd> out(result, m);
    out.setConstant(HUGE_VAL);
    if (!failure_.empty() || budget_exhausted_) return;
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    bool ok = false;
    try {
      ok = problem_.evaluate_constraints(x_, &h_, grad != nullptr ? &jacobian_ : nullptr);
    } catch (const std::exception& e) {
      stop(std::string("the problem's constraints failed: ") + e.what());
      return;
    }
    const bool sizes_ok = h_.size() == static_cast<Eigen::Index>(m) &&
                          (grad == nullptr || (jacobian_.rows() == h_.size() && jacobian_.cols() == x_.size()));
    if (!ok || !sizes_ok || !h_.allFinite() || (grad != nullptr && !jacobian_.allFinite())) {
      stop("the problem returned non-finite or mis-sized constraint values after evaluation " +
           std::to_string(evaluations_));
      return;
    }
    out = h_;
    if (grad != nullptr) Eigen::Map<RowMajorMatrix>(grad, m, n) = jacobian_;
    best_.record_violation(x, h_.cwiseAbs().maxCoeff());
  }

  /// Records why, asks NLopt to stop (optimize() then throws nlopt::forced_stop) and gives NLopt a
  /// value it cannot mistake for progress.
  double stop(std::string why) {
    failure_ = std::move(why);
    opt_.force_stop();
    return HUGE_VAL;
  }

  c3to::Problem& problem_;
  nlopt::opt& opt_;
  const Eigen::VectorXd& x0_;
  const int max_evaluations_;
  Eigen::VectorXd x_;
  Eigen::VectorXd gradient_;
  Eigen::VectorXd h_;
  Eigen::MatrixXd jacobian_;
  int evaluations_ = 0;
  std::optional<double> cost_initial_;
  std::string failure_;
  bool budget_exhausted_ = false;
  c3to_nlopt::BestPoint best_;
};

class NloptSolver final : public c3to::Optimizer {
 public:
  static void declare(c3to::ParamSchema& s) { c3to_nlopt::nlopt_options().declare(s); }

  explicit NloptSolver(const c3to::Params& p)
      : options_(c3to_nlopt::nlopt_options().read(p)), algorithm_(c3to_nlopt::find_algorithm(options_.algorithm)) {}

  c3to::SolveSummary solve(c3to::Problem& problem, Eigen::VectorXd& parameters) override {
    const auto start = std::chrono::steady_clock::now();
    check_problem(problem, parameters);
    const int n = problem.num_parameters();
    const int m = problem.num_constraints();

    c3to::SolveSummary summary;
    summary.solver = std::string("nlopt/") + algorithm_.name;
    const Eigen::VectorXd x0 = parameters;
    std::optional<nlopt::result> code;
    std::string nlopt_message;
    nlopt::opt opt(algorithm_.id, static_cast<unsigned>(n));
    Run run(problem, opt, x0, max_evaluations(), options_.constraint_tolerance);
    std::vector<double> x(x0.data(), x0.data() + n);
    try {
      configure(opt, run, m);
      double f = 0.0;
      code = opt.optimize(x, f);
    } catch (const nlopt::roundoff_limited&) {
      code = nlopt::ROUNDOFF_LIMITED;
    } catch (const nlopt::forced_stop&) {
      code = nlopt::FORCED_STOP;
    } catch (const std::invalid_argument& e) {
      code = nlopt::INVALID_ARGS;
      nlopt_message = e.what();
    } catch (const std::bad_alloc&) {
      code = nlopt::OUT_OF_MEMORY;
    } catch (const std::exception& e) {
      code = nlopt::FAILURE;
      nlopt_message = e.what();
    }

    // After a stop from a callback some algorithms report FAILURE rather than FORCED_STOP.
    if (run.budget_exhausted()) code = nlopt::MAXEVAL_REACHED;
    const c3to_nlopt::Termination term = c3to_nlopt::describe(*code, max_evaluations(), options_.max_time_s);
    if (m > 0 && term.converged && run.failure().empty()) run.adopt_converged(x.data(), options_.constraint_tolerance);
    summary.iterations = summary.evaluations = run.evaluations();
    summary.cost_initial = run.cost_initial() ? *run.cost_initial() : cost_or_nan(problem, x0);
    const c3to_nlopt::BestPoint& best = run.best();
    if (best.found()) {
      parameters = best.x();
      summary.cost_final = best.cost();
      summary.constraint_violation = best.violation();
    } else {
      summary.cost_final = summary.cost_initial;
      summary.constraint_violation = m > 0 ? std::nan("") : 0.0;
    }

    std::ostringstream message;
    if (!run.failure().empty()) {
      summary.termination = problem.non_finite() ? "non_finite" : "failure";
      message << run.failure();
    } else {
      summary.termination = term.reason;
      message << term.message;
      if (!nlopt_message.empty()) message << ": " << nlopt_message;
    }
    const bool feasible = m == 0 || summary.constraint_violation <= options_.constraint_tolerance;
    summary.converged = term.converged && run.failure().empty() && best.found() && feasible;
    if (term.converged && best.found() && !feasible) {
      message << "; but the constraint violation " << summary.constraint_violation
              << " exceeds constraint_tolerance " << options_.constraint_tolerance;
    }
    summary.message = message.str();
    summary.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return summary;
  }

 private:
  void check_problem(const c3to::Problem& problem, const Eigen::VectorXd& parameters) const {
    if (problem.num_parameters() < 1 || parameters.size() != problem.num_parameters()) {
      throw c3to::Error("nlopt: the problem has " + std::to_string(problem.num_parameters()) +
                        " parameters, the start point " + std::to_string(parameters.size()) +
                        " (expected the same number, at least 1)");
    }
    const int m = problem.num_constraints();
    if (m > 0 && !algorithm_.equality_constraints) {
      throw c3to::Error("nlopt: algorithm " + std::string(algorithm_.name) + " cannot take the " + std::to_string(m) +
                        " equality constraint rows of this problem (cost terms marked `constraint: true`); use " +
                        c3to_nlopt::constrained_alternatives() + ", or make the terms weighted costs");
    }
  }

  /// The cost at a point NLopt did not evaluate first (no offered algorithm does that today).
  static double cost_or_nan(c3to::Problem& problem, const Eigen::VectorXd& x) {
    try {
      return problem.cost(x, nullptr);
    } catch (const std::exception&) {
      return std::nan("");
    }
  }

  void configure(nlopt::opt& opt, Run& run, int num_constraints) const {
    opt.set_min_objective(&Run::objective, &run);
    if (num_constraints > 0) {
      opt.add_equality_mconstraint(&Run::constraints, &run,
                                   std::vector<double>(num_constraints, options_.constraint_tolerance));
    }
    opt.set_maxeval(max_evaluations());
    opt.set_ftol_rel(options_.ftol_rel);
    opt.set_xtol_rel(options_.xtol_rel);
    // NLopt 2.7.1's COBYLA loops forever inside cobyla() once its trust radius shrinks below
    // what x can resolve, unless some tolerance ends it (stevengj/nlopt#370); a positive
    // absolute step tolerance always does, also at x = 0 where xtol_rel cannot.
    opt.set_xtol_abs(options_.xtol_abs);
    if (options_.max_time_s > 0.0) opt.set_maxtime(options_.max_time_s);
    opt.set_vector_storage(static_cast<unsigned>(options_.vector_storage));
    if (!algorithm_.uses_gradient && options_.initial_step > 0.0) opt.set_initial_step(options_.initial_step);
  }

  int max_evaluations() const { return static_cast<int>(options_.max_iterations); }

  c3to_nlopt::NloptOptions options_;
  const Algorithm& algorithm_;
};

}  // namespace

C3TO_PLUGIN("nlopt_solver",
            c3to::make_class<c3to::Optimizer, NloptSolver>(
                "nlopt", "NLopt local optimisers (LBFGS, MMA, SLSQP with equality constraints, COBYLA, BOBYQA ...)"));
