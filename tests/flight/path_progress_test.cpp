// Progress along the global path: the length left from the vehicle's projection, which follows
// the vehicle along the path and does not jump to another leg that passes near it.

#include "flight/path_progress.hpp"

#include "c3to/error.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace c3to {
namespace {

TEST(PathProgress, ALoopIsProgressWhileTheGoalGetsFarther) {
  // Out 10 m along x, 2 m over, back to 1 m from the start: the goal is 2.2 m from the start.
  const std::vector<Vec3> path{Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(10, 2, 0), Vec3(1, 2, 0)};
  flight::PathProgress progress;
  progress.reset(path, Vec3(0, 0, 0));
  EXPECT_DOUBLE_EQ(progress.length(), 21.0);
  EXPECT_DOUBLE_EQ(progress.remaining(), 21.0);
  double previous = progress.remaining();
  Vec3 position(0, 0, 0);
  // Fly the loop 0.1 m at a time, 0.3 m off the path: the length left shrinks at every step.
  for (double s = 0.1; s <= 21.0; s += 0.1) {
    Vec3 on;
    if (s <= 10.0) on = Vec3(s, -0.3, 0);
    else if (s <= 12.0) on = Vec3(10.3, s - 10.0, 0);
    else on = Vec3(10.0 - (s - 12.0), 2.3, 0);
    const double step = (on - position).norm();
    position = on;
    const double left = progress.update(position, step + 1.0);
    EXPECT_LT(left, previous) << "at arc " << s;
    EXPECT_NEAR(left, 21.0 - s, 0.35) << "at arc " << s;
    previous = left;
  }
}

TEST(PathProgress, TheReturnLegPassingNearTheVehicleIsNotTakenForProgress) {
  // The return leg passes 1 m from the outbound leg.
  const std::vector<Vec3> path{Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(10, 1, 0), Vec3(0, 1, 0)};
  flight::PathProgress progress;
  progress.reset(path, Vec3(0, 0, 0));
  // The vehicle drifts towards the return leg at x = 3: it is nearer that leg (0.4 m) than its
  // own (0.6 m), but 14 m of arc away from it.
  for (int i = 0; i <= 30; ++i) progress.update(Vec3(0.1 * i, 0.02 * i, 0), 1.1);
  EXPECT_NEAR(progress.arc(), 3.0, 1e-9);
  EXPECT_NEAR(progress.remaining(), 18.0, 1e-9);
  // A fresh start at the same place takes the nearest point of the whole path: the return leg.
  progress.reset(path, Vec3(3, 0.6, 0));
  EXPECT_NEAR(progress.arc(), 18.0, 1e-9);
}

TEST(PathProgress, AheadIsTheStretchInTheWindowFromTheProjection) {
  // Out 10 m and back 1 m beside the outbound leg, waypoints every metre.
  std::vector<Vec3> path;
  for (int x = 0; x <= 10; ++x) path.emplace_back(x, 0, 0);
  for (int x = 10; x >= 0; --x) path.emplace_back(x, 1, 0);
  flight::PathProgress progress;
  progress.reset(path, Vec3(2.5, 0, 0));
  // The window round the vehicle (x from -1 to 6) holds both legs; the stretch ahead runs from
  // the projection's segment (waypoint 2) to the first waypoint outside the window (x = 7), not
  // on to the return leg beside the vehicle.
  const std::vector<Vec3> ahead = progress.ahead(Aabb::from_centre(Vec3(2.5, 0, 0), Vec3(7, 7, 3)));
  ASSERT_EQ(ahead.size(), 6u);
  EXPECT_EQ(ahead.front(), Vec3(2, 0, 0));
  EXPECT_EQ(ahead.back(), Vec3(7, 0, 0));
  // Near the turn the stretch rounds it and ends where the return leg leaves the window.
  progress.reset(path, Vec3(9.5, 0, 0));
  const std::vector<Vec3> turn = progress.ahead(Aabb::from_centre(Vec3(9.5, 0, 0), Vec3(7, 7, 3)));
  EXPECT_EQ(turn.front(), Vec3(9, 0, 0));
  EXPECT_EQ(turn.back(), Vec3(5, 1, 0));
  // Carried off the path (3 m above it), with none of it in the window: the rest of the path.
  progress.reset(path, Vec3(2.5, 0, 0));
  EXPECT_EQ(progress.ahead(Aabb::from_centre(Vec3(2.5, 0, 3.0), Vec3(7, 7, 3))).size(), path.size() - 2);
  // At the end only the last waypoint is left.
  progress.reset(path, Vec3(0, 1.2, 0));
  EXPECT_EQ(progress.ahead(Aabb::from_centre(Vec3(0, 1.2, 0), Vec3(7, 7, 3))), std::vector<Vec3>{Vec3(0, 1, 0)});
}

TEST(PathProgress, ASingleWaypointHasNothingLeft) {
  flight::PathProgress progress;
  progress.reset({Vec3(1, 2, 3)}, Vec3::Zero());
  EXPECT_DOUBLE_EQ(progress.remaining(), 0.0);
  EXPECT_EQ(progress.point(), Vec3(1, 2, 3));
  EXPECT_THROW(progress.reset({}, Vec3::Zero()), Error);
}

// The projection's point: on a segment, or the end for a position beyond it (where the flight
// adds the way to it to the path left).
TEST(PathProgress, ThePointIsTheProjectionOnThePath) {
  flight::PathProgress progress;
  const std::vector<Vec3> path{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 2, 0)};
  progress.reset(path, Vec3(1, -1, 0));
  EXPECT_TRUE(progress.point().isApprox(Vec3(1, 0, 0))) << progress.point().transpose();
  progress.reset(path, Vec3(3, 1.5, 0));
  EXPECT_TRUE(progress.point().isApprox(Vec3(2, 1.5, 0))) << progress.point().transpose();
  progress.reset(path, Vec3(2, 5, 0));
  EXPECT_EQ(progress.point(), Vec3(2, 2, 0));
  EXPECT_DOUBLE_EQ(progress.remaining(), 0.0);
}

}  // namespace
}  // namespace c3to
