// The flight's global route replans on its map and the prior map: space the flight's LiDAR left
// unseen (read as free) does not open a way through what the prior map knows is solid.

#include "flight/global_route.hpp"
#include "planner_support.hpp"

#include <gtest/gtest.h>

namespace c3to {
namespace {

Primitive box(const Vec3& min, const Vec3& max) {
  Primitive b;
  b.type = Primitive::Type::kBox;
  b.centre = 0.5 * (min + max);
  b.size = max - min;
  return b;
}

/// A flight's map that has seen nothing: every point unknown, far from any obstacle.
class UnseenMap final : public DistanceField {
 public:
  Aabb bounds() const override { return Aabb{Vec3(-5, -8, -3), Vec3(15, 8, 5)}; }
  std::uint64_t revision() const override { return 1; }
  std::string describe() const override { return "nothing seen"; }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override {
    for (Eigen::Index k = 0; k < points.cols(); ++k) {
      out.distance[k] = 2.0;
      if (with_gradients) out.gradient.col(k).setZero();
      out.status[static_cast<std::size_t>(k)] = PointStatus::kUnknown;
    }
  }
};

// Floor, ceiling and a wall across the way at x = 5 with a door at y in [2, 3.2]: every path
// from the start to the goal passes the door. The flight's map has seen none of it.
TEST(GlobalRoute, AReplanKeepsToWhatThePriorMapKnowsWhereTheFlightsMapSawNothing) {
  Scenario scenario;
  scenario.source = "walled.yaml";
  scenario.goal_only = true;
  scenario.start = Vec3(0, 0, 1);
  scenario.goal = Vec3(10, 0, 1);
  scenario.world.add(box(Vec3(-4, -7, -0.2), Vec3(14, 7, 0)));
  scenario.world.add(box(Vec3(-4, -7, 2.8), Vec3(14, 7, 3.0)));
  scenario.world.add(box(Vec3(4.9, -7, 0), Vec3(5.1, 2, 2.8)));
  scenario.world.add(box(Vec3(4.9, 3.2, 0), Vec3(5.1, 7, 2.8)));
  // The flight pipelines' global planner: unseen space is free to it (at a cost).
  const PipelineConfig config = test::pipeline("flight_voxel.yaml");
  ASSERT_TRUE(config.global_planner);
  flight::GlobalRoute route(config, test::registry(), scenario, 3.0);
  ASSERT_TRUE(route.plan_on_prior_map(scenario)) << route.message();
  const auto passes_the_door = [&](const GlobalPath& path) {
    for (const Vec3& w : path.waypoints) {
      if (scenario.world.distance(w) < 0.3) return false;
    }
    return true;
  };
  EXPECT_TRUE(passes_the_door(route.path()));

  const UnseenMap unseen;
  const int before = route.plans();
  ASSERT_TRUE(route.replan_from(Vec3(0, -1, 1), unseen)) << route.message();
  EXPECT_EQ(route.plans(), before + 1);
  EXPECT_TRUE(passes_the_door(route.path())) << "the replan went through the unseen wall, floor or ceiling";
  double max_y = -1e9;
  for (const Vec3& w : route.path().waypoints) max_y = std::max(max_y, w.y());
  EXPECT_GT(max_y, 2.0) << "the path does not reach the door";
}

}  // namespace
}  // namespace c3to
