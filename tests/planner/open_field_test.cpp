// Poles in the open (no floor, no walls) and a sparse global path, planned with the example
// pipelines as they are: the analytic field is known beside its primitives' box (the start lies
// outside it), and the goal selector finds goals on a path of two waypoints 10 m apart (the
// points where it leaves the local window, or before them along it).

#include "planner_support.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <string>

namespace c3to {
namespace {

Primitive pole(double x, double y) {
  Primitive p;
  p.type = Primitive::Type::kCylinder;
  p.centre = Vec3(x, y, 1.5);
  p.radius = 0.4;
  p.height = 3.0;
  return p;
}

/// Four poles, 1.3 m gaps between the first two; the third stands on the path.
World four_poles() { return World({pole(2.5, -1.05), pole(2.5, 1.05), pole(5.0, 0.0), pole(7.5, 0.8)}); }

const Vec3 kStart(0, 0, 1.5);

GlobalPath sparse_path() {
  GlobalPath path;
  path.waypoints = {kStart, Vec3(10, 0, 1.5)};
  return path;
}

class OpenField : public ::testing::TestWithParam<const char*> {
 protected:
  // One file per process: ctest runs the cases of this fixture in parallel processes.
  OpenField() : world_file_(::testing::TempDir() + "/open_field_four_poles_" + std::to_string(getpid()) + ".yaml") {
    save_world_file(four_poles(), world_file_);
  }
  PipelineConfig config() const { return test::pipeline(GetParam(), world_file_); }

  struct Plan {
    PlanResult result;
    TrajectoryMetrics metrics;
  };
  Plan plan(const PipelineConfig& config, const Vec3& from) const {
    const auto field = create_field(config, test::registry());
    Planner planner(config, test::registry());
    Plan p;
    p.result = planner.plan(from, sparse_path(), *field->snapshot());
    if (p.result.success) p.metrics = measure(p.result.sample(401), p.result.goal.goal, AnalyticGroundTruth(four_poles()));
    return p;
  }

  std::string world_file_;
};

TEST_P(OpenField, TheStartBesideThePolesIsKnownSpace) {
  const auto field = create_field(config(), test::registry());
  ASSERT_FALSE(field->snapshot()->bounds().contains(kStart)) << "the start lies outside the primitives' box";
  FieldSamples s;
  field->snapshot()->evaluate(Points(kStart), s, false);
  EXPECT_EQ(s.status[0], PointStatus::kObserved);
  EXPECT_NEAR(s.distance[0], four_poles().distance(kStart), 1e-12);
}

TEST_P(OpenField, TheFirstPlanFliesToTheWindowExitPoint) {
  const Plan p = plan(config(), kStart);
  ASSERT_TRUE(p.result.success) << p.result.report();
  EXPECT_EQ(p.result.status, PlanStatus::kOk);
  EXPECT_EQ(p.result.goal.status, GoalStatus::kOk) << p.result.goal.message;
  EXPECT_EQ(p.result.goal.waypoint_index, 1);
  // 0.2 m inside the window's x face (x = 3), on the path.
  EXPECT_NEAR(p.result.goal.goal.x(), 2.8, 1e-9);
  EXPECT_NEAR(p.result.goal.goal.y(), 0.0, 1e-9);
  EXPECT_TRUE(Aabb::from_centre(kStart, Vec3(6.0, 6.0, 3.2)).contains(p.result.goal.goal));
  EXPECT_LT(p.metrics.goal_error_m, 0.05) << p.result.report();
  EXPECT_GT(p.metrics.min_clearance_m, 0.3) << p.result.report();  // the pipelines' robot radius
}

// Between the first two poles the exit point (5.3, 0) lies inside the third: the goal steps back
// along the segment to the last point 0.5 m from it.
TEST_P(OpenField, AnUnsafeExitPointStepsBackAlongTheSparsePath) {
  const Vec3 between(2.5, 0, 1.5);
  const Plan p = plan(config(), between);
  ASSERT_TRUE(p.result.success) << p.result.report();
  EXPECT_EQ(p.result.goal.status, GoalStatus::kSteppedBack) << p.result.goal.message;
  EXPECT_EQ(p.result.goal.waypoint_index, 1);
  EXPECT_GT(p.result.goal.goal.x(), between.x() + 1.0);
  EXPECT_LE(p.result.goal.goal.x(), 5.0 - 0.4 - 0.5 + 1e-9);
  EXPECT_GE(four_poles().distance(p.result.goal.goal), 0.5);
  EXPECT_GT(p.metrics.min_clearance_m, 0.3) << p.result.report();
}

// Half way along the first 10 m segment neither waypoint is in the window: the path beside the
// vehicle leads on to its exit point, past the pole standing on the path.
TEST_P(OpenField, AlongTheSegmentBetweenWaypointsOutsideTheWindow) {
  const Vec3 along(4.0, 0, 1.5);
  const Plan p = plan(config(), along);
  ASSERT_TRUE(p.result.goal.found) << p.result.report();
  EXPECT_EQ(p.result.goal.status, GoalStatus::kOk) << p.result.goal.message;
  EXPECT_EQ(p.result.goal.waypoint_index, 1);
  EXPECT_NEAR(p.result.goal.goal.x(), 6.8, 1e-9);
  ASSERT_TRUE(p.result.success) << p.result.report();
  EXPECT_GT(p.metrics.min_clearance_m, 0.3) << p.result.report();
}

// The paper's rule on the same path: the only in-window waypoint is the start, so no goal.
TEST_P(OpenField, ThePapersFurthestInWindowWaypointHasNoGoalOnASparsePath) {
  PipelineConfig paper = config();
  paper.goal_selector.params.set("window_exit", false);
  const Plan p = plan(paper, kStart);
  EXPECT_EQ(p.result.status, PlanStatus::kNoSafeGoal) << p.result.report();
  EXPECT_NE(p.result.message.find("waypoints 0..0"), std::string::npos) << p.result.message;
}

INSTANTIATE_TEST_SUITE_P(Pipelines, OpenField, ::testing::Values("ceres.yaml", "nlopt_lbfgs.yaml"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           return std::string(info.param).substr(0, std::string(info.param).find('.'));
                         });

}  // namespace
}  // namespace c3to
