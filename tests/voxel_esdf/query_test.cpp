// Trilinear queries: the exact gradient of the interpolant, the unknown policy, every output.

#include "scene.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace c3to;
using namespace c3to::voxel;
using namespace c3to::voxel::test;

VoxelEsdfMap& sphere_map(UnknownPolicy policy = UnknownPolicy::kOccupied) {
  static std::map<int, std::unique_ptr<VoxelEsdfMap>> maps;
  auto& m = maps[static_cast<int>(policy)];
  if (!m) {
    Config c = coarse_config(0.1);
    c.unknown_space = policy;
    c.unknown_distance = 0.37;
    m = std::make_unique<VoxelEsdfMap>(c);
    const World world = room_with({sphere(Vec3(0, 0, 1.0), 0.6)});
    DepthCamera camera = small_camera();
    for (const Vec3& p : {Vec3(2, 0, 1.3), Vec3(-2, 0.5, 1.0), Vec3(0, 2, 0.8), Vec3(0.3, -2, 1.0)}) {
      scan(*m, camera, world, look_at(p, Vec3(0, 0, 1.0)));
    }
  }
  return *m;
}

TEST(Query, GradientIsTheExactGradientOfTheInterpolant) {
  auto snap = sphere_map().snapshot();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::uniform_real_distribution<double> uz(0.2, 2.0);
  const double v = 0.1, h = 1e-6;
  int checked = 0;
  for (int k = 0; k < 20000 && checked < 300; ++k) {
    Vec3 p(u(rng), u(rng), uz(rng));
    // Stay away from cell borders (voxel centres), where the interpolant has kinks.
    const Vec3 frac = p / v - Vec3::Constant(0.5) - (p / v - Vec3::Constant(0.5)).array().floor().matrix();
    if ((frac.array() < 0.01).any() || (frac.array() > 0.99).any()) continue;
    FieldSamples s;
    snap->evaluate(Points(p), s, true);
    if (s.status[0] != PointStatus::kObserved) continue;
    for (int a = 0; a < 3; ++a) {
      Vec3 dp = Vec3::Zero();
      dp[a] = h;
      const double fd = (snap->distance(p + dp) - snap->distance(p - dp)) / (2 * h);
      ASSERT_NEAR(s.gradient(a, 0), fd, 1e-6) << p.transpose();
    }
    ++checked;
  }
  EXPECT_GE(checked, 300);
}

TEST(Query, InterpolatesVoxelCentresExactly) {
  VoxelEsdfMap& map = sphere_map();
  auto snap = map.snapshot();
  int checked = 0;
  for (int x = -10; x < 10; ++x) {
    const Index3 v(x, 2, 11);
    float d = 0;
    if (!snap->voxel_value(v, &d)) continue;
    EXPECT_NEAR(snap->distance(map.grid().centre(v)), d, 1e-6);
    ++checked;
  }
  EXPECT_GT(checked, 5);
}

TEST(Query, UnknownSpaceFollowsThePolicyAndIsFlagged) {
  // The sphere's inside beyond the truncation band is never observed.
  const Vec3 inside(0, 0, 1.0);
  const Vec3 outside_bounds(50, 0, 0);
  for (auto policy : {UnknownPolicy::kOccupied, UnknownPolicy::kFree, UnknownPolicy::kFixed}) {
    VoxelEsdfMap& map = sphere_map(policy);
    auto snap = map.snapshot();
    Points pts(3, 4);
    pts << inside, outside_bounds, Vec3(std::nan(""), 0, 0), Vec3(0.0, 0.0, 1.95);
    FieldSamples s;
    s.distance.setConstant(4, 123.0);
    snap->evaluate(pts, s, true);
    const double expected = policy == UnknownPolicy::kOccupied ? -0.1 : (policy == UnknownPolicy::kFree ? 1.0 : 0.37);
    EXPECT_EQ(s.status[0], PointStatus::kUnknown) << to_string(policy);
    EXPECT_DOUBLE_EQ(s.distance[0], expected) << to_string(policy);
    EXPECT_EQ(s.status[1], PointStatus::kOutside);
    EXPECT_DOUBLE_EQ(s.distance[1], expected);
    EXPECT_EQ(s.status[2], PointStatus::kOutside);
    EXPECT_DOUBLE_EQ(s.distance[2], expected);
    EXPECT_TRUE(s.gradient.col(1).isZero());
    EXPECT_TRUE(s.gradient.col(2).isZero());
    // Observed free space near the top of the sphere: a real, positive distance.
    EXPECT_EQ(s.status[3], PointStatus::kObserved);
    EXPECT_NEAR(s.distance[3], 0.35, 0.05);
    EXPECT_TRUE(s.distance.allFinite());
    EXPECT_TRUE(s.gradient.allFinite());
  }
}

TEST(Query, EmptyMapIsUnknownEverywhereNeverZero) {
  VoxelEsdfMap map(coarse_config(0.1));
  FieldSamples s;
  map.snapshot()->evaluate(Points::Zero(3, 5), s, false);
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_NE(s.status[i], PointStatus::kObserved);
    EXPECT_DOUBLE_EQ(s.distance[i], -0.1);
  }
}

}  // namespace
