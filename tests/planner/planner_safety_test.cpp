// What "success" means: the robot radius, dense validation by arc length, unknown and outside
// space, the at_goal and unknown-start cases, and numerical failure as a status. Exact test
// fields (a World behind a DistanceField) so that every figure can be checked.

#include "planner_support.hpp"

#include <gtest/gtest.h>

#include <string>

#include <iterator>

#include <fstream>

#include <cmath>

namespace c3to {
namespace {

Primitive pole(double x, double y, double radius) {
  Primitive p;
  p.type = Primitive::Type::kCylinder;
  p.centre = Vec3(x, y, 2.0);
  p.radius = radius;
  p.height = 4.0;
  return p;
}

/// An exact world. Points inside `unknown` have status kUnknown and points outside `bounds`
/// kOutside; both then read `unknown_distance` (NaN: the world's distance).
class StatusField final : public DistanceField {
 public:
  explicit StatusField(World world) : world_(std::move(world)) {}
  Aabb bounds_box{Vec3::Constant(-100), Vec3::Constant(100)};
  Aabb unknown;  // empty by default
  double unknown_distance = std::nan("");

  Aabb bounds() const override { return bounds_box; }
  std::uint64_t revision() const override { return 1; }
  std::string describe() const override { return "status test field"; }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      Vec3 g;
      out.distance[i] = world_.distance(points.col(i), &g);
      if (with_gradients) out.gradient.col(i) = g;
      PointStatus& status = out.status[static_cast<std::size_t>(i)];
      status = !bounds_box.contains(points.col(i)) ? PointStatus::kOutside
               : unknown.contains(points.col(i))   ? PointStatus::kUnknown
                                                   : PointStatus::kObserved;
      if (status != PointStatus::kObserved && !std::isnan(unknown_distance)) out.distance[i] = unknown_distance;
    }
  }

 private:
  World world_;
};

/// The example Ceres pipeline; with `straight` no stage moves the straight start line.
PipelineConfig ceres(bool straight, double robot_radius = 0.3) {
  PipelineConfig config = test::pipeline("ceres.yaml", test::kS1);
  config.robot_radius = robot_radius;
  if (straight) {
    for (StageConfig& stage : config.stages) stage.solver.params.set("max_iterations", std::int64_t{0});
  }
  return config;
}

GlobalPath line_path(double length) {
  GlobalPath path;
  for (double x = 0.0; x <= length + 1e-9; x += 0.5) path.waypoints.push_back(Vec3(x, 0, 1.5));
  return path;
}

const Vec3 kStart(0, 0, 1.5);

TEST(PlannerSafety, AThreeMillimetrePassIsNotASuccessWithARobotRadius) {
  // The straight line (0,0) -> (3,0) passes the pole's surface 3 mm away at x = 1.5.
  const StatusField field(World({pole(1.5, 0.303, 0.3)}));
  Planner robot(ceres(true, 0.3), test::registry());
  const PlanResult r = robot.plan(kStart, line_path(3.0), field);
  EXPECT_EQ(r.status, PlanStatus::kInCollision) << r.report();
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.parameters.isZero());
  EXPECT_NE(r.message.find("robot radius"), std::string::npos) << r.message;
  // The attempted trajectory's figures stay: where and how close it came.
  EXPECT_NEAR(r.validation.min_clearance, 0.003, 0.002);
  EXPECT_NEAR(r.validation.min_clearance_tau, 0.5, 0.02);
  EXPECT_NEAR(r.validation.min_clearance_position.x(), 1.5, 0.03);
  EXPECT_NEAR(r.validation.min_clearance_position.y(), 0.0, 1e-9);
  EXPECT_EQ(r.attempted_parameters.size(), 15);

  // The same trajectory for a point robot: the radius, nothing else, decided.
  Planner point(ceres(true, 0.0), test::registry());
  const PlanResult p = point.plan(kStart, line_path(3.0), field);
  EXPECT_EQ(p.status, PlanStatus::kOk) << p.report();
}

TEST(PlannerSafety, ValidationSamplesAreSpacedByArcLength) {
  // A 25 m straight flight and a 5 cm pole midway between the old 101 tau samples (0.25 m
  // apart): the samples, at most 5 cm apart, find it.
  PipelineConfig config = ceres(true, 0.0);
  config.local_window_size = Vec3(60, 60, 10);
  const StatusField field(World({pole(12.125, 0.0, 0.05)}));
  Planner planner(config, test::registry());
  const PlanResult r = planner.plan(kStart, line_path(25.0), field);
  EXPECT_EQ(r.status, PlanStatus::kInCollision) << r.report();
  EXPECT_LT(r.validation.min_clearance, 0.0);
  EXPECT_GE(r.validation.samples, 25.0 / 0.05);
  EXPECT_LE(r.validation.spacing_m, 0.05 + 1e-9);
  EXPECT_NEAR(r.validation.min_clearance_position.x(), 12.125, 0.05);
}

TEST(PlannerSafety, ValidationSpacingIsAnOption) {
  PlannerOptions options;
  options.validation_spacing = 0.01;
  Planner planner(ceres(true, 0.0), test::registry(), options);
  const StatusField field(World({pole(1.5, 2.0, 0.3)}));
  const PlanResult r = planner.plan(kStart, line_path(3.0), field);
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.report();
  EXPECT_GE(r.validation.samples, 301);
  EXPECT_LE(r.validation.spacing_m, 0.01 + 1e-9);
  options.validation_spacing = 0.0;
  EXPECT_THROW(Planner(ceres(true), test::registry(), options), Error);
}

TEST(PlannerSafety, UnknownSpaceOnTheWayIsNotASuccessUnlessThePipelineSaysItIsFree) {
  StatusField field(World({pole(1.5, 2.5, 0.3)}));
  field.unknown = Aabb{Vec3(1.0, -1, 0), Vec3(1.3, 1, 3)};  // 0.3 m of the 3 m line
  const PlanResult r = Planner(ceres(true), test::registry()).plan(kStart, line_path(3.0), field);
  EXPECT_EQ(r.status, PlanStatus::kEntersUnknown) << r.report();
  EXPECT_FALSE(r.success);
  EXPECT_NEAR(r.validation.unknown_share, 0.1, 0.02);
  EXPECT_NEAR(r.validation.first_unknown_tau, 1.0 / 3.0, 0.02);

  PipelineConfig free = ceres(true);
  free.unknown_is_free = true;
  const PlanResult f = Planner(free, test::registry()).plan(kStart, line_path(3.0), field);
  EXPECT_EQ(f.status, PlanStatus::kOk) << f.report();
  EXPECT_NEAR(f.validation.unknown_share, 0.1, 0.02) << "the share is reported either way";
}

TEST(PlannerSafety, OutsideTheFieldIsTreatedLikeUnknownSpace) {
  StatusField field(World({pole(1.5, 2.5, 0.3)}));
  field.bounds_box = Aabb{Vec3(-1, -3, 0), Vec3(2.0, 3, 3)};  // the line leaves the map at x = 2
  PipelineConfig config = ceres(true);
  config.goal_selector.params.set("min_distance", 0.3);
  // The goal selector takes no waypoint outside the field: the goal is x = 2.0 at most.
  const PlanResult r = Planner(config, test::registry()).plan(kStart, line_path(3.0), field);
  ASSERT_TRUE(r.goal.found) << r.report();
  EXPECT_LE(r.goal.goal.x(), 2.0);
  EXPECT_EQ(r.status, PlanStatus::kOk) << r.report();
  EXPECT_EQ(r.validation.unknown_samples, 0);
}

TEST(PlannerSafety, AStartInUnknownSpaceIsNotAStartInCollision) {
  // What an empty map reports: every point unknown, read as -0.1 m.
  StatusField field(World({pole(1.5, 2.5, 0.3)}));
  field.unknown = Aabb{Vec3::Constant(-50), Vec3::Constant(50)};
  field.unknown_distance = -0.1;
  const PlanResult r = Planner(ceres(false), test::registry()).plan(kStart, line_path(3.0), field);
  EXPECT_EQ(r.status, PlanStatus::kStartUnknown) << r.report();
  EXPECT_EQ(r.message.find("inside an obstacle"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("unknown"), std::string::npos) << r.message;
  EXPECT_TRUE(r.parameters.isZero());

  field.bounds_box = Aabb{Vec3::Constant(10), Vec3::Constant(20)};  // the start outside the map
  EXPECT_EQ(Planner(ceres(false), test::registry()).plan(kStart, line_path(3.0), field).status,
            PlanStatus::kStartUnknown);
}

TEST(PlannerSafety, AStartCloserThanTheRobotRadiusIsInCollisionWithoutEscape) {
  const StatusField field(World({pole(0.0, 0.5, 0.3)}));  // 0.2 m from the start
  PlannerOptions no_escape;
  no_escape.escape = false;
  const PlanResult r = Planner(ceres(false), test::registry(), no_escape).plan(kStart, line_path(3.0), field);
  EXPECT_EQ(r.status, PlanStatus::kStartInCollision) << r.report();
  EXPECT_NE(r.message.find("robot radius"), std::string::npos) << r.message;
  EXPECT_NEAR(r.start_clearance, 0.2, 1e-9);
  EXPECT_FALSE(r.escape);
}

TEST(PlannerSafety, AStartWithinTheRobotRadiusEscapesWhenTheTrajectoryMovesAway) {
  // 0.2 m from the pole's side: the straight line along x only gains clearance.
  const StatusField field(World({pole(0.0, 0.5, 0.3)}));
  const PlanResult r = Planner(ceres(true), test::registry()).plan(kStart, line_path(3.0), field);
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.report();
  EXPECT_TRUE(r.escape);
  EXPECT_TRUE(r.validation.clearance_met);
  EXPECT_NEAR(r.validation.min_clearance, 0.2, 1e-6);
  EXPECT_NE(r.report().find("an escape"), std::string::npos);
  // Inside the pole there is no escape.
  const StatusField inside(World({pole(0.0, 0.2, 0.3)}));
  EXPECT_EQ(Planner(ceres(true), test::registry()).plan(kStart, line_path(3.0), inside).status,
            PlanStatus::kStartInCollision);
}

TEST(PlannerSafety, AnEscapeThatComesCloserThanTheStartIsInCollision) {
  // 0.273 m from a pole whose side the straight line then passes 5 cm away.
  const StatusField field(World({pole(0.5, 0.45, 0.4)}));
  const PlanResult r = Planner(ceres(true), test::registry()).plan(kStart, line_path(3.0), field);
  EXPECT_TRUE(r.escape);
  EXPECT_EQ(r.status, PlanStatus::kInCollision) << r.report();
  EXPECT_FALSE(r.validation.clearance_met);
  EXPECT_GT(r.validation.first_short_tau, 0.0);
  EXPECT_NE(r.message.find("escape"), std::string::npos) << r.message;
  EXPECT_TRUE(r.parameters.isZero());
  // And one that leaves the radius and comes back within it: the pole ahead on the line.
  const StatusField two(World({pole(0.0, 0.5, 0.3), pole(2.0, 0.45, 0.3)}));
  const PlanResult back = Planner(ceres(true), test::registry()).plan(kStart, line_path(3.0), two);
  EXPECT_TRUE(back.escape);
  EXPECT_EQ(back.status, PlanStatus::kInCollision) << back.report();
  EXPECT_GT(back.validation.first_short_tau, 0.3);
}

TEST(PlannerSafety, APathWhoseOnlyPointIsTheStartIsAtGoal) {
  const StatusField field(World({pole(1.5, 1.2 + 0.3, 0.3)}));  // 1.2 m clearance... at x = 1.5
  GlobalPath path;
  path.waypoints = {kStart};
  const PlanResult r = Planner(ceres(false), test::registry()).plan(kStart, path, field);
  EXPECT_EQ(r.status, PlanStatus::kAtGoal) << r.report();
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.goal.status, GoalStatus::kAtGoal);
  EXPECT_TRUE(r.parameters.isZero()) << "hold position";
}

TEST(PlannerSafety, SuccessfulPlansReportTheirValidation) {
  const PipelineConfig config = test::pipeline("ceres.yaml", test::kS1);
  const Scenario scenario = load_scenario(test::kS1);
  const PlanResult r =
      Planner(config, test::registry()).plan(scenario.start, scenario.path, *create_field(config, test::registry())->snapshot());
  ASSERT_TRUE(r.success) << r.report();
  EXPECT_GE(r.validation.min_clearance, config.robot_radius);
  EXPECT_EQ(r.validation.min_clearance, r.min_clearance_planned);
  EXPECT_EQ(r.validation.unknown_samples, 0);
  EXPECT_EQ(r.validation.unknown_share, 0.0);
  const std::string report = r.report();
  EXPECT_NE(report.find("Robot radius"), std::string::npos) << report;
  EXPECT_NE(report.find("Validation samples"), std::string::npos) << report;
}

// --- Detours ------------------------------------------------------------------------------

TEST(PlannerSafety, ADetourGetsRoundAPoleTheStraightStartRunsInto) {
  // A pole on the straight line: from the straight start the optimiser stays in the pole (its
  // barrier gradient points back along the line), a local minimum. The detour bends the first
  // stage's waypoints through a point beside the pole, and the solve from there goes round.
  const StatusField field(World({pole(1.5, 0.0, 0.3)}));
  const PipelineConfig config = test::pipeline("ceres.yaml", test::kS1);
  PlannerOptions single;
  single.detours = 0;
  const PlanResult paper = Planner(config, test::registry(), single).plan(kStart, line_path(4.0), field);
  ASSERT_EQ(paper.status, PlanStatus::kInCollision) << paper.report();
  EXPECT_LT(paper.validation.min_clearance, 0.0);
  EXPECT_EQ(paper.detours_tried, 0);

  const PlanResult r = Planner(config, test::registry()).plan(kStart, line_path(4.0), field);
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.report();
  EXPECT_EQ(r.detour, 1);
  EXPECT_EQ(r.detours_tried, 1);
  EXPECT_FALSE(r.ends_at_via());
  EXPECT_GE(r.validation.min_clearance, config.robot_radius);
  EXPECT_LT(r.goal_error_m, 0.05);
  EXPECT_NEAR((r.end - r.goal.goal).norm(), 0.0, 1e-12);
  EXPECT_EQ(r.num_waypoints, paper.num_waypoints + 1) << "the via point is one more waypoint";
  EXPECT_NE(r.report().find("Detours"), std::string::npos) << r.report();
}

TEST(PlannerSafety, ADetourThatMeetsAnotherPoleIsBentOnceMoreBesideIt) {
  // Open pole field 10 (examples/scenarios/open_poles.yaml with generator seed 10), one plan over
  // the whole field: the straight line meets a pole, both detours beside it meet another one,
  // and a via point beside that one gets the plan through (the first round alone failed). The
  // paper's free start, as the open_poles_plans bench plans it.
  std::ifstream in(test::example("scenarios/open_poles.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string seed = "seed: 1,";
  ASSERT_NE(text.find(seed), std::string::npos);
  text.replace(text.find(seed), seed.size(), "seed: 10,");
  const Scenario scenario = parse_scenario(text, "open_poles.yaml with seed 10");
  PipelineConfig config = for_scenario(test::pipeline("flight_analytic.yaml"), scenario);
  config.local_window_size = Vec3(14.0, 14.0, 4.0);
  const FieldPtr field = create_field(config, test::registry())->snapshot();
  const PlanResult r = Planner(config, test::registry()).plan(scenario.start, scenario.path, *field);
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.report();
  EXPECT_GT(r.detours_tried, 2) << "the first round's two detours did not pass";
  const GroundTruthPtr truth = scenario.truth();
  for (const TrajectorySample& s : r.sample(400)) {
    EXPECT_GE(truth->distance(s.position), scenario.robot_radius - 1e-6) << s.position.transpose();
  }
}

TEST(PlannerSafety, ADetourMayEndAtItsViaPointShortOfTheGoalWhenAsked) {
  // A wall of three poles across the line, planned from rest: no detour through a via point
  // reaches the goal with the clearance; with detour_to_via the plan ends at the via point.
  const StatusField field(World({pole(1.5, -0.6, 0.25), pole(1.5, 0.0, 0.25), pole(1.5, 0.6, 0.25)}));
  const PipelineConfig config = test::pipeline("ceres.yaml", test::kS1);
  VehicleState rest;
  rest.position = kStart;
  const PlanResult through = Planner(config, test::registry()).plan(rest, line_path(4.0), field);
  ASSERT_EQ(through.status, PlanStatus::kInCollision) << through.report();
  // Two via points beside the middle pole. The gaps between the poles are 0.1 m wide: each
  // detour still comes closest to the middle pole (0.18 m from its axis, within kDetourElsewhere
  // of the first solve's closest point), so no second round bends it beside an outer pole, and
  // the wall still stands (ADetourThatMeetsAnotherPoleIsBentOnceMoreBesideIt has a second round).
  EXPECT_EQ(through.detours_tried, 2);
  EXPECT_EQ(through.detour, 0);
  EXPECT_TRUE(through.parameters.isZero()) << "a failed plan holds position";

  PlannerOptions options;
  options.detour_to_via = true;
  const PlanResult r = Planner(config, test::registry(), options).plan(rest, line_path(4.0), field);
  ASSERT_EQ(r.status, PlanStatus::kOk) << r.report();
  EXPECT_TRUE(r.ends_at_via());
  EXPECT_EQ(r.detour, 1);
  EXPECT_GE(r.validation.min_clearance, config.robot_radius);
  EXPECT_GT((r.end - r.goal.goal).norm(), 0.5) << "short of the local goal";
  EXPECT_LT(r.goal_error_m, 0.05) << "measured to where the trajectory ends";
  // The via point keeps robot_radius + detour_clearance on the exact field.
  EXPECT_GE(World({pole(1.5, -0.6, 0.25), pole(1.5, 0.0, 0.25), pole(1.5, 0.6, 0.25)}).distance(r.end),
            config.robot_radius + options.detour_clearance - 1e-9);
  EXPECT_NE(r.message.find("short of the local goal"), std::string::npos) << r.message;
}

TEST(PlannerSafety, APlanRequestAsksOneCallForDetoursToTheViaPoint) {
  // One planner with the default options: a call that asks for detours to the via point plans
  // what a planner with detour_to_via plans, bit for bit, and the calls around it keep the option.
  const StatusField field(World({pole(1.5, -0.6, 0.25), pole(1.5, 0.0, 0.25), pole(1.5, 0.6, 0.25)}));
  const PipelineConfig config = test::pipeline("ceres.yaml", test::kS1);
  VehicleState rest;
  rest.position = kStart;
  PlannerOptions to_via;
  to_via.detour_to_via = true;
  const PlanResult expected = Planner(config, test::registry(), to_via).plan(rest, line_path(4.0), field);
  ASSERT_TRUE(expected.ends_at_via()) << expected.report();

  Planner planner(config, test::registry());
  PlanRequest ask;
  ask.detour_to_via = true;
  const PlanResult before = planner.plan(rest, line_path(4.0), field);
  const PlanResult asked = planner.plan(rest, line_path(4.0), field, {}, nullptr, ask);
  const PlanResult after = planner.plan(rest, line_path(4.0), field);
  EXPECT_EQ(before.status, PlanStatus::kInCollision) << before.report();
  EXPECT_EQ(after.status, PlanStatus::kInCollision) << "the request is for one call only";
  ASSERT_EQ(asked.status, PlanStatus::kOk) << asked.report();
  EXPECT_TRUE(asked.ends_at_via());
  EXPECT_EQ(asked.parameters, expected.parameters);
  EXPECT_EQ(asked.end, expected.end);
  // A request may also turn the option off for one call.
  PlanRequest refuse;
  refuse.detour_to_via = false;
  EXPECT_EQ(Planner(config, test::registry(), to_via).plan(rest, line_path(4.0), field, {}, nullptr, refuse).status,
            PlanStatus::kInCollision);
}

TEST(PlannerSafety, DetourOptionsAreChecked) {
  for (const auto& set : std::vector<void (*)(PlannerOptions&)>{
           [](PlannerOptions& o) { o.detours = 5; }, [](PlannerOptions& o) { o.detours = -1; },
           [](PlannerOptions& o) { o.detour_clearance = -0.1; },
           [](PlannerOptions& o) { o.detour_max_offset = 0.05; }}) {
    PlannerOptions options;
    set(options);
    EXPECT_THROW(Planner(ceres(false), test::registry(), options), Error);
  }
}

// --- Numerical failure --------------------------------------------------------------------

class NonFinite : public ::testing::TestWithParam<std::pair<const char*, double>> {};

TEST_P(NonFinite, EndsTheStageWithOneClearStatusAndNoGlogOutput) {
  PipelineConfig config = test::pipeline("ceres.yaml", test::kS1);
  test::set_term_param(config, 1, "esdf_barrier", GetParam().first, GetParam().second);
  const Scenario scenario = load_scenario(test::kS1);
  const auto field = create_field(config, test::registry());
  Planner planner(config, test::registry());
  ::testing::internal::CaptureStderr();
  const PlanResult r = planner.plan(scenario.start, scenario.path, *field->snapshot());
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed, "") << "Ceres's glog output";
  EXPECT_EQ(r.status, PlanStatus::kNonFinite) << r.report();
  EXPECT_NE(r.message.find("stage 'main'"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("esdf_barrier"), std::string::npos) << r.message;
  ASSERT_EQ(r.stages.size(), 2u);
  const SolveSummary& main = r.stages[1].summary;
  EXPECT_EQ(main.termination, "non_finite");
  EXPECT_FALSE(main.cost_final < 0.0) << "a sum of squares is never negative: " << main.cost_final;
  EXPECT_FALSE(main.cost_initial < 0.0) << main.cost_initial;
  EXPECT_NE(r.stages[1].non_finite.find("esdf_barrier"), std::string::npos);
  EXPECT_TRUE(r.parameters.isZero());
  EXPECT_EQ(r.report().find("-2.0"), std::string::npos) << r.report();
}

INSTANTIATE_TEST_SUITE_P(Barrier, NonFinite,
                         ::testing::Values(std::make_pair("alpha", 10000.0), std::make_pair("sigma", 1e300)),
                         [](const auto& info) { return std::string(info.param.first); });

/// The S1 pole; the field reads NaN wherever |y| > 0.25 m, which the optimised trajectory
/// reaches only after a few iterations (the straight start line has y = 0).
class NanAsideField final : public DistanceField {
 public:
  Aabb bounds() const override { return Aabb{Vec3::Constant(-100), Vec3::Constant(100)}; }
  std::uint64_t revision() const override { return 1; }
  std::string describe() const override { return "NaN beside the path"; }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      Vec3 g;
      out.distance[i] = std::abs(points(1, i)) > 0.25 ? std::nan("") : world_.distance(points.col(i), &g);
      if (with_gradients) out.gradient.col(i) = g;
      out.status[static_cast<std::size_t>(i)] = PointStatus::kObserved;
    }
  }

 private:
  World world_{{pole(1.5, 0.15, 0.3)}};
};

TEST(PlannerSafety, ANonFiniteFieldValueMidSolveEndsTheStage) {
  const NanAsideField field;
  Planner planner(test::pipeline("ceres.yaml", test::kS1), test::registry());
  const PlanResult r = planner.plan(kStart, line_path(3.0), field);
  EXPECT_EQ(r.status, PlanStatus::kNonFinite) << r.report();
  ASSERT_EQ(r.stages.size(), 2u);
  EXPECT_NE(r.stages[1].non_finite.find("term 'esdf_barrier': the field returned a non-finite distance at world"),
            std::string::npos)
      << r.stages[1].non_finite;
  EXPECT_EQ(r.stages[1].summary.termination, "non_finite");
  EXPECT_LT(r.stages[1].summary.iterations, 50) << "the stage stops at once";
  EXPECT_TRUE(std::isfinite(r.stages[1].summary.cost_final));
}

}  // namespace
}  // namespace c3to
