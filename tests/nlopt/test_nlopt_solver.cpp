// The nlopt solver plugin, loaded through the registry from the build tree, on small problems
// with known answers.

#include "nlopt_plugin.hpp"
#include "planner_shaped_problem.hpp"
#include "residual_problem.hpp"

#include <c3to/error.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <thread>

namespace {

using c3to::ParamValue;
using c3to_test::LinearLeastSquares;
using c3to_test::NanBeyondHalf;
using c3to_test::NearestOnSphere;
using c3to_test::Rosenbrock;
using Overrides = std::map<std::string, ParamValue>;

c3to::PluginRegistry& registry() { return c3to_test::nlopt_registry(); }

const c3to::ClassEntry& nlopt_entry() {
  const c3to::ClassEntry* entry = registry().find("nlopt");
  if (entry == nullptr) throw c3to::Error("class nlopt not registered");
  return *entry;
}

/// Creates the solver as the host does: defaults, then overrides checked against the schema.
std::unique_ptr<c3to::Optimizer> make_solver(const Overrides& overrides) {
  const c3to::ClassEntry& entry = nlopt_entry();
  c3to::Params params = c3to::Params::defaults(entry.schema, "test");
  for (const auto& [name, value] : overrides) {
    const c3to::ParamSpec* spec = entry.schema.find(name);
    if (spec == nullptr) throw c3to::Error("no parameter " + name);
    const std::string problem = spec->check(value);
    if (!problem.empty()) throw c3to::Error(name + ": expected " + problem);
    params.set(name, value);
  }
  return registry().create<c3to::Optimizer>("nlopt", params);
}

std::vector<std::string> all_algorithms() { return nlopt_entry().schema.find("algorithm")->choices; }

bool derivative_free(const std::string& algorithm) { return algorithm.rfind("LN_", 0) == 0; }

/// Budget and tolerances that let every method converge on the small problems.
Overrides thorough(const std::string& algorithm) {
  return {{"algorithm", algorithm},
          {"max_iterations", std::int64_t{20000}},
          {"ftol_rel", 1e-15},
          {"xtol_rel", 1e-12}};
}

double max_abs(const Eigen::VectorXd& v) { return v.cwiseAbs().maxCoeff(); }

TEST(NloptPlugin, RegistersOneSolverClassWithDocumentedParameters) {
  const c3to::ClassEntry& entry = nlopt_entry();
  EXPECT_STREQ(entry.info.kind, "solver");
  EXPECT_EQ(entry.plugin_name, "nlopt_solver");
  for (const char* name : {"algorithm", "max_iterations", "ftol_rel", "xtol_rel", "xtol_abs", "max_time_s",
                           "constraint_tolerance", "vector_storage", "initial_step"}) {
    const c3to::ParamSpec* spec = entry.schema.find(name);
    ASSERT_NE(spec, nullptr) << name;
    EXPECT_FALSE(spec->doc.empty()) << name;
    if (spec->type != c3to::ParamType::kString) {
      EXPECT_TRUE(spec->min_value && spec->max_value) << name << " has no range";
    }
  }
  const std::vector<std::string> algorithms = all_algorithms();
  for (const char* required : {"LD_LBFGS", "LD_MMA", "LD_SLSQP", "LN_COBYLA", "LN_BOBYQA", "LN_NELDERMEAD"}) {
    EXPECT_NE(std::find(algorithms.begin(), algorithms.end(), required), algorithms.end()) << required;
  }
  EXPECT_EQ(std::get<std::int64_t>(entry.schema.find("max_iterations")->default_value), 50);
  EXPECT_EQ(std::get<std::string>(entry.schema.find("algorithm")->default_value), "LD_LBFGS");
}

TEST(NloptPlugin, SchemaRejectsBadParameters) {
  const c3to::ParamSchema& schema = nlopt_entry().schema;
  const std::string algorithm_error = schema.find("algorithm")->check(std::string("LD_FOO"));
  EXPECT_NE(algorithm_error.find("LD_SLSQP"), std::string::npos) << algorithm_error;
  EXPECT_NE(schema.find("max_iterations")->check(std::int64_t{0}), "");
  EXPECT_NE(schema.find("max_iterations")->check(2.5), "");  // a double for an int
  EXPECT_NE(schema.find("ftol_rel")->check(-1e-3), "");
  EXPECT_NE(schema.find("xtol_rel")->check(std::nan("")), "");
  EXPECT_NE(schema.find("max_time_s")->check(-1.0), "");
  EXPECT_NE(schema.find("constraint_tolerance")->check(-1e-9), "");
  EXPECT_NE(schema.find("initial_step")->check(-0.1), "");
  EXPECT_EQ(schema.find("max_iterations")->check(std::int64_t{1}), "");
  EXPECT_EQ(schema.find("algorithm")->check(std::string("LN_COBYLA")), "");
  EXPECT_THROW(make_solver({{"algorithm", std::string("LD_FOO")}}), c3to::Error);
}

class EveryAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryAlgorithm, ReachesTheLinearLeastSquaresMinimiser) {
  LinearLeastSquares problem;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
  const c3to::SolveSummary summary = make_solver(thorough(GetParam()))->solve(problem, x);
  const double tolerance = derivative_free(GetParam()) ? 1e-4 : 1e-6;
  EXPECT_LT(max_abs(x - problem.minimiser()), tolerance) << summary.termination << ": " << summary.message;
  EXPECT_NEAR(summary.cost_final, problem.minimum(), 1e-6);
  EXPECT_EQ(summary.solver, "nlopt/" + GetParam());
}

TEST_P(EveryAlgorithm, ReachesTheRosenbrockMinimum) {
  Rosenbrock problem;
  Eigen::VectorXd x(2);
  x << -1.2, 1.0;
  const c3to::SolveSummary summary = make_solver(thorough(GetParam()))->solve(problem, x);
  const double tolerance = derivative_free(GetParam()) ? 1e-3 : 1e-5;
  EXPECT_LT(max_abs(x - Eigen::Vector2d(1.0, 1.0)), tolerance)
      << x.transpose() << " after " << summary.evaluations << " evaluations, " << summary.termination << ": "
      << summary.message;
  EXPECT_LT(summary.cost_final, 1e-6);
}

TEST_P(EveryAlgorithm, StopsWithFailureOnNaNAndKeepsTheBestFinitePoint) {
  NanBeyondHalf problem;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2);
  const c3to::SolveSummary summary = make_solver(thorough(GetParam()))->solve(problem, x);
  EXPECT_EQ(summary.termination, "failure");
  EXPECT_FALSE(summary.converged);
  EXPECT_NE(summary.message.find("non-finite"), std::string::npos) << summary.message;
  ASSERT_TRUE(x.allFinite());
  EXPECT_LE(x[0], 0.5);
  EXPECT_DOUBLE_EQ(summary.cost_final, problem.cost(x, nullptr));
  EXPECT_LE(summary.cost_final, summary.cost_initial);
  EXPECT_DOUBLE_EQ(summary.cost_initial, 2.0);
  EXPECT_LT(summary.evaluations, 20000);  // stopped at the NaN, not at the limit
}

INSTANTIATE_TEST_SUITE_P(Nlopt, EveryAlgorithm, ::testing::ValuesIn(all_algorithms()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

class ConstrainedAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(ConstrainedAlgorithm, FindsTheNearestPointOnTheSphere) {
  NearestOnSphere problem(Eigen::Vector3d(2.0, 1.0, 2.0));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
  x << 0.5, 0.5, 0.5;
  const c3to::SolveSummary summary = make_solver(thorough(GetParam()))->solve(problem, x);
  EXPECT_TRUE(summary.converged) << summary.termination << ": " << summary.message;
  // Along the sphere the cost is flat to second order, so the point is looser than the cost.
  EXPECT_LT(max_abs(x - problem.minimiser()), 2e-5) << x.transpose();
  EXPECT_NEAR(summary.cost_final, problem.minimum(), 1e-8);
  Eigen::VectorXd h;
  ASSERT_TRUE(problem.evaluate_constraints(x, &h, nullptr));
  EXPECT_LE(std::abs(h[0]), 1e-8);
  EXPECT_DOUBLE_EQ(summary.constraint_violation, std::abs(h[0]));
}

INSTANTIATE_TEST_SUITE_P(Nlopt, ConstrainedAlgorithm, ::testing::Values("LD_SLSQP", "LN_COBYLA"),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(NloptSolver, ConvergedConstrainedRunReturnsTheAlgorithmsAnswer) {
  // COBYLA's lowest-cost point within constraint_tolerance sits 8e-6 from the optimum, spending
  // the tolerance as slack; its converged answer is within 1e-7.
  NearestOnSphere problem(Eigen::Vector3d(2.0, 1.0, 2.0));
  Eigen::VectorXd x = Eigen::VectorXd::Constant(3, 0.5);
  const c3to::SolveSummary summary = make_solver(thorough("LN_COBYLA"))->solve(problem, x);
  ASSERT_TRUE(summary.converged) << summary.message;
  EXPECT_LT(max_abs(x - problem.minimiser()), 1e-7) << x.transpose();
  EXPECT_DOUBLE_EQ(summary.cost_final, NearestOnSphere(Eigen::Vector3d(2.0, 1.0, 2.0)).cost(x, nullptr));
  EXPECT_EQ(summary.evaluations, problem.cost_evaluations);
}

TEST(NloptSolver, SlsqpMeetsTheEqualityConstraintAtDefaultSettingsToo) {
  NearestOnSphere problem(Eigen::Vector3d(-1.0, 3.0, 0.5));
  Eigen::VectorXd x(3);
  x << 0.1, 0.2, 0.3;
  const c3to::SolveSummary summary = make_solver({{"algorithm", std::string("LD_SLSQP")}})->solve(problem, x);
  EXPECT_LE(summary.constraint_violation, 1e-8) << summary.message;
  EXPECT_LE(std::abs(x.squaredNorm() - 1.0), 1e-8);
  EXPECT_LT(max_abs(x - problem.minimiser()), 2e-5);
}

TEST(NloptSolver, AlgorithmsWithoutEqualityConstraintsRejectAConstrainedProblem) {
  for (const std::string& algorithm : all_algorithms()) {
    if (algorithm == "LD_SLSQP" || algorithm == "LN_COBYLA") continue;
    NearestOnSphere problem(Eigen::Vector3d(2.0, 1.0, 2.0));
    Eigen::VectorXd x = Eigen::VectorXd::Constant(3, 0.5);
    const Eigen::VectorXd start = x;
    try {
      make_solver({{"algorithm", algorithm}})->solve(problem, x);
      ADD_FAILURE() << algorithm << " accepted an equality constraint";
    } catch (const c3to::Error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(algorithm), std::string::npos) << message;
      EXPECT_NE(message.find("LD_SLSQP"), std::string::npos) << message;
      EXPECT_NE(message.find("LN_COBYLA"), std::string::npos) << message;
    }
    EXPECT_EQ(x, start);
    EXPECT_EQ(problem.cost_evaluations, 0);
  }
}

TEST(NloptSolver, SummaryDescribesTheRun) {
  LinearLeastSquares problem;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
  const double start_cost = LinearLeastSquares().cost(x, nullptr);
  const c3to::SolveSummary summary =
      make_solver({{"algorithm", std::string("LD_LBFGS")}, {"max_iterations", std::int64_t{200}}})->solve(problem, x);
  EXPECT_EQ(summary.solver, "nlopt/LD_LBFGS");
  EXPECT_EQ(summary.evaluations, problem.cost_evaluations);
  EXPECT_EQ(summary.iterations, summary.evaluations);
  EXPECT_GT(summary.evaluations, 1);
  EXPECT_DOUBLE_EQ(summary.cost_initial, start_cost);
  EXPECT_DOUBLE_EQ(summary.cost_final, LinearLeastSquares().cost(x, nullptr));
  EXPECT_LT(summary.cost_final, summary.cost_initial);
  EXPECT_EQ(summary.constraint_violation, 0.0);
  EXPECT_GT(summary.time_ms, 0.0);
  EXPECT_FALSE(summary.message.empty());
  EXPECT_TRUE(summary.converged) << summary.termination << ": " << summary.message;
  EXPECT_TRUE(summary.termination == "function_tolerance" || summary.termination == "parameter_tolerance" ||
              summary.termination == "success")
      << summary.termination;
}

TEST(NloptSolver, EvaluationLimitIsHonouredAndReported) {
  Rosenbrock problem;
  Eigen::VectorXd x(2);
  x << -1.2, 1.0;
  const c3to::SolveSummary summary =
      make_solver({{"algorithm", std::string("LD_LBFGS")}, {"max_iterations", std::int64_t{5}}})->solve(problem, x);
  EXPECT_EQ(summary.termination, "max_iterations") << summary.message;
  EXPECT_FALSE(summary.converged);
  EXPECT_EQ(summary.evaluations, 5);
  EXPECT_EQ(problem.cost_evaluations, 5);
  EXPECT_DOUBLE_EQ(summary.cost_final, Rosenbrock().cost(x, nullptr));
  EXPECT_LE(summary.cost_final, summary.cost_initial);
}

/// Rosenbrock that takes 2 ms per evaluation, so that a 10 ms limit ends the run early.
class SlowRosenbrock : public Rosenbrock {
 public:
  double cost(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    return Rosenbrock::cost(x, gradient);
  }
};

TEST(NloptSolver, TimeLimitIsHonouredAndReported) {
  for (const std::string& algorithm : {std::string("LD_LBFGS"), std::string("LN_COBYLA")}) {
    SlowRosenbrock problem;
    Eigen::VectorXd x(2);
    x << -1.2, 1.0;
    Overrides settings = thorough(algorithm);
    settings["max_time_s"] = 0.01;
    const c3to::SolveSummary summary = make_solver(settings)->solve(problem, x);
    EXPECT_EQ(summary.termination, "max_time") << algorithm << ": " << summary.message;
    EXPECT_FALSE(summary.converged);
    EXPECT_LT(summary.evaluations, 20) << algorithm;  // ~5 at 2 ms each, not the 20000 allowed
    EXPECT_DOUBLE_EQ(summary.cost_final, Rosenbrock().cost(x, nullptr));
  }
}

TEST(NloptSolver, NaNAtTheStartLeavesTheParametersUnchanged) {
  NanBeyondHalf problem;
  Eigen::VectorXd x(2);
  x << 0.7, 0.0;
  const Eigen::VectorXd start = x;
  const c3to::SolveSummary summary = make_solver({})->solve(problem, x);
  EXPECT_EQ(summary.termination, "failure");
  EXPECT_FALSE(summary.converged);
  EXPECT_EQ(x, start);
  EXPECT_TRUE(std::isnan(summary.cost_initial));
  EXPECT_EQ(summary.evaluations, 1);
}

/// A problem whose evaluation throws, as a framework bug or a field failure would.
class ThrowingProblem : public LinearLeastSquares {
 public:
  double cost(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) override {
    if (cost_evaluations >= 2) throw c3to::Error("field server went away");
    return LinearLeastSquares::cost(x, gradient);
  }
};

TEST(NloptSolver, AThrowingProblemBecomesAFailedSummary) {
  ThrowingProblem problem;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
  c3to::SolveSummary summary;
  ASSERT_NO_THROW(summary = make_solver({})->solve(problem, x));
  EXPECT_EQ(summary.termination, "failure");
  EXPECT_NE(summary.message.find("field server went away"), std::string::npos) << summary.message;
  EXPECT_TRUE(x.allFinite());
}

/// Reports the gradient with the wrong sign, so that line searches cannot make progress.
class WrongGradient : public LinearLeastSquares {
 public:
  double cost(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) override {
    const double value = LinearLeastSquares::cost(x, gradient);
    if (gradient != nullptr) *gradient = -*gradient;
    return value;
  }
};

TEST(NloptSolver, NloptFailuresAndRoundoffBecomeASummary) {
  for (const std::string& algorithm : {std::string("LD_LBFGS"), std::string("LD_SLSQP")}) {
    WrongGradient problem;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
    c3to::SolveSummary summary;
    ASSERT_NO_THROW(summary = make_solver(thorough(algorithm))->solve(problem, x)) << algorithm;
    EXPECT_FALSE(summary.converged) << algorithm;
    EXPECT_TRUE(summary.termination == "failure" || summary.termination == "roundoff_limited")
        << algorithm << ": " << summary.termination << ": " << summary.message;
    EXPECT_LT(summary.evaluations, 20000) << algorithm;
    // The best point is returned: never worse than the start.
    EXPECT_DOUBLE_EQ(summary.cost_final, LinearLeastSquares().cost(x, nullptr));
    EXPECT_LE(summary.cost_final, summary.cost_initial);
  }
}

TEST(NloptSolver, CobylaEndsWithRelativeTolerancesOff) {
  // NLopt's COBYLA never returns with every tolerance at zero; xtol_abs (> 0 by schema) ends it.
  for (const std::string& algorithm : all_algorithms()) {
    LinearLeastSquares problem;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
    Overrides settings = thorough(algorithm);
    settings["ftol_rel"] = 0.0;
    settings["xtol_rel"] = 0.0;
    const c3to::SolveSummary summary = make_solver(settings)->solve(problem, x);
    EXPECT_LT(max_abs(x - problem.minimiser()), 1e-4) << algorithm << ": " << summary.message;
  }
  EXPECT_NE(nlopt_entry().schema.find("xtol_abs")->check(0.0), "");
}

TEST(NloptSolver, RejectsAStartPointOfTheWrongSize) {
  LinearLeastSquares problem;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(4);
  EXPECT_THROW(make_solver({})->solve(problem, x), c3to::Error);
}

TEST(NloptSolver, SolvesRepeatedlyWithOneInstance) {
  auto solver = make_solver({{"algorithm", std::string("LD_SLSQP")}, {"max_iterations", std::int64_t{500}}});
  for (int round = 0; round < 3; ++round) {
    LinearLeastSquares problem;
    Eigen::VectorXd x = Eigen::VectorXd::Constant(3, round);
    const c3to::SolveSummary summary = solver->solve(problem, x);
    EXPECT_LT(max_abs(x - problem.minimiser()), 1e-6) << "round " << round << ": " << summary.message;
  }
}

TEST(NloptSolver, InitialStepShapesTheFirstDerivativeFreeProbe) {
  // With initial_step s, Nelder-Mead's first simplex vertex moves one parameter by s.
  LinearLeastSquares problem;
  struct Recording : LinearLeastSquares {
    std::vector<Eigen::VectorXd> points;
    double cost(const Eigen::VectorXd& x, Eigen::VectorXd* gradient) override {
      points.push_back(x);
      return LinearLeastSquares::cost(x, gradient);
    }
  } recording;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
  make_solver({{"algorithm", std::string("LN_NELDERMEAD")}, {"initial_step", 0.25}, {"max_iterations", std::int64_t{4}}})
      ->solve(recording, x);
  ASSERT_GE(recording.points.size(), 2u);
  EXPECT_DOUBLE_EQ(max_abs(recording.points[1] - recording.points[0]), 0.25);
}

TEST(NloptSolver, PlannerShapedProblemReachesTheGoalWithinTheDefaultBudget) {
  // The paper's stage-2 shape at its 50-evaluation budget: weighted goal with LD_LBFGS, goal as
  // an equality constraint with LD_SLSQP (which must then hit it exactly).
  c3to_test::PlannerShapedProblem weighted(false);
  Eigen::VectorXd x = weighted.straight_line();
  c3to::SolveSummary summary = make_solver({})->solve(weighted, x);
  EXPECT_LT((weighted.position(x, 1.0) - weighted.goal()).norm(), 0.01) << summary.message;
  EXPECT_LT(summary.cost_final, 0.5 * summary.cost_initial);
  EXPECT_LE(summary.evaluations, 50);

  c3to_test::PlannerShapedProblem constrained(true);
  x = constrained.straight_line();
  summary = make_solver({{"algorithm", std::string("LD_SLSQP")}})->solve(constrained, x);
  EXPECT_LT((constrained.position(x, 1.0) - constrained.goal()).norm(), 1e-8) << summary.message;
  EXPECT_LE(summary.constraint_violation, 1e-8);
  EXPECT_LT(summary.cost_final, 0.5 * summary.cost_initial);
  EXPECT_LE(summary.evaluations, 51);  // 50, plus one to score NLopt's own answer
}

TEST(NloptSolver, ProblemGradientsMatchFiniteDifferences) {
  // The synthetic problems themselves must be right for the tests above to mean anything.
  LinearLeastSquares linear;
  Rosenbrock rosenbrock;
  NearestOnSphere sphere(Eigen::Vector3d(2.0, 1.0, 2.0));
  c3to_test::PlannerShapedProblem weighted(false), constrained(true);
  for (c3to_test::ResidualProblem* problem :
       std::vector<c3to_test::ResidualProblem*>{&linear, &rosenbrock, &sphere, &weighted, &constrained}) {
    const int n = problem->num_parameters();
    Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, -0.7, 0.9);
    Eigen::VectorXd gradient;
    const double value = problem->cost(x, &gradient);
    Eigen::VectorXd h0;
    Eigen::MatrixXd h_jacobian;
    if (problem->num_constraints() > 0) problem->evaluate_constraints(x, &h0, &h_jacobian);
    for (int i = 0; i < n; ++i) {
      const double step = 1e-6;
      Eigen::VectorXd plus = x, minus = x;
      plus[i] += step;
      minus[i] -= step;
      const double numeric = (problem->cost(plus, nullptr) - problem->cost(minus, nullptr)) / (2 * step);
      EXPECT_NEAR(gradient[i], numeric, 1e-6 * std::max(1.0, std::abs(value))) << "parameter " << i;
      if (problem->num_constraints() > 0) {
        Eigen::VectorXd h_plus, h_minus;
        problem->evaluate_constraints(plus, &h_plus, nullptr);
        problem->evaluate_constraints(minus, &h_minus, nullptr);
        EXPECT_LT(max_abs(h_jacobian.col(i) - (h_plus - h_minus) / (2 * step)), 1e-6) << "parameter " << i;
      }
    }
  }
}

}  // namespace
