// furthest_safe_waypoint: every status.

#include "term_support.hpp"

#include <gtest/gtest.h>

namespace c3to {
namespace {

class GoalSelectorTest : public ::testing::Test {
 protected:
  GoalSelectorTest() : field(world()) { selector = create(params()); }
  /// The defaults, but the path's end judged like any other waypoint: the tests' short paths end
  /// at the point they test (PathEndNeedsOnlyTheRobotRadius turns relax_path_end back on).
  static Params params() {
    Params p = Params::defaults(test::registry().find("furthest_safe_waypoint")->schema);
    p.set("relax_path_end", false);
    return p;
  }
  static std::unique_ptr<GoalSelector> create(const Params& p) {
    return test::registry().create<GoalSelector>("furthest_safe_waypoint", p);
  }
  static World world() {
    Primitive pole;
    pole.type = Primitive::Type::kCylinder;
    pole.centre = Vec3(2.5, 0, 1);
    pole.radius = 0.3;
    pole.height = 4;
    return World({pole});
  }
  /// Selects on `on` (default: the pole field).
  LocalGoal select(const Vec3& position, const std::vector<Vec3>& waypoints, const DistanceField* on = nullptr) {
    path.waypoints = waypoints;
    GoalQuery q;
    q.position = position;
    q.path = &path;
    q.window = Aabb::from_centre(position, Vec3(6, 6, 3.2));
    q.field = on ? on : &field;
    q.robot_radius = robot_radius;
    return selector->select(q);
  }
  void use_side_search(double metres) {
    Params p = params();
    p.set("side_search", metres);
    selector = create(p);
  }
  void use_window_exit(bool on) {
    Params p = params();
    p.set("window_exit", on);
    selector = create(p);
  }
  void use_back_to_path() {
    Params p = params();
    p.set("back_to_path", true);
    selector = create(p);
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
  const std::vector<Vec3> path{{0, 0, 1}, {1, 0, 1}, {2, 0, 1}, {2.5, 0.5, 1}};
  // Along the path, every 0.1 m: (1.7, 0) is the last point 0.5 m from the pole (2.5, 0), r 0.3,
  // on the segment before waypoint 2.
  const LocalGoal g = select(Vec3(0, 0, 1), path);
  EXPECT_EQ(g.status, GoalStatus::kSteppedBack);
  EXPECT_EQ(g.waypoint_index, 2);
  EXPECT_NEAR(g.goal.x(), 1.7, 0.1 + 1e-9);  // 1.7 or, rounded below 0.5 m, 1.6
  EXPECT_NEAR(g.goal.y(), 0.0, 1e-12);
  EXPECT_GE(g.clearance, 0.5);
  EXPECT_LT(world().distance(g.goal + Vec3(0.1, 0, 0)), 0.5) << "the furthest safe sample";
  // The paper's step back by waypoints: (2, 0) has 0.2 m clearance, (2.5, 0.5) 0.2 m.
  use_window_exit(false);
  const LocalGoal paper = select(Vec3(0, 0, 1), path);
  EXPECT_EQ(paper.status, GoalStatus::kSteppedBack);
  EXPECT_EQ(paper.waypoint_index, 1);
  EXPECT_EQ(paper.goal, Vec3(1, 0, 1));
}

// A sparse path: two waypoints 10 m apart, the first at the vehicle. Its only in-window waypoint
// is within min_distance, so the paper's rule has no goal; the point where the path leaves the
// window (0.2 m inside its face) is one.
TEST_F(GoalSelectorTest, TheWindowExitPointOfASparsePathIsTheGoal) {
  const Vec3 start(0, 0, 1);
  const LocalGoal g = select(start, {{0, 0, 1}, {0, -10, 1}});  // away from the pole
  ASSERT_TRUE(g.found) << g.message;
  EXPECT_EQ(g.status, GoalStatus::kOk);
  EXPECT_EQ(g.waypoint_index, 1);  // between waypoints 0 and 1: the planner fits waypoint 0, then the goal
  EXPECT_NEAR(g.goal.x(), 0.0, 1e-12);
  EXPECT_NEAR(g.goal.y(), -2.8, 1e-12);  // the window's face at y = -3, less the 0.2 m inset
  EXPECT_NEAR(g.goal.z(), 1.0, 1e-12);
  EXPECT_TRUE(Aabb::from_centre(start, Vec3(6, 6, 3.2)).contains(g.goal));
  EXPECT_NE(g.message.find("exit"), std::string::npos) << g.message;
  EXPECT_EQ(field.calls, 1) << "one batched query for every candidate";

  // Diagonally the path leaves through the nearer face: x = 2.8 (the inset x face) before
  // y = 2.8 (at x = 5.6); the goal lies on the segment and inside the window.
  const LocalGoal diagonal = select(start, {{0, 0, 1}, {-10, 5, 1}});
  ASSERT_TRUE(diagonal.found) << diagonal.message;
  EXPECT_EQ(diagonal.status, GoalStatus::kOk);
  EXPECT_NEAR(diagonal.goal.x(), -2.8, 1e-12);
  EXPECT_NEAR(diagonal.goal.y(), 1.4, 1e-12);
  EXPECT_TRUE(Aabb::from_centre(start, Vec3(6, 6, 3.2)).contains(diagonal.goal));

  // The paper's rule: no goal, as before.
  use_window_exit(false);
  const LocalGoal paper = select(start, {{0, 0, 1}, {0, -10, 1}});
  EXPECT_EQ(paper.status, GoalStatus::kNoSafeGoal);
  EXPECT_NE(paper.message.find("waypoints 0..0"), std::string::npos) << paper.message;
}

// Along a sparse path both waypoints can lie outside the window: the path beside the vehicle is
// in it, and its exit point is the goal.
TEST_F(GoalSelectorTest, BetweenTwoWaypointsOutsideTheWindowThePathBesideTheVehicleLeadsOn) {
  const std::vector<Vec3> sparse{{0, 0, 1}, {10, 0, 1}};
  const Vec3 along(4.0, 0.2, 1);  // the window's x in [1, 7]: neither waypoint is in it
  const LocalGoal g = select(along, sparse);
  ASSERT_TRUE(g.found) << g.message;
  EXPECT_EQ(g.status, GoalStatus::kOk);
  EXPECT_EQ(g.waypoint_index, 1);
  EXPECT_NEAR(g.goal.x(), 6.8, 1e-12);
  EXPECT_NEAR(g.goal.y(), 0.0, 1e-12);
  // Far beside the path (its nearest point outside the window) there is still none.
  EXPECT_EQ(select(Vec3(4.0, 3.5, 1), sparse).status, GoalStatus::kNoWaypointInWindow);
  use_window_exit(false);
  EXPECT_EQ(select(along, sparse).status, GoalStatus::kNoWaypointInWindow);
}

// The exit point inside the pole's clearance: stepping back goes along the segment, every
// sample_spacing, to the last point 0.5 m from the pole, not back to the vehicle's waypoint.
TEST_F(GoalSelectorTest, AnUnsafeExitPointStepsBackAlongTheSegment) {
  const LocalGoal g = select(Vec3(0, 0, 1), {{0, 0, 1}, {10, 0, 1}});  // exit at (2.8, 0): on the pole's surface
  ASSERT_TRUE(g.found) << g.message;
  EXPECT_EQ(g.status, GoalStatus::kSteppedBack);
  EXPECT_EQ(g.waypoint_index, 1);
  EXPECT_NEAR(g.goal.x(), 1.7, 0.1 + 1e-9);  // 2.5 - 0.3 - 0.5, on the 0.1 m samples from waypoint 0
  EXPECT_GE(world().distance(g.goal), 0.5);
  EXPECT_LT(world().distance(g.goal + Vec3(0.1, 0, 0)), 0.5) << "the furthest safe sample";
  // With side_search the unsafe exit point is looked beside first: 0.8 m across the path
  // (sqrt(0.3^2 + 0.8^2) - 0.3 >= 0.5 m; 0.7 m is not).
  use_side_search(1.5);
  const LocalGoal beside = select(Vec3(0, 0, 1), {{0, 0, 1}, {10, 0, 1}});
  ASSERT_TRUE(beside.found) << beside.message;
  EXPECT_EQ(beside.status, GoalStatus::kOk);
  EXPECT_EQ(beside.waypoint_index, 1);
  EXPECT_NEAR(beside.goal.x(), 2.8, 1e-12);
  EXPECT_NEAR(std::abs(beside.goal.y()), 0.8, 1e-9);
  EXPECT_GE(world().distance(beside.goal), 0.5 - 1e-9);
}

// The last in-window waypoint lies between the inset window and the window's face: the segment
// after it never enters the inset window, so there is no exit point and that waypoint is the goal.
TEST_F(GoalSelectorTest, NoExitPointBeyondAWaypointInTheWindowsInset) {
  const LocalGoal g = select(Vec3(0, 0, 1), {{0, 0, 1}, {-2.9, 0, 1}, {-10, 0, 1}});
  ASSERT_TRUE(g.found) << g.message;
  EXPECT_EQ(g.status, GoalStatus::kOk);
  EXPECT_EQ(g.waypoint_index, 1);
  EXPECT_EQ(g.goal, Vec3(-2.9, 0, 1));
}

// side_search: the unsafe furthest waypoint (on the pole's axis line, 0.2 m from its surface) is
// replaced by the nearest safe point beside it, not by a waypoint stepped back along the path.
TEST_F(GoalSelectorTest, SideSearchLooksBesideAnUnsafeWaypointBeforeSteppingBack) {
  use_side_search(1.5);
  const Vec3 unsafe(2.0, 0, 1);  // 0.2 m from the pole at (2.5, 0), radius 0.3
  const LocalGoal g = select(Vec3(0, 0, 1), {{0, 0, 1}, {1, 0, 1}, unsafe});
  ASSERT_TRUE(g.found) << g.message;
  EXPECT_EQ(g.status, GoalStatus::kOk);
  EXPECT_EQ(g.waypoint_index, 2);
  EXPECT_GE(g.clearance, 0.5);
  EXPECT_GE(world().distance(g.goal), 0.5 - 1e-9);
  // The nearest safe point beside it, in sample_spacing (0.1 m) steps: across the path, the
  // pole's clearance reaches 0.5 m at sqrt(0.8^2 - 0.5^2) = 0.62 m from the axis line.
  EXPECT_NEAR((g.goal - unsafe).norm(), 0.7, 1e-9);
  EXPECT_NEAR(g.goal.x(), unsafe.x(), 1e-9);
  // Off (the default): the paper's step back.
  selector = create(params());
  EXPECT_EQ(select(Vec3(0, 0, 1), {{0, 0, 1}, {1, 0, 1}, unsafe}).status, GoalStatus::kSteppedBack);
}

// Over a low box (S2's) the way up is nearer (0.2 m) than the way round (1.4 m), but the
// side search takes the way round: the LiDAR's rings see beside the vehicle, not above it.
TEST_F(GoalSelectorTest, SideSearchLooksLeftAndRightBeforeUpAndDown) {
  Primitive box;
  box.type = Primitive::Type::kBox;
  box.centre = Vec3(2.5, 0, 0.6);
  box.size = Vec3(0.6, 2.0, 1.2);
  const World low_box({box});
  test::RecordingField box_field(low_box);
  use_side_search(1.5);
  const std::vector<Vec3> over_the_box = {{0, 0, 1.5}, {1, 0, 1.5}, {2.5, 0, 1.5}};  // the last 0.3 m above it
  const LocalGoal g = select(Vec3(0, 0, 1.5), over_the_box, &box_field);
  ASSERT_TRUE(g.found) << g.message;
  EXPECT_EQ(g.waypoint_index, 2);
  EXPECT_NEAR(g.goal.z(), 1.5, 1e-9);
  EXPECT_NEAR(std::abs(g.goal.y()), 1.4, 1e-9);  // sqrt((1.4 - 1)^2 + 0.3^2) = 0.5 m from the box
  EXPECT_GE(low_box.distance(g.goal), 0.5 - 1e-9);
  // With no way round within side_search, the way up.
  use_side_search(1.0);
  const LocalGoal up = select(Vec3(0, 0, 1.5), over_the_box, &box_field);
  ASSERT_TRUE(up.found) << up.message;
  EXPECT_NEAR(up.goal.z(), 1.7, 1e-9);
  EXPECT_NEAR(up.goal.y(), 0.0, 1e-9);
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

// A vehicle carried above the path (its window, 3.2 m high, no longer holds a waypoint) flies
// back towards it with back_to_path: the goal is the window's point nearest the nearest waypoint,
// 0.2 m inside its faces; without it there is no goal.
TEST_F(GoalSelectorTest, BackToThePathFromAboveIt) {
  const std::vector<Vec3> path{{0, -2, 1}, {0, -1, 1}, {1, -1, 1}};
  const Vec3 above(0, -1, 3.0);  // window z in [1.4, 4.6]: every waypoint is below it
  EXPECT_EQ(select(above, path).status, GoalStatus::kNoWaypointInWindow);
  use_back_to_path();
  const LocalGoal g = select(above, path);
  ASSERT_TRUE(g.found) << g.message;
  EXPECT_EQ(g.status, GoalStatus::kBackToPath);
  EXPECT_EQ(g.waypoint_index, -1);
  EXPECT_NEAR(g.goal.x(), 0.0, 1e-12);
  EXPECT_NEAR(g.goal.y(), -1.0, 1e-12);
  EXPECT_NEAR(g.goal.z(), 1.4 + 0.2, 1e-12);
  EXPECT_GE(g.clearance, robot_radius + 0.2);
  EXPECT_STREQ(to_string(g.status), "back_to_path");
  // A path beyond the pole: every way back ends 0.2 m inside the window, at (2.8, 0, 1), inside
  // the pole's clearance, so there is still no goal, and the message says why.
  const LocalGoal blocked = select(Vec3(0, 0, 1), {{3.5, 0, 1}, {4, 0, 1}});
  EXPECT_FALSE(blocked.found);
  EXPECT_EQ(blocked.status, GoalStatus::kNoWaypointInWindow);
  EXPECT_NE(blocked.message.find("no way back"), std::string::npos) << blocked.message;
  // Above the pole the point below the nearest waypoint is not safe: the next one's is.
  const LocalGoal on = select(Vec3(2.5, 0, 3.0), {{2.5, 0, 1}, {4.5, 0, 1}});
  ASSERT_TRUE(on.found) << on.message;
  EXPECT_EQ(on.status, GoalStatus::kBackToPath);
  EXPECT_NEAR(on.goal.x(), 4.5, 1e-12);
  EXPECT_NEAR(on.goal.z(), 1.6, 1e-12);
}

TEST_F(GoalSelectorTest, ThePathEndingAtTheVehicleIsAtGoal) {
  const LocalGoal g = select(Vec3(0, 0, 1), {{-1, 0, 1}, {0, 0, 1}});
  EXPECT_EQ(g.status, GoalStatus::kAtGoal) << g.message;
  EXPECT_TRUE(g.found);
  EXPECT_EQ(g.goal, Vec3(0, 0, 1));
  EXPECT_NEAR(g.clearance, 2.2, 1e-9);  // the pole's surface is 2.2 m away
  // The same inside the pole is no safe goal, not a place to hold.
  EXPECT_EQ(select(Vec3(2.4, 0, 1), {{2.5, 0, 1}}).status, GoalStatus::kNoSafeGoal);
}

TEST_F(GoalSelectorTest, TheRobotRadiusRaisesTheRequiredClearance) {
  // (2, 0.7) has 0.56 m clearance: a goal for a 0.3 m robot (needs 0.5), not for a 0.4 m one.
  const std::vector<Vec3> path = {{0, 0, 1}, {1, 0.4, 1}, {2, 0.7, 1}};
  EXPECT_EQ(select(Vec3(0, 0, 1), path).waypoint_index, 2);
  robot_radius = 0.4;
  const LocalGoal g = select(Vec3(0, 0, 1), path);
  EXPECT_EQ(g.status, GoalStatus::kSteppedBack);
  EXPECT_EQ(g.waypoint_index, 2);  // a point of the segment before waypoint 2
  EXPECT_GE(g.clearance, 0.6);
  EXPECT_LT((g.goal - path[2]).norm(), (path[2] - path[1]).norm());
  use_window_exit(false);
  EXPECT_EQ(select(Vec3(0, 0, 1), path).waypoint_index, 1);
}

// The mission's goal 0.45 m above a floor, for a 0.3 m robot: no goal beside it (side search)
// or behind it (stepping back) can end a flight there, so the path's end needs only the robot
// radius; min_clearance still keeps every other waypoint away from the floor.
TEST_F(GoalSelectorTest, PathEndNeedsOnlyTheRobotRadius) {
  Primitive floor;
  floor.type = Primitive::Type::kBox;
  floor.centre = Vec3(0, 0, -0.5);
  floor.size = Vec3(20, 20, 1);
  test::RecordingField floor_field(World({floor}));
  const std::vector<Vec3> down_to_the_goal = {{0, 0, 1.5}, {1, 0, 1.0}, {2, 0, 0.45}};
  Params p = params();
  p.set("side_search", 2.0);
  p.set("relax_path_end", true);
  selector = create(p);
  const LocalGoal g = select(Vec3(0, 0, 1.5), down_to_the_goal, &floor_field);
  ASSERT_TRUE(g.found) << g.message;
  EXPECT_EQ(g.status, GoalStatus::kOk) << g.message;
  EXPECT_EQ(g.goal, down_to_the_goal.back());
  EXPECT_NEAR(g.clearance, 0.45, 1e-9);
  // A waypoint as low before the path's end is no goal: the one above the floor is.
  const LocalGoal before = select(Vec3(0, 0, 1.5), {{0, 0, 1.5}, {1, 0, 0.45}, {2, 0, 1.5}}, &floor_field);
  ASSERT_TRUE(before.found) << before.message;
  EXPECT_GE(before.clearance, robot_radius + 0.2) << before.message;
  // The paper's rule: the goal moves up off the floor, away from the mission's goal.
  p.set("relax_path_end", false);
  selector = create(p);
  const LocalGoal paper = select(Vec3(0, 0, 1.5), down_to_the_goal, &floor_field);
  ASSERT_TRUE(paper.found) << paper.message;
  EXPECT_GE(paper.clearance, robot_radius + 0.2) << paper.message;
  EXPECT_GT((paper.goal - down_to_the_goal.back()).norm(), 0.04) << paper.message;
}

TEST_F(GoalSelectorTest, UsesTheNearestWaypointItIsGiven) {
  path.waypoints = {{0, 0, 1}, {1, 0, 1}, {1.5, 1.5, 1}};
  GoalQuery q;
  q.position = Vec3(0, 0, 1);
  q.path = &path;
  q.window = Aabb::from_centre(q.position, Vec3(6, 6, 3.2));
  q.field = &field;
  q.robot_radius = robot_radius;
  q.nearest_waypoint = 2;  // the caller's answer is used as it is
  const LocalGoal g = selector->select(q);
  EXPECT_EQ(g.waypoint_index, 2) << g.message;
}

/// The pole world with every point at x > 1.2 unknown (read as free, 5 m).
class HalfKnownField final : public DistanceField {
 public:
  Aabb bounds() const override { return Aabb{Vec3::Constant(-100), Vec3::Constant(100)}; }
  std::uint64_t revision() const override { return 1; }
  std::string describe() const override { return "half known"; }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool) const override {
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      const bool unknown = points(0, i) > 1.2;
      out.distance[i] = unknown ? 5.0 : 1.0;
      out.status[static_cast<std::size_t>(i)] = unknown ? PointStatus::kUnknown : PointStatus::kObserved;
    }
  }
};

TEST_F(GoalSelectorTest, UnknownWaypointsAreNoGoalsUnlessUnknownIsFree) {
  const HalfKnownField half;
  path.waypoints = {{0, 0, 1}, {1, 0, 1}, {2, 0, 1}, {2.5, 0, 1}};
  GoalQuery q;
  q.position = Vec3(0, 0, 1);
  q.path = &path;
  q.window = Aabb::from_centre(q.position, Vec3(6, 6, 3.2));
  q.field = &half;
  const LocalGoal known = selector->select(q);
  EXPECT_EQ(known.status, GoalStatus::kSteppedBack);
  EXPECT_EQ(known.waypoint_index, 2);  // the last known point before waypoint 2
  EXPECT_LE(known.goal.x(), 1.2);
  EXPECT_GT(known.goal.x(), 1.1 - 1e-9);
  q.unknown_is_free = true;
  EXPECT_EQ(selector->select(q).waypoint_index, 3);
  // A sparse path's exit point in unknown space: back along the segment to known space.
  path.waypoints = {{0, 0, 1}, {10, 0, 1}};
  q.unknown_is_free = false;
  const LocalGoal sparse = selector->select(q);
  ASSERT_TRUE(sparse.found) << sparse.message;
  EXPECT_EQ(sparse.status, GoalStatus::kSteppedBack);
  EXPECT_EQ(sparse.waypoint_index, 1);
  EXPECT_LE(sparse.goal.x(), 1.2);
  EXPECT_GT(sparse.goal.x(), 1.1 - 1e-9);
  // The paper's rule by waypoints.
  use_window_exit(false);
  path.waypoints = {{0, 0, 1}, {1, 0, 1}, {2, 0, 1}, {2.5, 0, 1}};
  EXPECT_EQ(selector->select(q).waypoint_index, 1);
}

}  // namespace
}  // namespace c3to
