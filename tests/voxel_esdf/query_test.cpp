// Trilinear queries: the exact gradient of the interpolant, the unknown policy, every output.

#include "scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <tuple>

namespace {

using namespace c3to;
using namespace c3to::voxel;
using namespace c3to::voxel::test;

VoxelEsdfMap& sphere_map(UnknownPolicy policy = UnknownPolicy::kOccupied, double unknown_margin = 0.0,
                         double unknown_max_distance = std::numeric_limits<double>::infinity()) {
  static std::map<std::tuple<int, double, double>, std::unique_ptr<VoxelEsdfMap>> maps;
  auto& m = maps[{static_cast<int>(policy), unknown_margin, unknown_max_distance}];
  if (!m) {
    Config c = coarse_config(0.1);
    c.unknown_space = policy;
    c.unknown_distance = 0.37;
    c.unknown_margin = unknown_margin;
    c.unknown_max_distance = unknown_max_distance;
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
    // Under free the unseen inside reads its distance to the seen surface (the sphere's 0.6 m
    // radius, within the 0.15 m the conformance suite states at 0.1 m voxels), not the far value
    // of open space.
    if (policy == UnknownPolicy::kFree)
      EXPECT_NEAR(s.distance[0], 0.6, 0.15);
    else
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

TEST(Query, UnseenSpaceUnderFreeReadsTheDistanceToSeenSurfacesLessTheMargin) {
  const double margin = 0.3;
  auto plain = sphere_map(UnknownPolicy::kFree).snapshot();
  auto with_margin = sphere_map(UnknownPolicy::kFree, margin).snapshot();
  EXPECT_NE(with_margin->describe().find("0.3 m margin"), std::string::npos) << with_margin->describe();
  // From observed free space above the sphere down through its unseen inside, 1 cm steps: the
  // margin shifts every unknown corner by the same amount, observed ones not at all, and the
  // field stays continuous (a slope of at most 1 + margin / voxel; unseen space reading the far
  // value, as it once did, made a 0.2 m step per cm at the surface).
  int unknown = 0;
  double previous = with_margin->distance(Vec3(0, 0, 1.95));
  for (double z = 1.94; z >= 1.0; z -= 0.01) {
    FieldSamples a, b;
    plain->evaluate(Points(Vec3(0, 0, z)), a, false);
    with_margin->evaluate(Points(Vec3(0, 0, z)), b, false);
    ASSERT_EQ(a.status[0], b.status[0]) << z;
    if (a.status[0] == PointStatus::kObserved) {
      EXPECT_DOUBLE_EQ(a.distance[0], b.distance[0]) << z;
    } else {
      ++unknown;
      EXPECT_LE(b.distance[0], a.distance[0] + 1e-9) << z;
      EXPECT_GE(b.distance[0], a.distance[0] - margin - 1e-9) << z;
    }
    EXPECT_LE(std::abs(b.distance[0] - previous), 0.01 * (1.0 + margin / 0.1) + 1e-9) << z;
    previous = b.distance[0];
  }
  EXPECT_GT(unknown, 20);
  // Deep inside, every corner is unseen: exactly the margin less.
  EXPECT_NEAR(with_margin->distance(Vec3(0, 0, 1.0)), plain->distance(Vec3(0, 0, 1.0)) - margin, 1e-6);
  EXPECT_LT(with_margin->distance(Vec3(0, 0, 1.0)), 0.4);
  // Beyond the bounds: the far value less the margin.
  EXPECT_DOUBLE_EQ(with_margin->distance(Vec3(50, 0, 0)), 1.0 - margin);
}

TEST(Query, UnseenSpaceUnderFreeReadsNoMoreThanTheCeiling) {
  const double ceiling = 0.45;
  auto plain = sphere_map(UnknownPolicy::kFree).snapshot();
  auto capped = sphere_map(UnknownPolicy::kFree, 0.0, ceiling).snapshot();
  EXPECT_NE(capped->describe().find("at most 0.45 m"), std::string::npos) << capped->describe();
  // A vertical line from the room's floor over the sphere's unseen inside to the ceiling: seen
  // samples read what they read without the cap, unseen ones no more than the cap.
  int unknown = 0, capped_below = 0;
  for (double z = 0.05; z <= 2.5; z += 0.01) {
    FieldSamples a, b;
    plain->evaluate(Points(Vec3(0.05, 0, z)), a, false);
    capped->evaluate(Points(Vec3(0.05, 0, z)), b, false);
    ASSERT_EQ(a.status[0], b.status[0]) << z;
    if (a.status[0] == PointStatus::kObserved) {
      EXPECT_DOUBLE_EQ(a.distance[0], b.distance[0]) << z;
      continue;
    }
    ++unknown;
    EXPECT_LE(b.distance[0], a.distance[0] + 1e-9) << z;
    capped_below += b.distance[0] < a.distance[0] - 1e-6;
  }
  EXPECT_GT(unknown, 20);
  EXPECT_GT(capped_below, 5) << "the sphere's unseen inside reads up to 0.6 m without the cap";
  // Every corner unseen: exactly the cap; beyond the bounds too.
  EXPECT_NEAR(capped->distance(Vec3(0, 0, 1.0)), std::min(ceiling, plain->distance(Vec3(0, 0, 1.0))), 1e-6);
  EXPECT_DOUBLE_EQ(capped->distance(Vec3(50, 0, 0)), ceiling);
}

TEST(Query, UnseenSpaceAroundASurfaceIsAllocatedUnderFreeOnly) {
  // Under free the ESDF must reach into the unseen blocks next to a surface (else they read the
  // far value right above a pole's cut top); under occupied they stay unallocated.
  const std::size_t occupied_blocks = sphere_map(UnknownPolicy::kOccupied).grid().num_blocks();
  VoxelEsdfMap& free_map = sphere_map(UnknownPolicy::kFree);
  EXPECT_GT(free_map.grid().num_blocks(), occupied_blocks);
  free_map.grid().for_each_block([&](Block* b) {
    bool surface = false;
    for (const TsdfVoxel& t : b->tsdf) surface |= t.weight > 0.0f && t.distance < 0.2f;
    if (!surface) return;
    for (Block* n : b->neighbours) EXPECT_NE(n, nullptr) << b->key.transpose();
  });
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
