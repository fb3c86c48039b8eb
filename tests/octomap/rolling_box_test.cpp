// octomap_field's rolling EDT box (rolling_margin > 0): the box follows the region of interest,
// and inside it the values, gradients and statuses equal those of the EDT over the whole map, up
// to which of several obstacle cells equidistant from a cell centre each EDT keeps as the nearest
// (the field reads the distance to the nearest of its corners' nearest obstacle cells: where two
// are as near to a centre, the two EDTs may keep different ones, a few millimetres apart from the
// point between the centres).
// The map is generated here: a 12 x 6 x 3 m OcTree at 0.1 m, observed free except for boxes
// (obstacles) and one unobserved block.

#include "plugin_fixture.hpp"
#include "temp_dir.hpp"

#include <c3to/distance_field.hpp>
#include <c3to/error.hpp>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <string>

namespace c3to {
namespace {

const Aabb kMap{Vec3(0.0, 0.0, 0.0), Vec3(12.0, 6.0, 3.0)};

bool in_any(const std::vector<Aabb>& boxes, const Vec3& p) {
  for (const Aabb& b : boxes)
    if (b.contains(p)) return true;
  return false;
}

/// Writes the generated map and returns its path.
std::string write_map(const test::TempDir& directory) {
  const double res = 0.1;
  octomap::OcTree tree(res);
  const std::vector<Aabb> obstacles = {{Vec3(2.0, 1.0, 0.0), Vec3(2.6, 4.0, 2.5)},
                                       {Vec3(5.0, 3.0, 0.5), Vec3(6.2, 3.6, 3.0)},
                                       {Vec3(8.3, 0.0, 0.0), Vec3(8.7, 2.5, 3.0)},
                                       {Vec3(10.0, 4.0, 1.0), Vec3(11.0, 5.0, 2.0)}};
  const Aabb unobserved{Vec3(6.5, 0.5, 0.5), Vec3(7.5, 1.5, 1.5)};
  for (double z = 0.5 * res; z < kMap.max.z(); z += res)
    for (double y = 0.5 * res; y < kMap.max.y(); y += res)
      for (double x = 0.5 * res; x < kMap.max.x(); x += res) {
        const Vec3 p(x, y, z);
        if (unobserved.contains(p)) continue;
        tree.updateNode(octomap::point3d(float(x), float(y), float(z)), in_any(obstacles, p), true);
      }
  tree.updateInnerOccupancy();
  const std::string path = directory.file("generated.bt");
  EXPECT_TRUE(tree.writeBinary(path));
  return path;
}

std::shared_ptr<FieldSource> make(const std::string& map, const std::string& unknown_space, double rolling_margin) {
  return test::make_field("octomap_field", "octomap_field",
                          {{"map_file", map}, {"max_distance", 1.0}, {"unknown_space", unknown_space},
                           {"rolling_margin", rolling_margin}});
}

/// Compares `rolling` with `whole` on a lattice of points (off the voxel lattice) inside the
/// served box (the rolling snapshot's bounds less their outermost cell, where the interpolation
/// is held constant towards the faces); returns how many points were compared. Distances agree to
/// kTieTolerance, gradients to kTieGradientTolerance (see the file's comment).
constexpr double kTieTolerance = 0.005;
constexpr double kTieGradientTolerance = 0.1;
int expect_equal_inside(const DistanceField& rolling, const DistanceField& whole, const std::string& where) {
  Aabb b = rolling.bounds();
  b.min.array() += 0.1;
  b.max.array() -= 0.1;
  // A lattice fixed in the world that never meets a cell-centre plane (k * 0.1 + 0.05), where
  // the interpolant has a kink and its one-sided gradient depends on the grid's first cell.
  std::vector<Vec3> points;
  auto first = [](double lo, double offset, double step) { return offset + step * std::ceil((lo - offset) / step); };
  for (double z = first(b.min.z(), 0.0137, 0.137); z < b.max.z(); z += 0.137)
    for (double y = first(b.min.y(), 0.0213, 0.113); y < b.max.y(); y += 0.113)
      for (double x = first(b.min.x(), 0.0371, 0.109); x < b.max.x(); x += 0.109) points.emplace_back(x, y, z);
  Points p(3, Eigen::Index(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) p.col(Eigen::Index(i)) = points[i];
  FieldSamples r, w;
  rolling.evaluate(p, r, true);
  whole.evaluate(p, w, true);
  int compared = 0, mismatches = 0;
  for (Eigen::Index i = 0; i < p.cols(); ++i) {
    EXPECT_NE(r.status[std::size_t(i)], PointStatus::kOutside) << where << " at " << p.col(i).transpose();
    if (w.status[std::size_t(i)] == PointStatus::kOutside) continue;  // beyond the whole map's box
    ++compared;
    const bool same = r.status[std::size_t(i)] == w.status[std::size_t(i)] &&
                      std::abs(r.distance[i] - w.distance[i]) <= kTieTolerance &&
                      (r.gradient.col(i) - w.gradient.col(i)).norm() <= kTieGradientTolerance;
    if (!same && ++mismatches <= 5) {
      ADD_FAILURE() << where << " at " << p.col(i).transpose() << ": rolling " << r.distance[i] << " ("
                    << to_string(r.status[std::size_t(i)]) << ", gradient " << r.gradient.col(i).transpose() << "), whole map "
                    << w.distance[i] << " (" << to_string(w.status[std::size_t(i)]) << ", gradient "
                    << w.gradient.col(i).transpose() << ")";
    }
  }
  EXPECT_EQ(mismatches, 0) << where;
  return compared;
}

class RollingBox : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir();
    map_ = new std::string(write_map(*dir_));
  }
  static void TearDownTestSuite() {
    delete map_;
    delete dir_;
  }
  static test::TempDir* dir_;
  static std::string* map_;
};
test::TempDir* RollingBox::dir_ = nullptr;
std::string* RollingBox::map_ = nullptr;

TEST_P(RollingBox, FollowsTheRegionAndMatchesTheWholeMapEdt) {
  const auto whole = make(*map_, GetParam(), 0.0);
  const auto rolling = make(*map_, GetParam(), 0.5);
  const FieldPtr whole_snapshot = whole->snapshot();
  ASSERT_NE(whole_snapshot, nullptr);

  const Vec3 window(3.0, 3.0, 2.0);
  std::uint64_t revision = 0;
  Vec3 last_centre = Vec3::Constant(-100.0);
  int moves = 0;
  // A vehicle flying the map's length and back down, with a region at every 0.25 m.
  for (double s = 0.0; s <= 1.0 + 1e-9; s += 0.025) {
    const Vec3 position = Vec3(1.0, 1.5, 1.0) + s * Vec3(10.0, 3.0, 1.0);
    const Aabb region = Aabb::from_centre(position, window);
    rolling->set_region_of_interest(region);
    const FieldPtr snapshot = rolling->snapshot();
    ASSERT_NE(snapshot, nullptr);
    EXPECT_TRUE(snapshot->bounds().contains(region.min) && snapshot->bounds().contains(region.max))
        << "the served box does not hold the region at " << position.transpose();
    // The served box is the region grown by the margin (to whole voxels), never the map.
    EXPECT_LE(snapshot->bounds().size().x(), window.x() + 2 * (0.5 + 0.1) + 0.2);
    if (snapshot->revision() != revision) {
      ++moves;
      revision = snapshot->revision();
      EXPECT_GT((position - last_centre).cwiseAbs().maxCoeff(), 0.5 - 1e-9) << "moved while the region was inside";
      last_centre = position;
      const int compared = expect_equal_inside(*snapshot, *whole_snapshot, "box around " + std::to_string(position.x()));
      EXPECT_GT(compared, 1000);
    }
  }
  // 10 m along x with 0.5 m of slack on each side: a move about every metre, not every region.
  EXPECT_GE(moves, 8);
  EXPECT_LE(moves, 20);
}

TEST_P(RollingBox, ScansOutsideTheBoxAppearWhenItMovesThere) {
  const auto whole = make(*map_, GetParam(), 0.0);
  const auto rolling = make(*map_, GetParam(), 0.5);
  rolling->set_region_of_interest(Aabb::from_centre(Vec3(1.5, 3.0, 1.5), Vec3(2.0, 2.0, 2.0)));
  const std::uint64_t before = rolling->snapshot()->revision();
  // A wall of hits at x = 7.05 in the unobserved block (observed free voxels are clamped and
  // take more than one hit to flip), far outside the box, and one hit inside it at x = 1.35.
  PointCloud cloud;
  for (double y = 0.6; y <= 1.4; y += 0.05)
    for (double z = 0.6; z <= 1.4; z += 0.05) cloud.points.emplace_back(7.05, y, z);
  cloud.points.emplace_back(1.35, 3.05, 1.55);
  Pose sensor;
  sensor.position = Vec3(4.0, 1.0, 1.0);
  whole->map_updater()->integrate(cloud, sensor);
  rolling->map_updater()->integrate(cloud, sensor);
  EXPECT_GT(rolling->snapshot()->revision(), before) << "an update inside the box publishes";
  expect_equal_inside(*rolling->snapshot(), *whole->snapshot(), "after the scan, box at the start");
  rolling->set_region_of_interest(Aabb::from_centre(Vec3(6.0, 1.5, 1.5), Vec3(2.0, 2.0, 2.0)));
  const FieldPtr moved = rolling->snapshot();
  EXPECT_LT(moved->distance(Vec3(6.93, 1.03, 1.03)), 0.1) << "the wall scanned outside the box is missing";
  expect_equal_inside(*moved, *whole->snapshot(), "after the scan, box at the wall");
}

TEST_P(RollingBox, ServesTheWholeMapUntilTheFirstRegion) {
  // A user that never sets a region (a ROS node, c3to probe) gets the whole map's field.
  const auto whole = make(*map_, GetParam(), 0.0);
  const auto rolling = make(*map_, GetParam(), 0.5);
  const FieldPtr before = rolling->snapshot();
  ASSERT_NE(before, nullptr) << "a rolling source asked for a snapshot before any region serves nothing";
  const Aabb whole_box = whole->snapshot()->bounds();
  EXPECT_TRUE(before->bounds().contains(whole_box.min) && before->bounds().contains(whole_box.max))
      << "before any region the served box is not the whole map's";
  EXPECT_NE(before->describe().find("no region of interest yet"), std::string::npos) << before->describe();
  EXPECT_GT(expect_equal_inside(*before, *whole->snapshot(), "the whole map, before any region"), 10000);

  // Scans update the whole-map field as they do the map-following one.
  PointCloud cloud;
  for (double y = 0.6; y <= 1.4; y += 0.05)
    for (double z = 0.6; z <= 1.4; z += 0.05) cloud.points.emplace_back(7.05, y, z);
  Pose sensor;
  sensor.position = Vec3(4.0, 1.0, 1.0);
  whole->map_updater()->integrate(cloud, sensor);
  rolling->map_updater()->integrate(cloud, sensor);
  EXPECT_GT(rolling->snapshot()->revision(), before->revision()) << "a scan before any region published nothing";
  expect_equal_inside(*rolling->snapshot(), *whole->snapshot(), "the whole map, after a scan");

  // The first region replaces the whole map by the box around it.
  const Vec3 window(3.0, 3.0, 2.0);
  rolling->set_region_of_interest(Aabb::from_centre(Vec3(6.0, 1.5, 1.5), window));
  const FieldPtr boxed = rolling->snapshot();
  EXPECT_LE(boxed->bounds().size().x(), window.x() + 2 * (0.5 + 0.1) + 0.2) << "the first region kept the whole map";
  EXPECT_NE(boxed->describe().find("(rolling, margin 0.5 m) serving"), std::string::npos) << boxed->describe();
  EXPECT_GT(expect_equal_inside(*boxed, *whole->snapshot(), "the box after the first region"), 1000);
}

TEST(RollingBoxSurvey, ScansBeforeAnyRegionWaitInTheOctreeForTheFirstOne) {
  // A flight's survey before take-off integrates scans into an empty rolling source and sets its
  // first region afterwards: the region's box holds what the survey saw.
  const auto field = test::make_field("octomap_field", "octomap_field",
                                      {{"max_distance", 1.0}, {"unknown_space", "free"}, {"rolling_margin", 0.5}});
  PointCloud wall;
  for (double y = -1.0; y <= 1.0; y += 0.05)
    for (double z = 0.5; z <= 2.0; z += 0.05) wall.points.emplace_back(3.05, y, z);
  Pose sensor;
  sensor.position = Vec3(0.0, 0.0, 1.2);
  field->map_updater()->integrate(wall, sensor);
  field->set_region_of_interest(Aabb::from_centre(Vec3(1.5, 0.0, 1.2), Vec3(3.0, 3.0, 2.0)));
  const FieldPtr snapshot = field->snapshot();
  ASSERT_NE(snapshot, nullptr);
  FieldSamples s;
  snapshot->evaluate(Points(Vec3(2.5, 0.0, 1.2)), s, false);
  EXPECT_EQ(s.status[0], PointStatus::kObserved);
  EXPECT_NEAR(s.distance[0], 0.5, 0.1) << "the wall the survey saw 0.5 m away is missing";
  const auto empty = test::make_field("octomap_field", "octomap_field", {{"rolling_margin", 0.5}});
  EXPECT_EQ(empty->snapshot(), nullptr) << "an empty map has no box to serve";
}

INSTANTIATE_TEST_SUITE_P(UnknownSpace, RollingBox, ::testing::Values("free", "occupied"));

TEST(RollingBoxInput, RejectsBoundsWithARollingBoxAndBadRegions) {
  try {
    test::make_field("octomap_field", "octomap_field",
                     {{"rolling_margin", 1.0}, {"bounds_min", test::vec(0, 0, 0)}, {"bounds_max", test::vec(1, 1, 1)}});
    ADD_FAILURE() << "rolling_margin with bounds_min/bounds_max was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bounds_min/bounds_max"), std::string::npos) << e.what();
  }
  const auto field = test::make_field("octomap_field", "octomap_field", {{"rolling_margin", 1.0}});
  const double nan = std::nan("");
  try {
    field->set_region_of_interest(Aabb{Vec3(nan, 0, 0), Vec3(1, 1, 1)});
    ADD_FAILURE() << "a NaN region was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("region of interest"), std::string::npos) << e.what();
  }
  EXPECT_THROW(field->set_region_of_interest(Aabb{}), Error);
  // An empty map still serves the region, as unknown space.
  field->set_region_of_interest(Aabb{Vec3(0, 0, 0), Vec3(1, 1, 1)});
  ASSERT_NE(field->snapshot(), nullptr);
  FieldSamples s;
  field->snapshot()->evaluate(Points(Vec3(0.5, 0.5, 0.5)), s, false);
  EXPECT_EQ(s.status[0], PointStatus::kUnknown);
}

}  // namespace
}  // namespace c3to
