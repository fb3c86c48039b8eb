// octomap_field on a map whose EDT at the map's resolution does not fit max_edt_memory_mb: it is
// served at a coarser octree level, conservatively (occupied wins, free only when all observed),
// checked against brute-force distances to the occupied voxels; the cell classification itself;
// incremental updates and the rolling box at a coarse level; and the error when even the
// coarsest level does not fit. The maps are generated here at 2 cm.

#include "octree_level.hpp"
#include "log_capture.hpp"
#include "plugin_fixture.hpp"
#include "temp_dir.hpp"

#include <c3to/distance_field.hpp>
#include <c3to/error.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <random>
#include <string>

namespace c3to {
namespace {

using ::testing::HasSubstr;
using test::LogCapture;
using test::make_field;
using test::vec;
using octomap_field::CellState;
using octomap_field::classify_cells;

constexpr double kFine = 0.02;
const Aabb kMap{Vec3(0.0, 0.0, 0.0), Vec3(1.6, 1.6, 1.0)};
/// A wall across the map, a box off the 8 cm lattice and one on it (whose corners are the worst
/// case for a coarse cell's distance: the occupied voxel in the cell corner nearest a query).
const std::vector<Aabb> kObstacles = {{Vec3(0.30, 0.0, 0.0), Vec3(0.36, 1.6, 1.0)},
                                      {Vec3(1.01, 0.70, 0.30), Vec3(1.23, 0.94, 0.58)},
                                      {Vec3(0.64, 1.12, 0.48), Vec3(0.80, 1.28, 0.64)}};
/// Voxels never observed (a block off the lattice of every level).
const Aabb kUnobserved{Vec3(1.30, 1.22, 0.50), Vec3(1.46, 1.50, 0.74)};

octomap::OcTreeKey key_of(int i, int j, int k) {
  return octomap::OcTreeKey(octomap::key_type(i + 32768), octomap::key_type(j + 32768), octomap::key_type(k + 32768));
}

Vec3 centre(int i, int j, int k) { return (Vec3(i, j, k).array() + 0.5).matrix() * kFine; }

/// Every voxel of kMap observed (except kUnobserved), occupied when its centre is in an
/// obstacle; `occupied` gets the occupied voxels' boxes.
std::string write_map(const test::TempDir& dir, std::vector<Aabb>* occupied = nullptr) {
  octomap::OcTree tree(kFine);
  const Eigen::Vector3i n = (kMap.max / kFine).array().round().cast<int>();
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) {
        const Vec3 c = centre(i, j, k);
        if (kUnobserved.contains(c)) continue;
        bool inside = false;
        for (const Aabb& b : kObstacles) inside = inside || b.contains(c);
        tree.updateNode(key_of(i, j, k), inside, true);
        if (inside && occupied != nullptr) occupied->push_back(Aabb{c - Vec3::Constant(kFine / 2), c + Vec3::Constant(kFine / 2)});
      }
  tree.updateInnerOccupancy();
  const std::string path = dir.file("fine.bt");
  EXPECT_TRUE(tree.writeBinary(path));  // pruned: large free leaves, as a real map has
  return path;
}

double box_distance(const Vec3& p, const Aabb& b) { return (b.min - p).cwiseMax(p - b.max).cwiseMax(0.0).norm(); }

/// Brute force: the distance from p to the nearest occupied voxel (0 inside one).
double exact_distance(const Vec3& p, const std::vector<Aabb>& voxels) {
  double d = 1e9;
  for (const Aabb& v : voxels) d = std::min(d, box_distance(p, v));
  return d;
}

Points random_points(int n, const Aabb& box, unsigned seed) {
  std::mt19937 rng(seed);
  Points p(3, n);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) p(a, i) = std::uniform_real_distribution<double>(box.min[a], box.max[a])(rng);
  return p;
}

FieldSamples query(const FieldSource& source, const Points& points) {
  FieldSamples s;
  source.snapshot()->evaluate(points, s, true);
  return s;
}

// The 2 cm EDT over the map grown by max_distance (2.2 x 2.2 x 1.6 m) needs ~45 MiB, at 4 cm
// ~6 MiB, at 8 cm under 1 MiB: a 2 MiB limit gives 8 cm cells.
const test::ParamList kCoarse = {{"max_distance", 0.3}, {"max_edt_memory_mb", 2.0}};

test::ParamList with(test::ParamList params, const std::string& map, const std::string& unknown_space) {
  params.emplace_back("map_file", map);
  params.emplace_back("unknown_space", unknown_space);
  return params;
}

TEST(CoarseEdt, AFineMapOverTheLimitIsServedCoarserAndConservatively) {
  test::TempDir dir;
  std::vector<Aabb> occupied;
  const std::string map = write_map(dir, &occupied);
  std::shared_ptr<FieldSource> field;
  LogCapture log;
  ASSERT_NO_THROW(field = make_field("octomap_field", "octomap_field", with(kCoarse, map, "free")));
  // The warning names the file, the resolution used, the memory and the limit.
  EXPECT_THAT(log.text(), HasSubstr(map));
  EXPECT_THAT(log.text(), HasSubstr("serving it at 0.08 m"));
  EXPECT_THAT(log.text(), HasSubstr("max_edt_memory_mb = 2"));
  EXPECT_THAT(log.text(), HasSubstr("MiB"));
  const std::string described = field->snapshot()->describe();
  EXPECT_THAT(described, HasSubstr("cells of 0.08 m, coarser than the map"));
  EXPECT_THAT(described, HasSubstr("OcTree 0.02 m"));

  const double coarse = 0.08, saturated = 0.3;
  const Points p = random_points(3000, Aabb{Vec3::Constant(0.02), kMap.max - Vec3::Constant(0.02)}, 7);
  const FieldSamples s = query(*field, p);
  int free_checked = 0, inside_checked = 0;
  double worst_over = -1e9, worst_under = -1e9;
  for (int i = 0; i < p.cols(); ++i) {
    const Vec3 x = p.col(i);
    const double exact = exact_distance(x, occupied);
    if (exact == 0.0) {
      EXPECT_LT(s.distance[i], 0.0) << "inside an obstacle at " << x.transpose();
      EXPECT_EQ(s.status[i], PointStatus::kObserved);
      ++inside_checked;
      continue;
    }
    // Never larger than the exact distance by more than the fine resolution...
    EXPECT_LE(s.distance[i], exact + kFine) << x.transpose();
    // ... and not smaller than it by more than a coarse cell's diagonal and a voxel.
    EXPECT_GE(s.distance[i], std::min(exact, saturated) - (std::sqrt(3.0) * coarse + kFine)) << x.transpose();
    worst_over = std::max(worst_over, s.distance[i] - exact);
    worst_under = std::max(worst_under, std::min(exact, saturated) - s.distance[i]);
    ++free_checked;
  }
  EXPECT_GT(free_checked, 2500);
  EXPECT_GT(inside_checked, 50);
  std::printf("coarse EDT at 0.08 m: over the exact distance by at most %.4f m, under by at most %.4f m (%d points)\n",
              worst_over, worst_under, free_checked);
  // The obstacles' centres read inside, and so do the centres of their faces' voxels. (Their
  // corners are rounded as at any resolution, by up to a coarse cell: covered by the bound above.)
  for (const Aabb& b : kObstacles) {
    EXPECT_LT(field->snapshot()->distance(b.centre()), 0.0) << b.centre().transpose();
    for (int a = 0; a < 3; ++a)
      for (const double side : {-1.0, 1.0}) {
        Vec3 p = b.centre();
        p[a] = (side < 0 ? b.min[a] : b.max[a]) - side * 0.5 * kFine;
        EXPECT_LT(field->snapshot()->distance(p), 0.0) << p.transpose();
      }
  }

  // With room for the fine EDT the same map is served at its own resolution.
  auto fine = make_field("octomap_field", "octomap_field",
                         with({{"max_distance", 0.3}, {"max_edt_memory_mb", 100.0}}, map, "free"));
  EXPECT_THAT(fine->snapshot()->describe(), ::testing::Not(HasSubstr("coarser than the map")));
}

TEST(CoarseEdt, UnknownSpaceKeepsItsMeaningAtACoarseLevel) {
  test::TempDir dir;
  const std::string map = write_map(dir);
  auto field = make_field("octomap_field", "octomap_field", with(kCoarse, map, "occupied"));
  // Inside the unobserved block, and in an 8 cm cell only partly observed at its edge: unknown,
  // and as unknown_space says an obstacle.
  for (const Vec3& p : std::vector<Vec3>{kUnobserved.centre(), Vec3(1.31, 1.23, 0.51)}) {
    FieldSamples s = query(*field, Points(p));
    EXPECT_EQ(s.status[0], PointStatus::kUnknown) << p.transpose();
    EXPECT_LE(s.distance[0], 0.0) << p.transpose();
  }
  // Far from everything, in observed free space: observed and clearly free.
  FieldSamples s = query(*field, Points(Vec3(0.8, 0.4, 0.2)));
  EXPECT_EQ(s.status[0], PointStatus::kObserved);
  EXPECT_GT(s.distance[0], 0.1);
  // Outside the map: the unobserved margin is solid.
  EXPECT_LT(field->snapshot()->distance(Vec3(-0.2, 0.8, 0.5)), 0.0);
}

TEST(CoarseEdt, CellsAreOccupiedWhenAnyVoxelIsAndFreeOnlyWhenAllAreObservedFree) {
  octomap::OcTree tree(0.1);
  auto set = [&](int i, int j, int k, bool occupied) { tree.updateNode(key_of(i, j, k), occupied, true); };
  // Level-1 cells (2 x 2 x 2 voxels) along x: cell 0 all free but one occupied voxel, cell 1 all
  // free, cell 2 free but one voxel unobserved, cell 3 unobserved; cells 4-5 one free 4^3 block
  // (pruned to one leaf).
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 6; ++i)
        if (!(i == 5 && j == 1 && k == 1)) set(i, j, k, i == 1 && j == 0 && k == 1);
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 8; i < 12; ++i) set(i, j, k, false);
  tree.updateInnerOccupancy();
  tree.prune();
  const std::vector<CellState> level1 = classify_cells(tree, 1, Eigen::Vector3i::Zero(), Eigen::Vector3i(6, 2, 2));
  const std::vector<CellState> row = {CellState::kOccupied, CellState::kFree, CellState::kUnknown,
                                      CellState::kUnknown, CellState::kFree, CellState::kFree};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(level1[std::size_t(i)], row[std::size_t(i)]) << "cell " << i;
  EXPECT_EQ(level1[6 + 4], CellState::kFree);   // (4, 1, 0): inside the pruned block
  EXPECT_EQ(level1[6 + 2], CellState::kUnknown);  // (2, 1, 0): the unobserved voxels' cell row
  // Level 2 (4^3 voxels): the first cell holds the occupied voxel; the block is one free cell;
  // the cell between is partly unobserved.
  const std::vector<CellState> level2 = classify_cells(tree, 2, Eigen::Vector3i::Zero(), Eigen::Vector3i(3, 1, 1));
  EXPECT_EQ(level2[0], CellState::kOccupied);
  EXPECT_EQ(level2[1], CellState::kUnknown);
  EXPECT_EQ(level2[2], CellState::kFree);
  // Level 0 is the octree's own voxels, also across negative lattice indices.
  tree.updateNode(key_of(-3, -1, 0), true);
  const std::vector<CellState> level0 = classify_cells(tree, 0, Eigen::Vector3i(-3, -1, 0), Eigen::Vector3i(5, 2, 2));
  EXPECT_EQ(level0[0], CellState::kOccupied);
  EXPECT_EQ(level0[1], CellState::kUnknown);
  EXPECT_EQ(level0[3 + 5], CellState::kFree);  // voxel (0, 0, 0)
  EXPECT_EQ(level0[4 + 5 + 10], CellState::kOccupied);  // voxel (1, 0, 1)
}

TEST(CoarseEdt, ScansUpdateACoarseEdtAsARebuildFromTheTreeWould) {
  test::TempDir dir;
  const std::string map = write_map(dir);
  auto field = make_field("octomap_field", "octomap_field", with(kCoarse, map, "free"));
  // A scan from the middle of the free space: a small wall of returns at x = 1.45 m.
  PointCloud cloud;
  for (double y = 0.2; y <= 0.6; y += 0.01)
    for (double z = 0.1; z <= 0.4; z += 0.01) cloud.points.emplace_back(1.45, y, z);
  Pose sensor;
  sensor.position = Vec3(0.8, 0.4, 0.25);
  const Vec3 probe(1.36, 0.4, 0.25);
  const double before = field->snapshot()->distance(probe);
  // The loaded map's free voxels are clamped free: three hits make them occupied.
  for (int scan = 0; scan < 3; ++scan) field->map_updater()->integrate(cloud, sensor);
  const double after = field->snapshot()->distance(probe);
  EXPECT_LT(after, before - 0.03);  // the new wall is 9 cm away
  EXPECT_LT(field->snapshot()->distance(Vec3(1.45, 0.4, 0.25)), 0.0);
  EXPECT_THAT(field->snapshot()->describe(), HasSubstr("cells of 0.08 m"));
  // The incrementally updated EDT equals one built from the saved tree at the same level.
  field->save(dir.file("scanned.bt"));
  auto rebuilt = make_field("octomap_field", "octomap_field", with(kCoarse, dir.file("scanned.bt"), "free"));
  ASSERT_EQ(rebuilt->snapshot()->bounds().min, field->snapshot()->bounds().min);
  ASSERT_EQ(rebuilt->snapshot()->bounds().max, field->snapshot()->bounds().max);
  const Points p = random_points(3000, field->snapshot()->bounds(), 11);
  const FieldSamples a = query(*field, p), b = query(*rebuilt, p);
  for (int i = 0; i < p.cols(); ++i) {
    EXPECT_NEAR(a.distance[i], b.distance[i], 1e-5) << p.col(i).transpose();
    EXPECT_EQ(a.status[i], b.status[i]) << p.col(i).transpose();
  }
}

TEST(CoarseEdt, TheRollingBoxIsServedCoarserToo) {
  test::TempDir dir;
  std::vector<Aabb> occupied;
  const std::string map = write_map(dir, &occupied);
  // The rolling box around a 0.8 m region: (0.8 + 2 x 0.2 + 2 cells) m served plus a pad of
  // max_distance and a cell: ~1.8 M cells at 2 cm (~80 MiB), ~30 k at 8 cm.
  test::ParamList params = with(kCoarse, map, "free");
  params.emplace_back("rolling_margin", 0.2);
  auto field = make_field("octomap_field", "octomap_field", params);
  const Aabb region{Vec3(0.6, 0.4, 0.2), Vec3(1.4, 1.2, 0.8)};
  field->set_region_of_interest(region);
  ASSERT_NE(field->snapshot(), nullptr);
  EXPECT_THAT(field->snapshot()->describe(), HasSubstr("cells of 0.08 m, coarser than the map"));
  EXPECT_THAT(field->snapshot()->describe(), HasSubstr("rolling"));
  const Points p = random_points(1500, region, 5);
  const FieldSamples s = query(*field, p);
  for (int i = 0; i < p.cols(); ++i) {
    const double exact = exact_distance(p.col(i), occupied);
    EXPECT_NE(s.status[i], PointStatus::kOutside);
    if (exact == 0.0) EXPECT_LT(s.distance[i], 0.0) << p.col(i).transpose();
    else EXPECT_LE(s.distance[i], exact + kFine) << p.col(i).transpose();
  }
  // A region inside the served box keeps the snapshot; one beyond it moves the box.
  const auto first = field->snapshot();
  field->set_region_of_interest(Aabb{region.min + Vec3::Constant(0.05), region.max - Vec3::Constant(0.05)});
  EXPECT_EQ(field->snapshot(), first);
  field->set_region_of_interest(Aabb{region.min + Vec3(0.5, 0, 0), region.max + Vec3(0.5, 0, 0)});
  EXPECT_NE(field->snapshot(), first);
  EXPECT_LT(field->snapshot()->distance(kObstacles[1].centre()), 0.0);
}

TEST(CoarseEdt, ALimitEvenTheCoarsestLevelExceedsIsAClearError) {
  test::TempDir dir;
  const std::string map = write_map(dir);
  // max_distance 5 cm allows 4 cm cells at most: the map grown by 5 cm is ~48 k of them, ~2 MiB.
  EXPECT_THAT(
      [&] { make_field("octomap_field", "octomap_field", with({{"max_distance", 0.05}, {"max_edt_memory_mb", 1.0}}, map, "free")); },
      ::testing::ThrowsMessage<Error>(::testing::AllOf(HasSubstr(map), HasSubstr("more than max_edt_memory_mb = 1"),
                                                       HasSubstr("coarsest level, 0.04 m cells"),
                                                       HasSubstr("raise max_edt_memory_mb"))));
}

}  // namespace
}  // namespace c3to
