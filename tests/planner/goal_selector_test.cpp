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
    return selector->select(q);
  }

  test::RecordingField field;
  std::unique_ptr<GoalSelector> selector;
  GlobalPath path;
};

TEST_F(GoalSelectorTest, FurthestWaypointInsideTheWindow) {
  const LocalGoal g = select(Vec3(0, 0, 1), {{-1, 0, 1}, {0, 0, 1}, {1, 1, 1}, {2, 2, 1}, {3, 2, 1}, {4, 2, 1}});
  EXPECT_TRUE(g.found);
  EXPECT_EQ(g.status, "ok");
  EXPECT_EQ(g.waypoint_index, 4);  // x = 4 is outside the 6 m window centred on x = 0
  EXPECT_EQ(field.calls, 1) << "one batched query for the in-window waypoints";
}

TEST_F(GoalSelectorTest, StepsBackFromAnUnsafeWaypoint) {
  const LocalGoal g = select(Vec3(0, 0, 1), {{0, 0, 1}, {1, 0, 1}, {2, 0, 1}, {2.5, 0.5, 1}});
  EXPECT_EQ(g.status, "stepped_back");
  EXPECT_EQ(g.waypoint_index, 1);  // (2, 0) has 0.2 m clearance, (2.5, 0.5) 0.2 m
  EXPECT_GE(g.clearance, 0.5);
}

TEST_F(GoalSelectorTest, LargestClearanceWhenNoWaypointIsSafe) {
  const LocalGoal g = select(Vec3(1.7, 0, 1), {{2.0, 0, 1}, {2.5, 0.4, 1}});
  EXPECT_EQ(g.status, "best_clearance");
  EXPECT_TRUE(g.found);
  EXPECT_GT(g.clearance, 0.0);
  EXPECT_LT(g.clearance, 0.5);
}

TEST_F(GoalSelectorTest, NoSafeGoalInsideAnObstacle) {
  const LocalGoal g = select(Vec3(2.4, 0, 1), {{2.5, 0, 1}, {2.6, 0.05, 1}});
  EXPECT_FALSE(g.found);
  EXPECT_EQ(g.status, "no_safe_goal");
}

TEST_F(GoalSelectorTest, InvalidPaths) {
  EXPECT_EQ(select(Vec3(0, 0, 1), {}).status, "invalid_path");
  EXPECT_EQ(select(Vec3(0, 0, 1), {{0, 0, 1}, {1, std::nan(""), 1}}).status, "invalid_path");
  EXPECT_EQ(select(Vec3(0, 0, 1), {{10, 0, 1}, {11, 0, 1}}).status, "no_waypoint_in_window");
}

}  // namespace
}  // namespace c3to
