// furthest_safe_waypoint: every status.

#include "term_support.hpp"

#include <gtest/gtest.h>

namespace c3to {
namespace {

class GoalSelectorTest : public ::testing::Test {
 protected:
  GoalSelectorTest() : field(world()) {
    selector = test::registry().create<GoalSelector>(
        "furthest_safe_waypoint", Params::defaults(test::registry().find("furthest_safe_waypoint")->schema));
  }
  static World world() {
    Primitive pole;
    pole.type = Primitive::Type::kCylinder;
    pole.centre = Vec3(2.5, 0, 1);
    pole.radius = 0.3;
    pole.height = 4;
    return World({pole});
  }
  LocalGoal select(const Vec3& position, const std::vector<Vec3>& waypoints) {
    path.waypoints = waypoints;
    GoalQuery q;
    q.position = position;
    q.path = &path;
    q.window = Aabb::from_centre(position, Vec3(6, 6, 3.2));
    q.field = &field;
    q.robot_radius = robot_radius;
    return selector->select(q);
  }

  test::RecordingField field;
  std::unique_ptr<GoalSelector> selector;
  GlobalPath path;
  double robot_radius = 0.3;  // with the default min_clearance 0.2 a goal needs 0.5 m
};

TEST_F(GoalSelectorTest, FurthestWaypointInsideTheWindow) {
  const LocalGoal g = select(Vec3(0, 0, 1), {{-1, 0, 1}, {0, 0, 1}, {1, 1, 1}, {2, 2, 1}, {3, 2, 1}, {4, 2, 1}});
  EXPECT_TRUE(g.found);
  EXPECT_EQ(g.status, GoalStatus::kOk);
  EXPECT_EQ(g.waypoint_index, 4);  // x = 4 is outside the 6 m window centred on x = 0
  EXPECT_EQ(field.calls, 1) << "one batched query for the in-window waypoints";
}

TEST_F(GoalSelectorTest, StepsBackFromAnUnsafeWaypoint) {
  const LocalGoal g = select(Vec3(0, 0, 1), {{0, 0, 1}, {1, 0, 1}, {2, 0, 1}, {2.5, 0.5, 1}});
  EXPECT_EQ(g.status, GoalStatus::kSteppedBack);
  EXPECT_EQ(g.waypoint_index, 1);  // (2, 0) has 0.2 m clearance, (2.5, 0.5) 0.2 m
  EXPECT_GE(g.clearance, 0.5);
}

TEST_F(GoalSelectorTest, LargestClearanceWhenNoWaypointIsSafe) {
  // Both waypoints are within 0.2 m of the pole; the path from the vehicle to them is not.
  const LocalGoal g = select(Vec3(1.2, 0, 1), {{2.0, 0, 1}, {2.5, 0.4, 1}});
  EXPECT_EQ(g.status, GoalStatus::kBestClearance);
  EXPECT_TRUE(g.found);
  EXPECT_EQ(g.waypoint_index, -1);
  EXPECT_GT(g.clearance, robot_radius);
}

TEST_F(GoalSelectorTest, LargestClearanceMustExceedTheRobotRadius) {
  // From 1.7 m the best path point (2.0, 0) has 0.2 m: clear of the pole, not of a 0.3 m robot.
  const LocalGoal g = select(Vec3(1.7, 0, 1), {{2.0, 0, 1}, {2.5, 0.4, 1}});
  EXPECT_EQ(g.status, GoalStatus::kNoSafeGoal) << g.message;
  robot_radius = 0.1;
  const LocalGoal small = select(Vec3(1.7, 0, 1), {{2.0, 0, 1}, {2.5, 0.4, 1}});
  EXPECT_EQ(small.status, GoalStatus::kBestClearance) << small.message;
  EXPECT_GT(small.clearance, 0.1);
}

TEST_F(GoalSelectorTest, NoSafeGoalInsideAnObstacle) {
  const LocalGoal g = select(Vec3(2.4, 0, 1), {{2.5, 0, 1}, {2.6, 0.05, 1}});
  EXPECT_FALSE(g.found);
  EXPECT_EQ(g.status, GoalStatus::kNoSafeGoal);
}

TEST_F(GoalSelectorTest, InvalidPaths) {
  EXPECT_EQ(select(Vec3(0, 0, 1), {}).status, GoalStatus::kInvalidPath);
  EXPECT_EQ(select(Vec3(0, 0, 1), {{0, 0, 1}, {1, std::nan(""), 1}}).status, GoalStatus::kInvalidPath);
  EXPECT_EQ(select(Vec3(0, 0, 1), {{10, 0, 1}, {11, 0, 1}}).status, GoalStatus::kNoWaypointInWindow);
}

}  // namespace
}  // namespace c3to
