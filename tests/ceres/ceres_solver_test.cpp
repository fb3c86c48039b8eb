// The ceres solver plugin on small problems with known answers: every minimizer option
// converges, one prepare per new point, constraints are rejected, limits are reported.

#include "c3to/builtin.hpp"
#include "c3to/error.hpp"
#include "c3to/optimizer.hpp"
#include "c3to/plugin_registry.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace c3to {
namespace {

/// Rosenbrock as least squares: r = (10 (x1 - x0^2), 1 - x0) in two blocks, cost minimum 0 at
/// (1, 1). Counts prepare() calls; optionally reports one constraint row.
class Rosenbrock final : public Problem {
 public:
  explicit Rosenbrock(int constraints = 0) : constraints_(constraints) {}
  int num_parameters() const override { return 2; }
  int num_blocks() const override { return 2; }
  int block_size(int) const override { return 1; }
  const std::string& block_name(int) const override { return name_; }
  int num_residuals() const override { return 2; }
  int num_constraints() const override { return constraints_; }
  bool prepare(const Eigen::VectorXd& x, bool) override {
    ++prepares;
    prepared = x;
    return true;
  }
  void evaluate_block(int block, const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> r, Eigen::MatrixXd* J) override {
    EXPECT_EQ(x, prepared) << "blocks are evaluated at the prepared point";
    if (J) J->resize(1, 2);
    if (block == 0) {
      r[0] = 10 * (x[1] - x[0] * x[0]);
      if (J) *J << -20 * x[0], 10;
    } else {
      r[0] = 1 - x[0];
      if (J) *J << -1, 0;
    }
  }
  bool evaluate(const Eigen::VectorXd&, Eigen::VectorXd*, Eigen::MatrixXd*) override { return false; }
  bool evaluate_constraints(const Eigen::VectorXd&, Eigen::VectorXd*, Eigen::MatrixXd*) override { return false; }
  double cost(const Eigen::VectorXd&, Eigen::VectorXd*) override { return NAN; }

  int prepares = 0;
  Eigen::VectorXd prepared;

 private:
  int constraints_;
  std::string name_ = "rosenbrock";
};

PluginRegistry& registry() {
  static PluginRegistry* r = [] {
    auto* registry = new PluginRegistry;
    registry->load_file(C3TO_BUILD_DIR "/lib/c3to/plugins/c3to_ceres_solver.so");
    return registry;
  }();
  return *r;
}

std::unique_ptr<Optimizer> ceres_solver(const std::vector<std::pair<std::string, ParamValue>>& overrides) {
  Params p = Params::defaults(registry().find("ceres")->schema, "test");
  for (const auto& [k, v] : overrides) p.set(k, v);
  return registry().create<Optimizer>("ceres", p);
}

struct Option {
  std::string label;
  std::vector<std::pair<std::string, ParamValue>> params;
};

class CeresOptions : public ::testing::TestWithParam<Option> {};

TEST_P(CeresOptions, SolvesRosenbrock) {
  auto p = GetParam().params;
  p.emplace_back("max_iterations", std::int64_t{500});
  auto solver = ceres_solver(p);
  Rosenbrock problem;
  Eigen::VectorXd x(2);
  x << -1.2, 1.0;
  const SolveSummary s = solver->solve(problem, x);
  EXPECT_TRUE(s.converged) << s.message;
  EXPECT_NEAR(x[0], 1.0, 1e-4) << s.message;
  EXPECT_NEAR(x[1], 1.0, 1e-4);
  // c3to's convention: cost = sum r^2 (Ceres's 1/2 removed). At the start r = (-4.4, 2.2).
  EXPECT_NEAR(s.cost_initial, 4.4 * 4.4 + 2.2 * 2.2, 1e-9);
  EXPECT_LT(s.cost_final, 1e-8);
  EXPECT_GT(s.iterations, 0);
  EXPECT_GT(s.evaluations, 0);
  // One prepare per new evaluation point (plus at most one per point for added Jacobians).
  EXPECT_LE(problem.prepares, 2 * s.evaluations);
  EXPECT_GE(problem.prepares, s.evaluations);
  EXPECT_FALSE(s.termination.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Options, CeresOptions,
    ::testing::Values(Option{"lm_dense_qr", {}},
                      Option{"lm_normal_cholesky", {{"linear_solver", std::string("dense_normal_cholesky")}}},
                      Option{"dogleg", {{"trust_region_strategy", std::string("dogleg")}}},
                      Option{"line_search_lbfgs", {{"minimizer", std::string("line_search")}}},
                      Option{"line_search_bfgs",
                             {{"minimizer", std::string("line_search")}, {"line_search_direction", std::string("bfgs")}}},
                      Option{"two_threads", {{"num_threads", std::int64_t{2}}}}),
    [](const ::testing::TestParamInfo<Option>& info) { return info.param.label; });

TEST(Ceres, NamesItsMethod) {
  Rosenbrock problem;
  Eigen::VectorXd x(2);
  x << -1.2, 1.0;
  EXPECT_EQ(ceres_solver({})->solve(problem, x).solver, "ceres/levenberg_marquardt");
  x << -1.2, 1.0;
  EXPECT_EQ(ceres_solver({{"trust_region_strategy", std::string("dogleg")}})->solve(problem, x).solver, "ceres/dogleg");
}

TEST(Ceres, IterationLimitIsReported) {
  auto solver = ceres_solver({{"max_iterations", std::int64_t{2}}});
  Rosenbrock problem;
  Eigen::VectorXd x(2);
  x << -1.2, 1.0;
  const SolveSummary s = solver->solve(problem, x);
  EXPECT_EQ(s.termination, "max_iterations");
  EXPECT_FALSE(s.converged);
  EXPECT_EQ(s.iterations, 2);
  EXPECT_LE(s.cost_final, s.cost_initial);
}

// The schema refuses what would make a stage a no-op or a typo: 0 iterations (a stage would
// stay at its start and still report success), relative tolerances above 1, a day-long limit.
TEST(Ceres, SchemaRefusesSettingsOutsideTheirRanges) {
  const ParamSchema& schema = registry().find("ceres")->schema;
  const auto refused = [&](const std::string& name, const ParamValue& value) {
    return schema.find(name)->check(value);
  };
  EXPECT_EQ(refused("max_iterations", std::int64_t{0}), "an int in [1, 1e+06]");
  EXPECT_EQ(refused("max_iterations", std::int64_t{1}), "");
  EXPECT_EQ(refused("max_iterations", std::int64_t{50}), "");
  EXPECT_NE(refused("function_tolerance", 2.0), "");
  EXPECT_NE(refused("parameter_tolerance", 1e308), "");
  EXPECT_NE(refused("gradient_tolerance", 1e308), "");
  EXPECT_NE(refused("max_time_s", 1e308), "");
  EXPECT_EQ(refused("max_time_s", 60.0), "");
  for (const ParamSpec& spec : schema.specs()) {
    EXPECT_EQ(spec.check(spec.default_value), "") << spec.name << ": the defaults stay accepted";
  }
}

TEST(Ceres, ReusedAcrossSolves) {
  auto solver = ceres_solver({{"max_iterations", std::int64_t{500}}});
  for (int k = 0; k < 3; ++k) {
    Rosenbrock problem;
    Eigen::VectorXd x(2);
    x << -1.2 + 0.3 * k, 1.0;
    solver->solve(problem, x);
    EXPECT_NEAR(x[0], 1.0, 1e-4);
  }
}

TEST(Ceres, RejectsConstraintTerms) {
  auto solver = ceres_solver({});
  Rosenbrock problem(3);
  Eigen::VectorXd x(2);
  x << -1.2, 1.0;
  try {
    solver->solve(problem, x);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("constraint"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nlopt"), std::string::npos) << e.what();
  }
}

TEST(Ceres, RejectsAWrongParameterCount) {
  Rosenbrock problem;
  Eigen::VectorXd x(3);
  EXPECT_THROW(ceres_solver({})->solve(problem, x), Error);
}

}  // namespace
}  // namespace c3to
