// The planner end to end on the example scenarios with the Ceres pipeline, and its failure
// statuses.

#include "planner_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace c3to {
namespace {

struct Plan {
  PlanResult result;
  TrajectoryMetrics metrics;
};

Plan plan_scenario(const PipelineConfig& config, const std::string& scenario_file, PlannerOptions options = {}) {
  const Scenario scenario = load_scenario(scenario_file);
  const auto field = create_field(config, test::registry());
  Planner planner(config, test::registry(), options);
  Plan p;
  p.result = planner.plan(scenario.start, scenario.path, *field->snapshot());
  p.metrics = measure(p.result.sample(401), p.result.goal.goal, *scenario.truth());
  return p;
}

TEST(Planner, S1WithCeresReachesTheGoalAndKeepsClearance) {
  const Plan p = plan_scenario(test::pipeline("ceres.yaml", test::kS1), test::kS1);
  ASSERT_TRUE(p.result.success) << p.result.report();
  EXPECT_EQ(p.result.status, PlanStatus::kOk);
  EXPECT_EQ(p.result.goal.status, GoalStatus::kOk);
  EXPECT_NEAR(p.result.goal.goal.x(), 3.0, 1e-12);
  EXPECT_LT(p.metrics.goal_error_m, 0.01) << p.result.report();
  EXPECT_GT(p.metrics.min_clearance_m, 0.5) << p.result.report();
  ASSERT_EQ(p.result.stages.size(), 2u);
  for (const StageResult& stage : p.result.stages) {
    EXPECT_EQ(stage.summary.solver, "ceres/levenberg_marquardt");
    EXPECT_LE(stage.summary.iterations, 50);
    EXPECT_LE(stage.summary.cost_final, stage.summary.cost_initial);
  }
  // Stage 1 never reads the field; stage 2 makes one batched query per evaluation.
  EXPECT_EQ(p.result.stages[0].field.calls, 0);
  EXPECT_GT(p.result.stages[1].field.calls, 0);
  EXPECT_EQ(p.result.stages[1].field.points, 4 * p.result.stages[1].field.calls);
}

TEST(Planner, RaisingSigmaRaisesClearance) {
  // The paper's Figs. 6-7: a larger threshold sigma keeps the trajectory further from the pole.
  // The minimum is capped by the fixed start and goal (1.21 m from the pole), so it may only
  // stop rising there; the mean clearance rises clearly.
  double previous_min = -std::numeric_limits<double>::infinity();
  double previous_mean = previous_min;
  for (double sigma : {1.5, 2.0, 2.5}) {
    PipelineConfig config = test::pipeline("ceres.yaml", test::kS1);
    test::set_term_param(config, 1, "esdf_barrier", "sigma", sigma);
    const Plan p = plan_scenario(config, test::kS1);
    ASSERT_TRUE(p.result.success) << "sigma " << sigma << p.result.report();
    EXPECT_GE(p.metrics.min_clearance_m, previous_min) << "sigma " << sigma << p.result.report();
    EXPECT_GT(p.metrics.mean_clearance_m, previous_mean + 0.05) << "sigma " << sigma << p.result.report();
    previous_min = p.metrics.min_clearance_m;
    previous_mean = p.metrics.mean_clearance_m;
  }
}

// Safe: the ground-truth clearance along the whole plan is at least the robot radius, the
// pipeline's and the scenario's.
TEST(Planner, S2WithCeresIsSafe) {
  const PipelineConfig config = test::pipeline("ceres.yaml", test::kS2);
  const Plan p = plan_scenario(config, test::kS2);
  ASSERT_TRUE(p.result.success) << p.result.report();
  EXPECT_LT(p.metrics.goal_error_m, 0.01);
  EXPECT_GE(p.metrics.min_clearance_m, config.robot_radius) << p.result.report();
  EXPECT_GE(p.metrics.min_clearance_m, load_scenario(test::kS2).robot_radius) << p.result.report();
}

TEST(Planner, ArcLengthBarrierSamplingSeesThePoleThePapersFiveSamplesMiss) {
  // The pole field with the paper's n_ESDF = 5: the optimum swings wide and passes 2 cm from a
  // pole between two samples, which validation refuses for a 0.3 m robot. Samples every 0.25 m
  // of arc see it: a safe plan.
  const Plan paper = plan_scenario(test::pipeline("ceres.yaml", test::kPoles), test::kPoles);
  EXPECT_EQ(paper.result.status, PlanStatus::kInCollision) << paper.result.report();
  EXPECT_LT(paper.result.validation.min_clearance, 0.1);
  EXPECT_LE(paper.result.validation.spacing_m, 0.05) << "arc-length validation on a curved trajectory";

  PipelineConfig spaced = test::pipeline("ceres.yaml", test::kPoles);
  test::set_term_param(spaced, 1, "esdf_barrier", "spacing", 0.25);
  const Plan p = plan_scenario(spaced, test::kPoles);
  ASSERT_TRUE(p.result.success) << p.result.report();
  EXPECT_GT(p.metrics.min_clearance_m, 0.5) << "ground truth";
  EXPECT_LT(p.metrics.goal_error_m, 0.01);
  // Every main-stage query holds the arc's samples: ceil(L / 0.25) - 1 of them for L >= 3 m.
  EXPECT_GE(p.result.stages[1].field.points, 11 * p.result.stages[1].field.calls);
}

TEST(Planner, DynamicPipelineRespectsItsLimits) {
  const Plan p = plan_scenario(test::pipeline("ceres_dynamic.yaml", test::kS1), test::kS1);
  ASSERT_TRUE(p.result.success) << p.result.report();
  EXPECT_GT(p.metrics.min_clearance_m, 0.3);
  EXPECT_LT(p.metrics.max_velocity, 2.0 * 1.05);
  EXPECT_LT(p.metrics.max_acceleration, 3.0 * 1.05);
}

TEST(Planner, ReportNamesStagesAndStatus) {
  const Plan p = plan_scenario(test::pipeline("ceres.yaml", test::kS1), test::kS1);
  const std::string report = p.result.report();
  EXPECT_NE(report.find("ok (success)"), std::string::npos) << report;
  EXPECT_NE(report.find("initial"), std::string::npos);
  EXPECT_NE(report.find("main"), std::string::npos);
  EXPECT_NE(report.find("Field queries"), std::string::npos);
}

TEST(Planner, ReusedPlannerGivesTheSameResult) {
  const PipelineConfig config = test::pipeline("ceres.yaml", test::kS1);
  const Scenario scenario = load_scenario(test::kS1);
  const auto field = create_field(config, test::registry());
  Planner planner(config, test::registry());
  const PlanResult a = planner.plan(scenario.start, scenario.path, *field->snapshot());
  const PlanResult b = planner.plan(scenario.start, scenario.path, *field->snapshot());
  ASSERT_TRUE(a.success);
  EXPECT_EQ(a.parameters, b.parameters);
}

// A vehicle passing close by the goal at speed, as at the end of a flight: the flight pipeline's
// rest_at_goal term brings it to rest at the goal; without the term the plan ends there with
// speed, and a vehicle that replans from such plans circles the goal.
TEST(Planner, TheLastPlanOfAFlightArrivesAtRest) {
  const Scenario scenario = load_scenario(test::kS1);
  const Vec3 goal = scenario.path.waypoints.back();
  VehicleState state;
  state.position = goal + Vec3(-0.6, 0.4, 0.2);
  state.velocity = Vec3(1.0, 0.2, 0.0);
  auto end_state = [&](PipelineConfig config) {
    const auto field = create_field(config, test::registry());
    Planner planner(config, test::registry());
    const PlanResult r = planner.plan(state, scenario.path, *field->snapshot());
    EXPECT_TRUE(r.success) << r.report();
    EXPECT_LT((r.end - goal).norm(), 1e-9) << "the local goal is the path's last waypoint";
    return r.sample(2).back();
  };
  PipelineConfig config = test::pipeline("flight_analytic.yaml", test::kS1);
  const TrajectorySample at_rest = end_state(config);
  EXPECT_LT((at_rest.position - goal).norm(), 0.01);
  EXPECT_LT(at_rest.velocity.norm(), 0.05);
  EXPECT_LT(at_rest.acceleration.norm(), 0.1);

  std::vector<CostConfig>& main = config.stages.back().costs;
  const auto rest = std::find_if(main.begin(), main.end(), [](const CostConfig& c) { return c.term == "rest_at_goal"; });
  ASSERT_NE(rest, main.end()) << "flight_analytic.yaml has no rest_at_goal term";
  main.erase(rest);
  EXPECT_GT(end_state(config).velocity.norm(), 0.3);
}

// --- Bad input and failure ---------------------------------------------------------------

class PlannerFailures : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = test::pipeline("ceres.yaml", test::kS1);
    scenario_ = load_scenario(test::kS1);
    field_ = create_field(config_, test::registry());
    planner_ = std::make_unique<Planner>(config_, test::registry());
  }
  PlanResult plan(const Vec3& start, const GlobalPath& path) { return planner_->plan(start, path, *field_->snapshot()); }
  static void expect_hold(const PlanResult& r) {
    EXPECT_FALSE(r.success);
    EXPECT_FALSE(r.message.empty());
    EXPECT_TRUE(r.parameters.isZero()) << "a failed plan holds position";
  }

  PipelineConfig config_;
  Scenario scenario_;
  std::shared_ptr<FieldSource> field_;
  std::unique_ptr<Planner> planner_;
};

TEST_F(PlannerFailures, StartInsideAnObstacle) {
  const PlanResult r = plan(Vec3(1.5, 0.2, 1.5), scenario_.path);
  EXPECT_EQ(r.status, PlanStatus::kStartInCollision);
  expect_hold(r);
}

TEST_F(PlannerFailures, NonFiniteStart) {
  const PlanResult r = plan(Vec3(std::nan(""), 0, 1.5), scenario_.path);
  EXPECT_EQ(r.status, PlanStatus::kInvalidStart);
  expect_hold(r);
}

TEST_F(PlannerFailures, EmptyPath) {
  const PlanResult r = plan(scenario_.start, GlobalPath{});
  EXPECT_EQ(r.status, PlanStatus::kInvalidPath);
  expect_hold(r);
}

TEST_F(PlannerFailures, NanWaypoint) {
  GlobalPath path = scenario_.path;
  path.waypoints[3].y() = std::numeric_limits<double>::quiet_NaN();
  const PlanResult r = plan(scenario_.start, path);
  EXPECT_EQ(r.status, PlanStatus::kInvalidPath);
  EXPECT_NE(r.message.find("waypoint 3"), std::string::npos) << r.message;
  expect_hold(r);
}

TEST_F(PlannerFailures, NoWaypointInWindow) {
  GlobalPath path;
  path.waypoints = {Vec3(20, 0, 1.5), Vec3(25, 0, 1.5)};
  const PlanResult r = plan(scenario_.start, path);
  EXPECT_EQ(r.status, PlanStatus::kNoWaypointInWindow);
  expect_hold(r);
}

TEST_F(PlannerFailures, GoalInsideAnObstacleStepsBack) {
  // The path ends inside the pole: the selector steps back along the path to a safe point before
  // it, on the segment before waypoint 2 (which has 0.23 m clearance, below 0.5).
  GlobalPath path;
  path.waypoints = {Vec3(0, 0, 1.5), Vec3(0.5, 0, 1.5), Vec3(0.8, 0, 1.5), Vec3(1.5, 0.2, 1.5)};
  const PlanResult r = plan(scenario_.start, path);
  EXPECT_EQ(r.goal.status, GoalStatus::kSteppedBack);
  EXPECT_EQ(r.goal.waypoint_index, 2);
  EXPECT_GE(r.goal.clearance, 0.5);
  EXPECT_LT(r.goal.goal.x(), 0.8);
  EXPECT_TRUE(r.success) << r.report();
}

TEST_F(PlannerFailures, EveryWaypointInsideObstacles) {
  GlobalPath path;
  path.waypoints = {Vec3(1.5, 0.2, 1.5), Vec3(1.6, 0.2, 1.5)};
  const PlanResult r = plan(Vec3(0.3, 0.2, 1.5), path);
  // No waypoint is safe: the goal is the point of largest clearance on the in-window path,
  // which must exceed the robot radius.
  EXPECT_EQ(r.goal.status, GoalStatus::kBestClearance) << r.report();
  EXPECT_EQ(r.goal.waypoint_index, -1);
  EXPECT_GT(r.goal.clearance, config_.robot_radius);
  EXPECT_LT(r.goal.goal.x(), 1.2);
}

TEST_F(PlannerFailures, SolverLimitWithTrajectoryStillInCollision) {
  // One main iteration cannot bend the straight line around the pole: never a success.
  PipelineConfig config = config_;
  config.stages[0].solver.params.set("max_iterations", std::int64_t{1});
  config.stages[1].solver.params.set("max_iterations", std::int64_t{0});
  Planner planner(config, test::registry());
  GlobalPath straight;
  straight.waypoints = {Vec3(0, 0, 1.5), Vec3(3, 0, 1.5)};
  const PlanResult r = planner.plan(scenario_.start, straight, *field_->snapshot());
  EXPECT_EQ(r.status, PlanStatus::kInCollision) << r.report();
  EXPECT_LT(r.min_clearance_planned, 0.0);
  EXPECT_NE(r.message.find("max_iterations"), std::string::npos) << r.message;
  EXPECT_EQ(r.attempted_parameters.size(), 15);
  expect_hold(r);
}

}  // namespace
}  // namespace c3to
