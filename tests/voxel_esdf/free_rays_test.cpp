// Free rays (a scan's rays that returned nothing) in the voxel ESDF: they make the unobserved
// space between two poles in the open observed free, with the distance the truth has, mark no
// surface and never clear what a return marked.

#include "open_poles.hpp"
#include "scene.hpp"

#include <c3to/distance_field.hpp>

#include <gtest/gtest.h>

#include <map>
#include <tuple>

namespace {

using namespace c3to;
using namespace c3to::voxel;
using namespace c3to::voxel::test;

using c3to::test::two_open_poles;

/// The flight pipelines' settings (examples/pipelines/flight_voxel.yaml).
Config flight_config() {
  Config c;
  c.voxel_size = 0.1;
  c.esdf_max_distance = 2.0;
  c.unknown_space = UnknownPolicy::kFree;
  c.unknown_margin = 0.4;
  c.unknown_max_distance = 1.0;
  c.max_range = 10.0;
  c.free_ray_radius_voxels = 1.0;
  return c;
}

Lidar small_lidar() {
  LidarOptions o;
  o.horizontal_samples = 900;
  return Lidar(o);
}

SensorScan scan_from(const World& world, const Vec3& position) {
  Pose pose;
  pose.position = position;
  return small_lidar().capture(world, pose);
}

FieldSamples query(const VoxelEsdfMap& map, const Vec3& p) {
  FieldSamples s;
  map.snapshot()->evaluate(Points(p), s, false);
  return s;
}

/// Every observed voxel the map holds near or behind a surface (below the truncation plateau),
/// with its TSDF value.
std::map<std::tuple<int, int, int>, float> surface_band(VoxelEsdfMap& map) {
  std::map<std::tuple<int, int, int>, float> band;
  const float plateau = 0.99f * static_cast<float>(map.config().truncation());
  map.grid().for_each_block([&](const Block* b) {
    for (int i = 0; i < map.grid().voxels_per_block(); ++i) {
      if (b->tsdf[i].weight <= 0.0f || b->tsdf[i].distance >= plateau) continue;
      const Index3 v = map.grid().voxel_coords(*b, i);
      band[{v.x(), v.y(), v.z()}] = b->tsdf[i].distance;
    }
  });
  return band;
}

TEST(FreeRays, TheGapBetweenTwoPolesInTheOpenBecomesObservedFreeAtItsTrueDistance) {
  const World world = two_open_poles();
  const SensorScan s = scan_from(world, Vec3(0.0, 0.0, 1.5));
  ASSERT_GT(s.free_ray_ends.size(), s.cloud.size());  // the open: most rays return nothing

  VoxelEsdfMap returns_only(flight_config());
  returns_only.integrate(s.cloud, s.sensor);
  VoxelEsdfMap with_free(flight_config());
  const FrameReport r = with_free.integrate(s.cloud, s.free_ray_ends, s.sensor);
  EXPECT_EQ(r.integration.free_rays_used, s.free_ray_ends.size());
  EXPECT_EQ(r.integration.free_rays_ignored, 0u);

  // The gap's middle (truth 0.5 m), a point beside it (0.3 m) and one in front of a pole
  // (0.41 m), each nearest to a part of a pole the sensor sees. (Space seen past a pole's
  // silhouette reads its distance to the seen surfaces, not to the unseen back.)
  for (const Vec3& p : {Vec3(3.0, 0.0, 1.5), Vec3(3.0, 0.2, 1.5), Vec3(2.6, -0.2, 1.55)}) {
    SCOPED_TRACE(p.transpose());
    const double truth = world.distance(p);
    const FieldSamples before = query(returns_only, p);
    EXPECT_EQ(before.status[0], PointStatus::kUnknown);  // the returns alone leave it unseen
    EXPECT_LT(before.distance[0], truth - 0.25);          // and the margin makes it narrow
    const FieldSamples after = query(with_free, p);
    EXPECT_EQ(after.status[0], PointStatus::kObserved);
    EXPECT_GT(after.distance[0], truth - 0.1);
    EXPECT_LT(after.distance[0], truth + 0.03);
  }
  // Open space 3.7 m out, more than esdf_max_distance from both poles: observed, at the cap.
  const FieldSamples open = query(with_free, Vec3(2.0, 3.2, 1.5));
  EXPECT_EQ(open.status[0], PointStatus::kObserved);
  EXPECT_NEAR(open.distance[0], 2.0, 0.01);
  // Beyond the field's max_range (the LiDAR's rays end at 100 m): not observed.
  EXPECT_NE(query(with_free, Vec3(11.0, 0.0, 1.5)).status[0], PointStatus::kObserved);
}

TEST(FreeRays, MarkNoSurfaceAndLeaveTheReturnsSurfaceAsItIs) {
  const World world = two_open_poles();
  const SensorScan s = scan_from(world, Vec3(0.0, 0.0, 1.5));
  VoxelEsdfMap returns_only(flight_config());
  returns_only.integrate(s.cloud, s.sensor);
  VoxelEsdfMap with_free(flight_config());
  with_free.integrate(s.cloud, s.free_ray_ends, s.sensor);
  // The voxels below the plateau (near or behind a surface) are the returns' own, with their
  // values: no free ray added one (none at the rays' ends, none in the open) or changed one.
  const auto band = surface_band(with_free);
  const auto reference = surface_band(returns_only);
  ASSERT_GT(reference.size(), 100u);
  EXPECT_EQ(band, reference);
  for (const auto& [key, value] : band) {
    const Vec3 c = with_free.grid().centre(Index3(std::get<0>(key), std::get<1>(key), std::get<2>(key)));
    EXPECT_LT(c.head<2>().norm(), 3.5) << c.transpose();  // at the poles, 3.1 m out: none at 10 m
  }
}

TEST(FreeRays, NeverClearAnObstacleTheMapHolds) {
  // The poles are mapped first; then rays said to return nothing are cast straight through them
  // (a dark pole, or an obstacle that left): the poles' voxels stay as they were.
  const World world = two_open_poles();
  const SensorScan s = scan_from(world, Vec3(0.0, 0.0, 1.5));
  VoxelEsdfMap map(flight_config());
  map.integrate(s.cloud, s.sensor);
  const auto before = surface_band(map);
  // In front of the seen face of the pole at (3, 0.9), 0.1 m out, and its unseen centre.
  const FieldSamples front_before = query(map, Vec3(2.52, 0.756, 1.5));
  ASSERT_EQ(front_before.status[0], PointStatus::kObserved);
  const FieldSamples centre_before = query(map, Vec3(3.0, 0.9, 1.5));
  PointCloud through;
  for (double y = -1.4; y <= 1.4; y += 0.02)
    for (double z = 1.2; z <= 1.8; z += 0.05) through.points.push_back(Vec3(0, 0, 1.5) + 10.0 * Vec3(3.0, y, z - 1.5).normalized());
  const FrameReport r = map.integrate(PointCloud{}, through, s.sensor);
  EXPECT_EQ(r.integration.free_rays_used, through.size());
  EXPECT_EQ(surface_band(map), before);
  // Neither reads clearer than before (the ESDF may find more of the poles' sides it now sees
  // bordering free space), and the rays stopped at the fronts: the inside stays unseen.
  EXPECT_LE(query(map, Vec3(2.52, 0.756, 1.5)).distance[0], front_before.distance[0] + 1e-6);
  const FieldSamples centre_after = query(map, Vec3(3.0, 0.9, 1.5));
  EXPECT_EQ(centre_after.status[0], centre_before.status[0]);
  EXPECT_LE(centre_after.distance[0], centre_before.distance[0] + 1e-6);
}

TEST(FreeRays, ClearUpToTheFieldsMaxRangeAndCanBeTurnedOff) {
  PointCloud ray;
  ray.points.push_back(Vec3(30.05, 0.05, 0.05));
  Pose sensor;
  sensor.position = Vec3(0.05, 0.05, 0.05);
  Config c = flight_config();
  c.max_range = 5.0;
  VoxelEsdfMap map(c);
  map.integrate(PointCloud{}, ray, sensor);
  const TsdfVoxel* near = tsdf_at(map, map.grid().voxel_of(Vec3(4.85, 0.05, 0.05)));
  ASSERT_NE(near, nullptr);
  EXPECT_GT(near->weight, 0.0f);
  EXPECT_FLOAT_EQ(near->distance, static_cast<float>(c.truncation()));
  const TsdfVoxel* far = tsdf_at(map, map.grid().voxel_of(Vec3(5.35, 0.05, 0.05)));
  EXPECT_TRUE(far == nullptr || far->weight == 0.0f);

  c.free_rays = false;
  VoxelEsdfMap off(c);
  const FrameReport r = off.integrate(PointCloud{}, ray, sensor);
  EXPECT_EQ(r.integration.free_rays_used, 0u);
  EXPECT_EQ(r.integration.free_rays_ignored, 1u);
  EXPECT_EQ(off.grid().num_blocks(), 0u);
}

}  // namespace
