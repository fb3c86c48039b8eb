// Free rays (a scan's rays that returned nothing) in octomap_field: they make the unobserved
// space between two poles in the open observed free, with the distance the truth has, mark no
// occupied voxel and never clear one a return marked.

#include "open_poles.hpp"
#include "plugin_fixture.hpp"
#include "temp_dir.hpp"

#include <c3to/sensor_sim.hpp>
#include <c3to/world.hpp>

#include <octomap/OcTree.h>

#include <gtest/gtest.h>

#include <map>
#include <tuple>

namespace c3to {
namespace {

using test::make_field;
using test::vec;

using test::two_open_poles;

/// The flight pipeline's map settings (examples/pipelines/flight_octomap.yaml) in a fixed box.
std::shared_ptr<FieldSource> flight_field(bool free_rays = true, double max_range = 10.0) {
  return make_field("octomap_field", "octomap_field",
                    {{"resolution", 0.1}, {"unknown_space", std::string("free")}, {"unknown_margin", 0.4},
                     {"unknown_max_distance", 1.0}, {"max_range", max_range}, {"discretize", true},
                     {"bounds_min", vec(-1, -3, 0)}, {"bounds_max", vec(12, 3, 3)}, {"free_rays", free_rays}});
}

SensorScan scan_from(const World& world, const Vec3& position) {
  LidarOptions o;
  o.horizontal_samples = 900;
  Pose pose;
  pose.position = position;
  return Lidar(o).capture(world, pose);
}

FieldSamples query(const FieldSource& source, const Vec3& p) {
  FieldSamples s;
  source.snapshot()->evaluate(Points(p), s, false);
  return s;
}

/// The map's leaves: key -> log-odds, read back from a saved .bt (what a user gets).
std::map<std::tuple<int, int, int>, float> leaves(const FieldSource& source, const test::TempDir& dir, bool occupied_only) {
  const std::string path = dir.file("map.bt");
  source.save(path);
  octomap::OcTree tree(0.1);
  EXPECT_TRUE(tree.readBinary(path));
  std::map<std::tuple<int, int, int>, float> out;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (occupied_only && !tree.isNodeOccupied(*it)) continue;
    out[{int(it.getKey()[0]), int(it.getKey()[1]), int(it.getKey()[2])}] = it->getLogOdds();
  }
  return out;
}

TEST(OctomapFreeRays, TheGapBetweenTwoPolesInTheOpenBecomesObservedFreeAtItsTrueDistance) {
  const World world = two_open_poles();
  const SensorScan s = scan_from(world, Vec3(0.0, 0.0, 1.5));
  ASSERT_GT(s.free_ray_ends.size(), s.cloud.size());
  auto returns_only = flight_field();
  returns_only->map_updater()->integrate(s.cloud, s.sensor);
  auto with_free = flight_field();
  const IntegrationReport r = with_free->map_updater()->integrate_with_free_rays(s.cloud, s.free_ray_ends, s.sensor);
  EXPECT_EQ(r.free_rays_used, s.free_ray_ends.size());
  EXPECT_EQ(r.free_rays_ignored, 0u);
  // The gap's middle (truth 0.5 m), a point beside it (0.3 m) and one in front of a pole
  // (0.41 m), each nearest to a part of a pole the sensor sees. (Space seen past a pole's
  // silhouette reads its distance to the seen voxels, not to the unseen back.)
  for (const Vec3& p : {Vec3(3.0, 0.0, 1.5), Vec3(3.0, 0.2, 1.5), Vec3(2.6, -0.2, 1.55)}) {
    SCOPED_TRACE(p.transpose());
    const double truth = world.distance(p);
    const FieldSamples before = query(*returns_only, p);
    EXPECT_EQ(before.status[0], PointStatus::kUnknown);  // the returns alone leave it unseen
    EXPECT_LT(before.distance[0], truth - 0.25);          // and the margin makes it narrow
    const FieldSamples after = query(*with_free, p);
    EXPECT_EQ(after.status[0], PointStatus::kObserved);
    // The OctoMap reads to the nearest occupied voxel's face: up to about a voxel short.
    EXPECT_GT(after.distance[0], truth - 0.12);
    EXPECT_LT(after.distance[0], truth + 0.03);
  }
  EXPECT_NE(query(*with_free, Vec3(11.0, 0.0, 1.5)).status[0], PointStatus::kObserved);  // beyond max_range
}

TEST(OctomapFreeRays, MarkNoOccupiedVoxelAndNeverClearOneAReturnMarked) {
  test::TempDir dir;
  const World world = two_open_poles();
  auto returns_only = flight_field();
  auto with_free = flight_field();
  // Three scans from along the path: the poles' voxels grow certain.
  for (double x : {0.0, 0.5, 1.0}) {
    const SensorScan s = scan_from(world, Vec3(x, 0.0, 1.5));
    returns_only->map_updater()->integrate(s.cloud, s.sensor);
    with_free->map_updater()->integrate_with_free_rays(s.cloud, s.free_ray_ends, s.sensor);
  }
  const auto occupied = leaves(*with_free, dir, true);
  const auto reference = leaves(*returns_only, dir, true);
  ASSERT_GT(reference.size(), 100u);
  // The same occupied voxels (a free ray may have passed one before a later scan's return hit it:
  // its log-odds may differ, never its state).
  ASSERT_EQ(occupied.size(), reference.size());
  for (const auto& [key, value] : reference) EXPECT_EQ(occupied.count(key), 1u);
  for (const auto& [key, value] : occupied) {
    octomap::OcTree tree(0.1);
    const octomap::point3d c = tree.keyToCoord(octomap::OcTreeKey(std::get<0>(key), std::get<1>(key), std::get<2>(key)));
    EXPECT_LT(world.distance(Vec3(c.x(), c.y(), c.z())), 0.09);
  }

  // Rays said to return nothing, straight through the poles (a dark pole, or one that left):
  // they stop at the poles' occupied voxels, whose log-odds stay as they were.
  PointCloud through;
  for (double y = -1.4; y <= 1.4; y += 0.02)
    for (double z = 1.2; z <= 1.8; z += 0.05) through.points.push_back(Vec3(1, 0, 1.5) + 10.0 * Vec3(2.0, y, z - 1.5).normalized());
  Pose sensor;
  sensor.position = Vec3(1.0, 0.0, 1.5);
  const FieldSamples centre_before = query(*with_free, Vec3(3.0, 0.9, 1.5));
  const IntegrationReport r = with_free->map_updater()->integrate_with_free_rays(PointCloud{}, through, sensor);
  EXPECT_EQ(r.free_rays_used, through.size());
  EXPECT_EQ(leaves(*with_free, dir, true), occupied);  // the same voxels, the same log-odds
  // A pole's centre, behind its seen front, stays as unseen as it was.
  const FieldSamples centre_after = query(*with_free, Vec3(3.0, 0.9, 1.5));
  EXPECT_EQ(centre_after.status[0], centre_before.status[0]);
  EXPECT_NEAR(centre_after.distance[0], centre_before.distance[0], 1e-6);
}

TEST(OctomapFreeRays, ClearUpToTheFieldsMaxRangeAndCanBeTurnedOff) {
  PointCloud ray;
  ray.points.push_back(Vec3(30.05, 0.05, 1.05));
  Pose sensor;
  sensor.position = Vec3(0.05, 0.05, 1.05);
  auto field = flight_field(true, 5.0);
  field->map_updater()->integrate_with_free_rays(PointCloud{}, ray, sensor);
  test::TempDir dir;
  const auto all = leaves(*field, dir, false);
  ASSERT_FALSE(all.empty());
  double farthest = 0.0;
  octomap::OcTree tree(0.1);
  for (const auto& [key, value] : all) {
    EXPECT_LT(value, 0.0f);  // free
    const octomap::point3d c = tree.keyToCoord(octomap::OcTreeKey(std::get<0>(key), std::get<1>(key), std::get<2>(key)));
    farthest = std::max(farthest, double(c.x()));
  }
  EXPECT_NEAR(farthest, 4.95, 0.11);  // cut at 5 m from the sensor

  auto off = flight_field(false);
  const IntegrationReport r = off->map_updater()->integrate_with_free_rays(PointCloud{}, ray, sensor);
  EXPECT_EQ(r.free_rays_used, 0u);
  EXPECT_EQ(r.free_rays_ignored, 1u);
}

}  // namespace
}  // namespace c3to
