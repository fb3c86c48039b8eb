// The planner's first steps on their own: the start check (collision, escape, unknown space,
// bounds), goal selection's statuses and the waypoints collected for the fit.

#include "planner/start_goal.hpp"

#include "planner_support.hpp"
#include "unit_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace c3to {
namespace {

using unit::Call;
using unit::SpheresField;

PipelineConfig radius(double robot_radius, bool unknown_is_free = false) {
  PipelineConfig config;
  config.robot_radius = robot_radius;
  config.unknown_is_free = unknown_is_free;
  config.field.plugin = "spheres";
  return config;
}

TEST(StartCheck, AStartInsideAnObstacleIsInCollision) {
  const SpheresField field({{Vec3::Zero(), 1.0}});
  Call c(Vec3(0.5, 0.0, 0.0), {}, field);
  planner::FieldScratch scratch;
  EXPECT_FALSE(planner::check_start(c.call, radius(0.3), true, scratch));
  EXPECT_EQ(c.result.status, PlanStatus::kStartInCollision);
  EXPECT_NEAR(c.result.start_clearance, -0.5, 1e-12);
  EXPECT_NE(c.result.message.find("inside an obstacle"), std::string::npos) << c.result.message;
  EXPECT_FALSE(c.result.escape);
}

TEST(StartCheck, AStartWithinTheRadiusIsAnEscapeOnlyWhenEscapesAreOn) {
  const SpheresField field({{Vec3::Zero(), 1.0}});
  planner::FieldScratch scratch;
  Call escape(Vec3(1.1, 0.0, 0.0), {}, field);
  EXPECT_TRUE(planner::check_start(escape.call, radius(0.3), true, scratch));
  EXPECT_TRUE(escape.result.escape);
  Call paper(Vec3(1.1, 0.0, 0.0), {}, field);
  EXPECT_FALSE(planner::check_start(paper.call, radius(0.3), false, scratch));
  EXPECT_EQ(paper.result.status, PlanStatus::kStartInCollision);
  EXPECT_NE(paper.result.message.find("closer than the robot radius"), std::string::npos) << paper.result.message;
  Call clear(Vec3(1.5, 0.0, 0.0), {}, field);
  EXPECT_TRUE(planner::check_start(clear.call, radius(0.3), true, scratch));
  EXPECT_FALSE(clear.result.escape);
}

TEST(StartCheck, AnUnknownStartFailsUnlessUnknownIsFree) {
  const SpheresField field({}, 0.0);
  planner::FieldScratch scratch;
  Call unknown(Vec3(1.0, 0.0, 0.0), {}, field);
  EXPECT_FALSE(planner::check_start(unknown.call, radius(0.3), true, scratch));
  EXPECT_EQ(unknown.result.status, PlanStatus::kStartUnknown);
  EXPECT_NE(unknown.result.message.find("unknown_is_free"), std::string::npos) << unknown.result.message;
  Call free_space(Vec3(1.0, 0.0, 0.0), {}, field);
  EXPECT_TRUE(planner::check_start(free_space.call, radius(0.3, true), true, scratch));
}

TEST(StartCheck, AStartOutsideTheBoundsNamesTheBoundsToWiden) {
  const SpheresField field({});
  planner::FieldScratch scratch;
  Call c(Vec3(60.0, 0.0, 0.0), {}, field);
  EXPECT_FALSE(planner::check_start(c.call, radius(0.3), true, scratch));
  EXPECT_EQ(c.result.status, PlanStatus::kStartUnknown);
  EXPECT_NE(c.result.message.find("outside the field's bounds"), std::string::npos) << c.result.message;
  EXPECT_NE(c.result.message.find("field 'spheres'"), std::string::npos) << c.result.message;
}

TEST(StartCheck, ANonFiniteStartStateIsInvalid) {
  const SpheresField field({});
  planner::FieldScratch scratch;
  Call c(Vec3::Zero(), {}, field);
  c.state.velocity = Vec3(std::nan(""), 0.0, 0.0);
  c.call.fixed_start = true;
  EXPECT_FALSE(planner::check_start(c.call, radius(0.3), true, scratch));
  EXPECT_EQ(c.result.status, PlanStatus::kInvalidStart);
}

/// Answers every query with one goal and records the query.
class FixedGoal final : public GoalSelector {
 public:
  explicit FixedGoal(LocalGoal goal) : goal_(std::move(goal)) {}
  LocalGoal select(const GoalQuery& query) const override {
    nearest = query.nearest_waypoint;
    return goal_;
  }
  mutable int nearest = -2;

 private:
  LocalGoal goal_;
};

LocalGoal goal_at(const Vec3& p, int waypoint_index, GoalStatus status = GoalStatus::kOk) {
  LocalGoal g;
  g.found = status == GoalStatus::kOk || status == GoalStatus::kAtGoal;
  g.goal = p;
  g.waypoint_index = waypoint_index;
  g.status = status;
  return g;
}

TEST(SelectGoal, GivesTheSelectorTheNearestWaypointAndMapsItsStatus) {
  const SpheresField field({});
  const std::vector<Vec3> path{Vec3(-3, 0, 0), Vec3(0.2, 0, 0), Vec3(2, 0, 0)};
  Call ok(Vec3::Zero(), path, field);
  FixedGoal selector(goal_at(Vec3(2, 0, 0), 2));
  EXPECT_TRUE(planner::select_goal(ok.call, radius(0.3), selector));
  EXPECT_EQ(ok.call.nearest, 1);
  EXPECT_EQ(selector.nearest, 1);

  Call none(Vec3::Zero(), path, field);
  FixedGoal outside(goal_at(Vec3::Zero(), -1, GoalStatus::kNoWaypointInWindow));
  EXPECT_FALSE(planner::select_goal(none.call, radius(0.3), outside));
  EXPECT_EQ(none.result.status, PlanStatus::kNoWaypointInWindow);

  Call there(Vec3(2, 0, 0), path, field);
  FixedGoal at_start(goal_at(Vec3(2, 0, 0), 2));
  EXPECT_FALSE(planner::select_goal(there.call, radius(0.3), at_start));
  EXPECT_EQ(there.result.status, PlanStatus::kAtGoal) << "a goal at the start: hold position";
}

TEST(CollectWaypoints, SkipsTheNearestWaypointBehindTheStartAndEndsAtTheGoal) {
  const SpheresField field({});
  Call c(Vec3::Zero(), {Vec3(-1, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)}, field);
  c.result.goal = goal_at(Vec3(3, 0, 0), 3);
  c.call.nearest = 0;  // (-1, 0, 0): behind the start
  PlanningContext context;
  planner::collect_waypoints(c.call, context);
  ASSERT_EQ(context.waypoints.size(), 3u);
  EXPECT_EQ(context.waypoints[0], Vec3(1, 0, 0));
  EXPECT_EQ(context.waypoints[2], Vec3(3, 0, 0));
  EXPECT_NEAR(context.waypoint_taus[0], 1.0 / 3.0, 1e-12);
  EXPECT_EQ(context.waypoint_taus[2], 1.0);
  EXPECT_NEAR(context.chord_length, 3.0, 1e-12);
  EXPECT_TRUE(context.goal_is_final);

  c.result.goal = goal_at(Vec3(1.5, 0, 0), 2);  // on the way: not the mission's end
  planner::collect_waypoints(c.call, context);
  ASSERT_EQ(context.waypoints.size(), 2u);
  EXPECT_FALSE(context.goal_is_final);
}

}  // namespace
}  // namespace c3to
