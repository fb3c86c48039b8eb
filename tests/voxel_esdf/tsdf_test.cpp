// TSDF integration against analytic signed distances.

#include "scene.hpp"

#include <gtest/gtest.h>

namespace {

using namespace c3to;
using namespace c3to::voxel;
using namespace c3to::voxel::test;

struct BandError {
  double mean_abs = 0.0;
  std::size_t count = 0;
};

/// Mean |tsdf - true distance| over observed voxels whose centre is within `band` of the surface
/// and within `radius` of the z axis (far parts of a plane are seen only by grazing rays).
BandError band_error(VoxelEsdfMap& map, const World& world, double band, double radius = 1e9) {
  BandError e;
  double sum = 0.0;
  map.grid().for_each_block([&](const Block* b) {
    for (int i = 0; i < map.grid().voxels_per_block(); ++i) {
      if (b->tsdf[i].weight <= 0.0f) continue;
      const Vec3 c = map.grid().centre(map.grid().voxel_coords(*b, i));
      const double truth = world.distance(c);
      if (std::abs(truth) > band || c.head<2>().cwiseAbs().maxCoeff() > radius) continue;
      sum += std::abs(b->tsdf[i].distance - truth);
      ++e.count;
    }
  });
  e.mean_abs = e.count ? sum / e.count : 0.0;
  return e;
}

TEST(Tsdf, PlaneSeenHeadOnMatchesTheSignedDistance) {
  World world({plane(Vec3(0, 0, 0.03), Vec3::UnitZ())});
  VoxelEsdfMap map(coarse_config());
  DepthCamera camera = small_camera();
  // The first scan is projective (the map has no normals yet); later ones are corrected.
  for (int k = 0; k < 3; ++k) scan(map, camera, world, look_at(Vec3(0, 0, 2.0), Vec3(0.01, 0.0, 0.0)));
  const BandError e = band_error(map, world, 0.15);
  ASSERT_GT(e.count, 500u);
  EXPECT_LT(e.mean_abs, 0.01);
  // Free space along the rays reads the truncation distance; observed but far is not a surface.
  const TsdfVoxel* free = tsdf_at(map, map.grid().voxel_of(Vec3(0.05, 0.05, 1.0)));
  ASSERT_NE(free, nullptr);
  EXPECT_GT(free->weight, 0.0f);
  EXPECT_FLOAT_EQ(free->distance, static_cast<float>(map.config().truncation()));
}

TEST(Tsdf, NonProjectiveCorrectsObliqueViewsOfAPlane) {
  World world({plane(Vec3(0, 0, 0.03), Vec3::UnitZ())});
  const Pose oblique = look_at(Vec3(-2.5, 0.3, 1.5), Vec3(0.5, 0.2, 0.0));
  const Pose other = look_at(Vec3(2.0, -1.0, 1.2), Vec3(-0.5, 0.3, 0.0));
  auto error_of = [&](bool non_projective) {
    Config c = coarse_config();
    c.non_projective = non_projective;
    VoxelEsdfMap map(c);
    DepthCamera camera = small_camera();
    for (int k = 0; k < 3; ++k) {
      scan(map, camera, world, oblique);
      scan(map, camera, world, other);
    }
    return band_error(map, world, 0.15, 1.5);
  };
  const BandError projective = error_of(false);
  const BandError corrected = error_of(true);
  ASSERT_GT(corrected.count, 1000u);
  EXPECT_LT(corrected.mean_abs, 0.5 * projective.mean_abs);
  EXPECT_LT(corrected.mean_abs, 0.015);
}

TEST(Tsdf, SphereMatchesTheSignedDistanceNearItsSurface) {
  World world({sphere(Vec3(0, 0, 0), 1.0)});
  VoxelEsdfMap map(coarse_config());
  DepthCamera camera = small_camera();
  for (const Vec3& p : {Vec3(3, 0, 0.5), Vec3(-0.5, 3, 0.2), Vec3(0.2, -3, -0.5), Vec3(-3, -0.4, 0.3)}) {
    scan(map, camera, world, look_at(p, Vec3::Zero()));
    scan(map, camera, world, look_at(p, Vec3::Zero()));
  }
  const BandError e = band_error(map, world, 0.1);
  ASSERT_GT(e.count, 300u);
  EXPECT_LT(e.mean_abs, 0.025);  // a quarter voxel
}

}  // namespace

namespace {

TEST(FrameNormals, PlanePointsGiveThePlaneNormalAndSparsePointsNone) {
  c3to::voxel::FrameNormals normals(0.1);
  std::vector<Vec3> points;
  const Vec3 n = Vec3(0.3, -0.2, 1.0).normalized();
  const Vec3 u = n.unitOrthogonal(), w = n.cross(u);
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) points.push_back(Vec3(0.5, 0.5, 0.5) + 0.02 * i * u + 0.02 * j * w);
  points.push_back(Vec3(5, 5, 5));  // a lone point: no normal
  std::vector<char> use(points.size(), 1);
  normals.build(points, use);
  Eigen::Vector3f got;
  ASSERT_TRUE(normals.normal_at(points[20 * 41 + 20], &got));
  EXPECT_GT(std::abs(got.cast<double>().dot(n)), 0.999);
  EXPECT_FALSE(normals.normal_at(points.back(), &got));
}

}  // namespace
