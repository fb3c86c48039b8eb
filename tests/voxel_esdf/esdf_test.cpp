// The incremental ESDF: exactness, sub-voxel sign convention, dynamic obstacles.

#include "scene.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>
#include <vector>

namespace {

using namespace c3to;
using namespace c3to::voxel;
using namespace c3to::voxel::test;

/// Allocates every block of the voxel box [lo, hi] and returns the grid's blocks.
void allocate(VoxelGrid& grid, const Index3& lo, const Index3& hi) {
  for (int x = lo.x(); x <= hi.x(); ++x)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int z = lo.z(); z <= hi.z(); ++z) grid.get_or_create(grid.block_of(Index3(x, y, z)));
}

TEST(Esdf, SinglePointObstacleGivesTheEuclideanDistanceToItsVoxelCentre) {
  Config c = coarse_config(0.1);
  c.esdf_max_distance = 1.5;
  VoxelEsdfMap map(c);
  VoxelGrid& grid = map.grid();
  allocate(grid, Index3(-16, -16, -16), Index3(15, 15, 15));
  const Index3 obstacle(2, -3, 1);
  const Vec3 point = grid.centre(obstacle);
  Block* b = grid.find(grid.block_of(obstacle));
  map.esdf().set_site(b, grid.local_index(obstacle), point);
  map.esdf().propagate();
  std::size_t checked = 0;
  grid.for_each_block([&](const Block* blk) {
    for (int i = 0; i < grid.voxels_per_block(); ++i) {
      const Vec3 centre = grid.centre(grid.voxel_coords(*blk, i));
      const double truth = (centre - point).norm();
      if (truth <= c.esdf_max_distance - 1e-6) {
        ASSERT_NEAR(blk->esdf[i].distance, truth, 1e-5) << centre.transpose();
        ++checked;
      } else if (truth > c.esdf_max_distance + 1e-6) {
        ASSERT_EQ(blk->esdf[i].distance, kUnreached);
      }
    }
  });
  EXPECT_GT(checked, 10000u);
}

TEST(Esdf, RandomSitesMatchBruteForceAndDeletionRestoresThem) {
  Config c = coarse_config(0.1);
  c.esdf_max_distance = 0.8;
  VoxelEsdfMap map(c);
  VoxelGrid& grid = map.grid();
  allocate(grid, Index3(-8, -8, -8), Index3(15, 15, 7));
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> ux(-8, 15), uz(-8, 7);
  std::uniform_real_distribution<double> off(-0.5, 0.5);
  std::vector<std::pair<Index3, Vec3>> sites;
  for (int k = 0; k < 40; ++k) {
    const Index3 v(ux(rng), ux(rng), uz(rng));
    const Vec3 p = grid.centre(v) + grid.voxel_size() * Vec3(off(rng), off(rng), off(rng));
    sites.emplace_back(v, p);
    map.esdf().set_site(grid.find(grid.block_of(v)), grid.local_index(v), p);
  }
  map.esdf().propagate();
  auto check = [&](const std::vector<std::pair<Index3, Vec3>>& live) {
    double worst = 0.0;
    grid.for_each_block([&](const Block* blk) {
      for (int i = 0; i < grid.voxels_per_block(); ++i) {
        const Vec3 centre = grid.centre(grid.voxel_coords(*blk, i));
        double truth = 1e9;
        for (const auto& s : live) truth = std::min(truth, (centre - s.second).norm());
        if (truth > c.esdf_max_distance - 0.05) continue;
        worst = std::max(worst, std::abs(blk->esdf[i].distance - truth));
      }
    });
    return worst;
  };
  // Offsets are quantised to voxel/127 per axis.
  EXPECT_LT(check(sites), 0.002);
  // Remove half of the sites: their regions must be recomputed from the others.
  std::vector<std::pair<Index3, Vec3>> kept;
  for (std::size_t k = 0; k < sites.size(); ++k) {
    if (k % 2) {
      map.esdf().clear_site(grid.find(grid.block_of(sites[k].first)), grid.local_index(sites[k].first));
    } else {
      kept.push_back(sites[k]);
    }
  }
  map.esdf().propagate();
  EXPECT_LT(check(kept), 0.002);
}

TEST(Esdf, SubVoxelCorrectionSignConventionOnAPlane) {
  // Ground plane at z = 0.03 with 10 cm voxels: centres at z = 0.05 are 2 cm in front (+0.02),
  // at z = -0.05 8 cm behind (-0.08), at z = 0.15 12 cm in front.
  World world({plane(Vec3(0, 0, 0.03), Vec3::UnitZ())});
  VoxelEsdfMap map(coarse_config(0.1));
  DepthCamera camera = small_camera();
  for (int k = 0; k < 3; ++k) scan(map, camera, world, look_at(Vec3(0, 0, 2.0), Vec3(0.01, 0.0, 0.0)));
  auto snap = map.snapshot();
  for (double x : {-0.25, 0.05, 0.35}) {
    float d = 0;
    ASSERT_TRUE(snap->voxel_value(map.grid().voxel_of(Vec3(x, 0.05, 0.05)), &d));
    EXPECT_NEAR(d, 0.02, 0.005);
    ASSERT_TRUE(snap->voxel_value(map.grid().voxel_of(Vec3(x, 0.05, 0.15)), &d));
    EXPECT_NEAR(d, 0.12, 0.005);
    ASSERT_TRUE(snap->voxel_value(map.grid().voxel_of(Vec3(x, 0.05, -0.05)), &d));
    EXPECT_NEAR(d, -0.08, 0.005);
  }
}

TEST(Esdf, IntegratedSceneMatchesTheAnalyticDistance) {
  World world({plane(Vec3(0, 0, 0.03), Vec3::UnitZ()), sphere(Vec3(0.6, 0.4, 0.5), 0.4)});
  VoxelEsdfMap map(coarse_config(0.1));
  DepthCamera camera = small_camera();
  for (const Vec3& p : {Vec3(-2, 0, 1.5), Vec3(2.5, 1, 1.5), Vec3(0.5, -2.5, 1.2), Vec3(0.5, 2.5, 1.8)}) {
    scan(map, camera, world, look_at(p, Vec3(0.6, 0.4, 0.3)));
  }
  auto snap = map.snapshot();
  double sum = 0;
  std::size_t n = 0;
  map.grid().for_each_block([&](const Block* b) {
    for (int i = 0; i < map.grid().voxels_per_block(); ++i) {
      if (b->tsdf[i].weight <= 0 || b->tsdf[i].distance <= 0) continue;
      const Vec3 c = map.grid().centre(map.grid().voxel_coords(*b, i));
      const double truth = world.distance(c);
      if (truth <= 0 || truth > 0.8 || std::abs(c.x()) > 1.5 || std::abs(c.y()) > 1.5) continue;
      float d = 0;
      ASSERT_TRUE(snap->voxel_value(map.grid().voxel_coords(*b, i), &d));
      sum += std::abs(d - truth);
      ++n;
    }
  });
  ASSERT_GT(n, 1000u);
  EXPECT_LT(sum / n, 0.02);  // a fifth of a voxel
}

TEST(Esdf, ObstacleAppearsAndDisappearsAfterOneScan) {
  const World empty = room_with({});
  const World with_box = room_with({box(Vec3(1.5, 0, 0.5), Vec3(0.4, 0.4, 1.0))});
  VoxelEsdfMap map(coarse_config(0.1));
  // Free space is carved only by rays passing within free_ray_radius_voxels of a voxel centre,
  // so one scan clears a region when its rays are at most about half a voxel apart there.
  DepthCamera camera = small_camera(256, 192);
  const Pose pose = look_at(Vec3(-1, 0, 1.0), Vec3(1.5, 0, 0.3));
  const Vec3 probe(1.15, 0.0, 0.55);  // 15 cm in front of the box face, 55 cm above the floor
  auto probe_distance = [&] { return map.snapshot()->distance(probe); };

  for (int k = 0; k < 5; ++k) scan(map, camera, empty, pose);
  EXPECT_NEAR(probe_distance(), 0.55, 0.03);
  scan(map, camera, with_box, pose);  // one scan of the new obstacle
  EXPECT_NEAR(probe_distance(), 0.15, 0.03);
  for (int k = 0; k < 5; ++k) scan(map, camera, with_box, pose);
  EXPECT_NEAR(probe_distance(), 0.15, 0.03);
  scan(map, camera, empty, pose);  // one scan after it left
  EXPECT_NEAR(probe_distance(), 0.55, 0.03);
}

}  // namespace

namespace {

TEST(Esdf, ARotatingLidarScanMapsTheRoom) {
  const World world = room_with({sphere(Vec3(1.5, 0.5, 1.0), 0.5)});
  VoxelEsdfMap map(coarse_config(0.1));
  LidarOptions o;
  o.channels = 32;
  o.horizontal_samples = 720;
  o.vertical_fov_min_deg = -45;
  o.vertical_fov_max_deg = 45;
  Lidar lidar(o);
  Pose pose;
  pose.position = Vec3(-0.5, 0, 1.0);
  const SensorScan s = lidar.capture(world, pose);
  const FrameReport r = map.integrate(s.cloud, s.sensor);
  EXPECT_EQ(r.integration.points_used, s.cloud.size());
  // Between the sensor and the sphere, about 30 cm from it: observed, at the right distance.
  const Vec3 probe(0.7, 0.4, 1.0);
  FieldSamples out;
  map.snapshot()->evaluate(Points(probe), out, true);
  const double truth = world.distance(probe);
  EXPECT_EQ(out.status[0], PointStatus::kObserved);
  EXPECT_NEAR(out.distance[0], truth, 0.03);
}

}  // namespace

namespace {

/// The flight LiDAR's 16 rings over +-15 degrees, `horizontal_samples` azimuth steps.
Lidar flight_lidar(int horizontal_samples) {
  LidarOptions o;
  o.channels = 16;
  o.horizontal_samples = horizontal_samples;
  return Lidar(o);
}

/// One scan from each sensor position (identity orientation) integrated into `map`.
void scan_from(VoxelEsdfMap& map, const World& world, Lidar lidar, const std::vector<Vec3>& positions) {
  for (const Vec3& position : positions) {
    Pose pose;
    pose.position = position;
    const SensorScan s = lidar.capture(world, pose);
    map.integrate(s.cloud, s.sensor);
  }
}

/// The flight voxel pipeline's reading of unseen space: free, its distance to the seen surfaces
/// less a 0.5 m margin, at most 1 m.
Config unseen_as_free_config() {
  Config config = coarse_config(0.1);
  config.esdf_max_distance = 2.0;
  config.unknown_space = UnknownPolicy::kFree;
  config.unknown_margin = 0.5;
  config.unknown_max_distance = 1.0;
  return config;
}

/// `live` saved to a file and loaded into a new map of `config`, as a planner process that
/// reloads the mapping process's snapshots does.
std::unique_ptr<VoxelEsdfMap> reloaded(const VoxelEsdfMap& live, const Config& config, const std::string& file_name) {
  const std::string path = ::testing::TempDir() + file_name;
  live.save(path);
  auto loaded = std::make_unique<VoxelEsdfMap>(config);
  loaded->load(path);
  std::remove(path.c_str());
  return loaded;
}

// A vehicle's LiDAR flying past a pole, as in a flight. A planner process that reloads the mapping
// process's snapshots rebuilds the ESDF from the saved TSDF; it must observe the same voxels and
// read the same distances within the incremental ESDF's own tolerances: sites that moved less
// than site_update_voxels are not re-propagated, and the 26-neighbour propagation's result
// depends on the order sites arrive in (both well under a voxel).
TEST(Esdf, MapRebuiltFromItsSavedFileEqualsTheIncrementalOne) {
  const World world = room_with({box(Vec3(2.0, 0.1, 1.5), Vec3(0.3, 0.3, 3.0))}, 6.0, 3.0);
  Config config = coarse_config(0.1);
  config.esdf_max_distance = 2.0;
  VoxelEsdfMap live(config);
  std::vector<Vec3> positions;
  for (int k = 0; k < 12; ++k) positions.emplace_back(-3.0 + 0.5 * k, 0.2 * std::sin(0.7 * k), 1.2);
  scan_from(live, world, flight_lidar(900), positions);
  const auto loaded = reloaded(live, config, "esdf_rebuilt_equals_incremental.c3vox");

  auto a = live.snapshot();
  auto b = loaded->snapshot();
  std::size_t compared = 0, observed_differently = 0, over_half_voxel = 0;
  double worst = 0;
  live.grid().for_each_block([&](const Block* blk) {
    for (int i = 0; i < live.grid().voxels_per_block(); ++i) {
      const Index3 v = live.grid().voxel_coords(*blk, i);
      float da = 0, db = 0;
      const bool ka = a->voxel_value(v, &da);
      const bool kb = b->voxel_value(v, &db);
      if (ka != kb) ++observed_differently;
      if (!ka || !kb) continue;
      ++compared;
      const double diff = std::abs(da - db);
      worst = std::max(worst, diff);
      if (diff > 0.5 * config.voxel_size) ++over_half_voxel;
    }
  });
  EXPECT_GT(compared, 100000u);
  EXPECT_EQ(observed_differently, 0u);
  EXPECT_LT(worst, config.voxel_size);
  EXPECT_LT(over_half_voxel, compared / 500) << "of " << compared;  // under 0.2 %
}

// The same flight with the flight pipeline's unseen-space reading: what unobserved space reads
// (distance to the seen surfaces less the margin, capped) must not change when the planner
// reloads the map from its file either.
TEST(Esdf, UnseenSpaceReadsTheSameAfterTheMapIsReloaded) {
  const World world = room_with({box(Vec3(2.0, 0.1, 1.5), Vec3(0.3, 0.3, 3.0))}, 6.0, 3.0);
  const Config config = unseen_as_free_config();
  VoxelEsdfMap live(config);
  scan_from(live, world, flight_lidar(360), {Vec3(0.0, 0.0, 1.5), Vec3(0.2, 0.0, 1.5), Vec3(0.4, 0.0, 1.5)});
  const auto loaded = reloaded(live, config, "esdf_unseen_reloaded.c3vox");

  std::vector<Vec3> grid;
  for (double x = 0.0; x <= 4.0; x += 0.05)
    for (double y = -1.0; y <= 1.0; y += 0.05)
      for (double z = 0.5; z <= 3.5; z += 0.05) grid.emplace_back(x, y, z);
  Points probes(3, static_cast<Eigen::Index>(grid.size()));
  for (std::size_t i = 0; i < grid.size(); ++i) probes.col(static_cast<Eigen::Index>(i)) = grid[i];
  FieldSamples a, b;
  live.snapshot()->evaluate(probes, a, true);
  loaded->snapshot()->evaluate(probes, b, true);
  std::size_t differ = 0, status_differ = 0;
  double worst = 0;
  Vec3 worst_at = Vec3::Zero();
  for (Eigen::Index q = 0; q < probes.cols(); ++q) {
    if (a.status[q] != b.status[q]) ++status_differ;
    const double d = std::abs(a.distance[q] - b.distance[q]);
    if (d > 0.05) ++differ;
    if (d > worst) {
      worst = d;
      worst_at = probes.col(q);
    }
  }
  EXPECT_EQ(status_differ, 0u);
  EXPECT_LT(differ, grid.size() / 500) << "of " << grid.size() << "; worst " << worst << " m at " << worst_at.transpose();
}

// One scan of a pole from 1.2 m, as at a flight's start: the rings see its face up to ~1.8 m.
// Over the pole, above every ring, unseen space reads its distance to the seen face less the
// margin, up to the ceiling, so it changes like a distance: between grid neighbours 5 cm apart
// by at most 5 cm (a little more for the trilinear blend). With the ESDF grown a single ring of
// 0.8 m blocks, the reading stepped up to the ceiling at the ring's edge (854 steps of up to
// 0.11 m here): a gradient into unseen space that drew plans over the pole's unseen top.
TEST(Esdf, UnseenSpaceAroundAHalfSeenPoleChangesLikeADistance) {
  const World world = room_with({box(Vec3(1.5, 0.15, 2.0), Vec3(0.6, 0.6, 4.0))}, 8.0, 5.0);
  VoxelEsdfMap map(unseen_as_free_config());
  scan_from(map, world, flight_lidar(360), {Vec3(0.0, 0.0, 1.5)});

  const double step = 0.05;
  const int n = 31;  // x 0.5 .. 2, y -0.75 .. 0.75, z 2.6 .. 4.1: over the pole, above every ring
  Points grid(3, n * n * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) grid.col((i * n + j) * n + k) = Vec3(0.5 + step * i, -0.75 + step * j, 2.6 + step * k);
  FieldSamples out;
  map.snapshot()->evaluate(grid, out, false);
  auto index = [&](int i, int j, int k) { return (i * n + j) * n + k; };
  auto unseen = [&](int q) { return out.status[q] == PointStatus::kUnknown; };
  int unknown = 0, jumps = 0;
  double worst = 0.0;
  for (int i = 0; i + 1 < n; ++i)
    for (int j = 0; j + 1 < n; ++j)
      for (int k = 0; k + 1 < n; ++k) {
        const int q = index(i, j, k);
        if (!unseen(q)) continue;
        ++unknown;
        for (const int r : {index(i + 1, j, k), index(i, j + 1, k), index(i, j, k + 1)}) {
          if (!unseen(r)) continue;
          const double change = std::abs(out.distance[r] - out.distance[q]);
          worst = std::max(worst, change);
          jumps += change > 1.5 * step;
        }
      }
  EXPECT_GT(unknown, (n - 1) * (n - 1) * (n - 1) * 9 / 10);
  EXPECT_EQ(jumps, 0) << "largest change between neighbours " << worst << " m";
}

}  // namespace
