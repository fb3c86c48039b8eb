// The detour search on its own: via points beside a sphere the straight line runs into, which
// side comes first, and what stops the march (unknown space, the local window, the path).

#include "planner/detour.hpp"

#include "unit_support.hpp"

#include <gtest/gtest.h>

namespace c3to {
namespace {

// A sphere just beside the x axis (its centre 0.2 m to +y): the line along x passes through it
// and comes closest to its surface at (2, 0, 0), where the field's gradient points to -y.
const unit::SpheresField kField({{Vec3(2.0, 0.2, 0.0), 0.5}});
const std::vector<Vec3> kPath{Vec3::Zero(), Vec3(4, 0, 0)};

planner::DetourQuery query(const DistanceField& field = kField, const std::vector<Vec3>* path = &kPath) {
  planner::DetourQuery q;
  q.start = Vec3::Zero();
  q.closest = Vec3(2.0, 0.0, 0.0);
  q.tangent = Vec3::UnitX();
  q.field = &field;
  q.path = path;
  q.window_size = Vec3(6.0, 6.0, 3.0);
  q.robot_radius = 0.3;
  q.detours = 2;
  q.clearance = 0.3;
  q.max_offset = 2.0;
  return q;
}

TEST(Detour, TheFirstViaPointLiesOnTheSideAwayFromTheObstacle) {
  planner::FieldScratch scratch;
  const std::vector<Vec3> vias = planner::detour_vias(query(), scratch);
  ASSERT_EQ(vias.size(), 2u);
  EXPECT_LT(vias[0].y(), 0.0) << "the gradient's side first";
  EXPECT_GT(vias[1].y(), 0.0) << "then the far side";
  for (const Vec3& via : vias) {
    EXPECT_DOUBLE_EQ(via.x(), 2.0);
    EXPECT_GE(kField.distance(via), 0.6 - 1e-12) << "robot_radius + clearance";
    EXPECT_LT(kField.distance(via - 0.1 * Vec3(0, via.y() > 0 ? 1 : -1, 0)), 0.6) << "the first such step";
  }
  EXPECT_NEAR(vias[0].y(), -0.9, 0.1 + 1e-9);
}

TEST(Detour, ThreeAndFourGoAboveAndBelow) {
  planner::FieldScratch scratch;
  planner::DetourQuery q = query();
  q.detours = 4;
  const std::vector<Vec3> vias = planner::detour_vias(q, scratch);
  ASSERT_EQ(vias.size(), 4u);
  EXPECT_NE(vias[2].z(), 0.0);
  EXPECT_DOUBLE_EQ(vias[2].z(), -vias[3].z());
}

TEST(Detour, UnknownSpaceStopsTheMarchUnlessUnknownIsFree) {
  const unit::SpheresField unknown({{Vec3(2.0, 0.2, 0.0), 0.5}}, 1.5);
  planner::FieldScratch scratch;
  EXPECT_TRUE(planner::detour_vias(query(unknown), scratch).empty());
  planner::DetourQuery q = query(unknown);
  q.unknown_is_free = true;
  EXPECT_EQ(planner::detour_vias(q, scratch).size(), 2u);
}

TEST(Detour, TheLocalWindowBoundsTheMarch) {
  planner::FieldScratch scratch;
  planner::DetourQuery q = query();
  q.window_size = Vec3(6.0, 2.4, 3.0);  // y within +-1.2: the near side's via fits, the far side's not
  const std::vector<Vec3> vias = planner::detour_vias(q, scratch);
  ASSERT_EQ(vias.size(), 1u);
  EXPECT_LT(vias[0].y(), 0.0);
  q.max_offset = 0.5;  // not far enough for the clearance on either side
  EXPECT_TRUE(planner::detour_vias(q, scratch).empty());
}

TEST(Detour, AViaPointKeepsThePathInReachOfItsWindow) {
  // The path runs 2.5 m to +y: marching to -y its nearest point soon leaves a window 0.9 x 6 m
  // wide around the point, so only the +y side is offered.
  const std::vector<Vec3> far{Vec3(0, 2.5, 0), Vec3(4, 2.5, 0)};
  planner::FieldScratch scratch;
  const std::vector<Vec3> vias = planner::detour_vias(query(kField, &far), scratch);
  ASSERT_EQ(vias.size(), 1u);
  EXPECT_GT(vias[0].y(), 0.0);
}

TEST(Detour, TheViaPointGoesBeforeTheFirstWaypointAtOrBeyondTheClosestTau) {
  const std::vector<double> taus{0.25, 0.5, 1.0};
  EXPECT_EQ(planner::via_index(taus, 0.0), 0u);
  EXPECT_EQ(planner::via_index(taus, 0.3), 1u);
  EXPECT_EQ(planner::via_index(taus, 0.5), 1u);
  EXPECT_EQ(planner::via_index(taus, 2.0), 2u);

  const std::vector<Vec3> w{Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)};
  const Vec3 via(1.5, -1, 0);
  EXPECT_EQ(planner::detour_waypoints(w, 1, via, false), (std::vector<Vec3>{w[0], via, w[1], w[2]}));
  EXPECT_EQ(planner::detour_waypoints(w, 1, via, true), (std::vector<Vec3>{w[0], via})) << "ends at the via point";
}

}  // namespace
}  // namespace c3to
