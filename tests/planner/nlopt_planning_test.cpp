// The planner with the nlopt solver plugin on S1 (built only when plugins/nlopt_solver exists):
// L-BFGS and SLSQP reach the goal and keep clearance; SLSQP, with the goal as an equality
// constraint, ends exactly at it. Also `c3to validate` on the NLopt example pipelines.

#include "planner_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <sys/wait.h>

namespace c3to {
namespace {

struct Plan {
  PlanResult result;
  TrajectoryMetrics metrics;
};

Plan plan_s1(const PipelineConfig& config) {
  const Scenario scenario = load_scenario(test::kS1);
  const auto field = create_field(config, test::registry());
  Planner planner(config, test::registry());
  Plan p;
  p.result = planner.plan(scenario.start, scenario.path, *field->snapshot());
  p.metrics = measure(p.result.sample(401), p.result.goal.goal, *scenario.truth());
  return p;
}

TEST(NloptPlanning, LbfgsOnS1ReachesTheGoalAndKeepsClearance) {
  const Plan p = plan_s1(test::pipeline("nlopt_lbfgs.yaml", test::kS1));
  ASSERT_TRUE(p.result.success) << p.result.report();
  EXPECT_LT(p.metrics.goal_error_m, 0.01) << p.result.report();
  EXPECT_GT(p.metrics.min_clearance_m, 0.5) << p.result.report();
  EXPECT_EQ(p.result.stages.at(1).summary.solver.rfind("nlopt/", 0), 0u) << p.result.stages[1].summary.solver;
}

TEST(NloptPlanning, SlsqpHitsTheGoalExactly) {
  const Plan p = plan_s1(test::pipeline("nlopt_slsqp.yaml", test::kS1));
  ASSERT_TRUE(p.result.success) << p.result.report();
  EXPECT_LT(p.metrics.goal_error_m, 1e-6) << p.result.report();
  EXPECT_LT(p.result.stages.at(1).summary.constraint_violation, 1e-6);
  EXPECT_GT(p.metrics.min_clearance_m, 0.5) << p.result.report();
}

TEST(NloptPlanning, RaisingSigmaRaisesClearanceWithLbfgs) {
  double previous_mean = -1.0;
  for (double sigma : {1.5, 2.0}) {
    PipelineConfig config = test::pipeline("nlopt_lbfgs.yaml", test::kS1);
    test::set_term_param(config, 1, "esdf_barrier", "sigma", sigma);
    const Plan p = plan_s1(config);
    ASSERT_TRUE(p.result.success) << "sigma " << sigma << p.result.report();
    EXPECT_GT(p.metrics.mean_clearance_m, previous_mean) << "sigma " << sigma << p.result.report();
    previous_mean = p.metrics.mean_clearance_m;
  }
}

TEST(NloptPlanning, AtSigma2point5TheFiftyEvaluationResultIsJudgedByTheRobotRadius) {
  // At sigma 2.5 the 50-evaluation L-BFGS result brushes the pole (about 3 cm from it, ended by
  // max_iterations): with a 0.3 m robot that is no success, and the plan holds position.
  PipelineConfig config = test::pipeline("nlopt_lbfgs.yaml", test::kS1);
  for (StageConfig& stage : config.stages) stage.solver.params.set("max_iterations", std::int64_t{50});
  test::set_term_param(config, 1, "esdf_barrier", "sigma", 2.5);
  const Plan p = plan_s1(config);
  if (p.result.success) {
    EXPECT_GE(p.result.validation.min_clearance, 0.3) << p.result.report();
    EXPECT_GT(p.metrics.min_clearance_m, 0.25) << p.result.report();
  } else {
    EXPECT_EQ(p.result.status, PlanStatus::kInCollision) << p.result.report();
    EXPECT_LT(p.result.validation.min_clearance, 0.3);
    EXPECT_TRUE(p.result.parameters.isZero());
  }
}

TEST(NloptPlanning, DerivativeFreeMethodGivesAnHonestStatus) {
  PipelineConfig config = test::pipeline("nlopt_lbfgs.yaml", test::kS1);
  for (StageConfig& stage : config.stages) stage.solver.params.set("algorithm", std::string("LN_COBYLA"));
  const Plan p = plan_s1(config);
  // Whatever COBYLA reaches in 50 iterations, a success must be safe on the ground truth.
  if (p.result.success) EXPECT_GT(p.metrics.min_clearance_m, 0.0) << p.result.report();
  else EXPECT_TRUE(p.result.parameters.isZero());
  EXPECT_EQ(p.result.stages.size(), 2u);
}

TEST(NloptPlanning, ANonFiniteBarrierIsANonFiniteStageNamingTheTerm) {
  for (const char* name : {"nlopt_lbfgs.yaml", "nlopt_slsqp.yaml"}) {
    PipelineConfig config = test::pipeline(name, test::kS1);
    test::set_term_param(config, 1, "esdf_barrier", "alpha", 10000.0);
    const Plan p = plan_s1(config);
    EXPECT_EQ(p.result.status, PlanStatus::kNonFinite) << name << p.result.report();
    EXPECT_NE(p.result.message.find("stage 'main'"), std::string::npos) << p.result.message;
    EXPECT_NE(p.result.message.find("term 'esdf_barrier'"), std::string::npos) << p.result.message;
    EXPECT_EQ(p.result.stages.at(1).summary.termination, "non_finite") << name;
    EXPECT_FALSE(p.result.stages[1].summary.cost_final < 0.0);
    EXPECT_TRUE(p.result.parameters.isZero());
  }
}

TEST(NloptPlanning, ValidateAcceptsTheNloptExamples) {
  for (const char* name : {"nlopt_lbfgs.yaml", "nlopt_slsqp.yaml"}) {
    const std::string command = std::string(C3TO_BUILD_DIR "/bin/c3to validate ") + C3TO_SOURCE_DIR "/examples/pipelines/" +
                                name + " > /dev/null 2>&1";
    const int status = std::system(command.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << name;
  }
}

}  // namespace
}  // namespace c3to
