// octomap_field against analytic distances on maps the tests build, its gradient against finite
// differences, unknown-space policies, integration, saving, the memory limit and bad files.

#include "plugin_fixture.hpp"
#include "temp_dir.hpp"

#include <c3to/sensor_sim.hpp>
#include <c3to/world.hpp>

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <tuple>

namespace c3to {
namespace {

using ::testing::HasSubstr;
using test::make_field;
using test::vec;

constexpr double kRes = 0.1;

/// Signed distance to an axis-aligned box.
double box_distance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  const Vec3 c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
  const Vec3 q = (p - c).cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

/// A map at 0.1 m: every voxel of [0, 4]^3 known, those with centres inside the box occupied.
/// Voxels with x >= unknown_from_x are left unknown.
std::string write_box_map(const test::TempDir& dir, const Vec3& lo, const Vec3& hi, double unknown_from_x = 1e9) {
  octomap::OcTree tree(kRes);
  for (double x = 0.05; x < 4.0; x += kRes)
    for (double y = 0.05; y < 4.0; y += kRes)
      for (double z = 0.05; z < 4.0; z += kRes) {
        if (x >= unknown_from_x) continue;
        const Vec3 p(x, y, z);
        const bool inside = (p.array() > lo.array()).all() && (p.array() < hi.array()).all();
        tree.updateNode(octomap::point3d(float(x), float(y), float(z)), inside);
      }
  const std::string path = dir.file("box.bt");
  tree.writeBinary(path);
  return path;
}

const Vec3 kBoxLo(1.5, 1.5, 1.0), kBoxHi(2.5, 2.5, 2.0);

FieldSamples query(const FieldSource& source, const Points& points, bool gradients = true) {
  FieldSamples s;
  source.snapshot()->evaluate(points, s, gradients);
  return s;
}

Points random_points(int n, const Vec3& lo, const Vec3& hi, unsigned seed) {
  std::mt19937 rng(seed);
  Points p(3, n);
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) p(a, i) = std::uniform_real_distribution<double>(lo[a], hi[a])(rng);
  return p;
}

TEST(OctomapField, BoxMapReadsTheExactDistanceOutsideAndWithinOneVoxelInside) {
  test::TempDir dir;
  // Unknown space free: the unobserved margin around the map would otherwise be a wall.
  auto field = make_field("octomap_field", "octomap_field",
                          {{"map_file", std::string(write_box_map(dir, kBoxLo, kBoxHi))}, {"max_distance", 3.0},
                           {"unknown_space", std::string("free")}});
  const Points p = random_points(4000, Vec3(0.2, 0.2, 0.2), Vec3(3.8, 3.8, 3.8), 1);
  const FieldSamples s = query(*field, p);
  int outside_checked = 0, inside_checked = 0;
  for (int i = 0; i < p.cols(); ++i) {
    const double exact = box_distance(p.col(i), kBoxLo, kBoxHi);
    EXPECT_EQ(s.status[i], PointStatus::kObserved);
    if (exact > 0.0 && exact < 2.5) {
      // The box's faces are voxel faces: the distance to the occupied voxels is the box's.
      EXPECT_NEAR(s.distance[i], exact, 1e-6) << p.col(i).transpose();
      ++outside_checked;
    } else if (exact < 0.0) {
      // Negative inside, as deep as the box is (the box's faces are voxel faces).
      EXPECT_NEAR(s.distance[i], exact, kRes) << p.col(i).transpose();
      EXPECT_LT(s.distance[i], exact < -kRes ? 0.0 : kRes) << p.col(i).transpose();
      ++inside_checked;
    }
  }
  EXPECT_GT(outside_checked, 3000);
  EXPECT_GT(inside_checked, 50);
  EXPECT_NE(field->snapshot()->describe().find("EDT"), std::string::npos);
  // A loaded map's EDT box has the margin of a map built from clouds: max_distance on every side.
  const Aabb b = field->snapshot()->bounds();
  EXPECT_NEAR(b.min.x(), -3.0, 1e-9);
  EXPECT_NEAR(b.max.x(), 7.0, 1e-9);
}

// Between two walls with six free voxels of 0.1 m between them, the middle of the passage is
// 0.30 m from both walls' voxels. Interpolating the cell centres' distances read 0.25 m there
// (both middle centres are 0.25 m from their nearer wall), too narrow for a 0.275 m planning
// radius in a door the LiDAR mapped that wide.
TEST(OctomapField, APassageEvenVoxelsWideReadsItsFullWidthBetweenTheCentres) {
  test::TempDir dir;
  octomap::OcTree tree(kRes);
  for (double x = 0.05; x < 2.0; x += kRes)
    for (double y = 0.05; y < 0.8; y += kRes)
      for (double z = 0.05; z < 1.0; z += kRes) tree.updateNode(octomap::point3d(float(x), float(y), float(z)), y < 0.1 || y > 0.7);
  const std::string path = dir.file("passage.bt");
  ASSERT_TRUE(tree.writeBinary(path));
  auto field = make_field("octomap_field", "octomap_field", {{"map_file", path}, {"unknown_space", std::string("free")}});
  for (const double y : {0.4, 0.37, 0.43, 0.35, 0.2}) {
    const Vec3 p(1.03, y, 0.53);
    const FieldSamples s = query(*field, Points(p));
    EXPECT_NEAR(s.distance[0], std::min(y - 0.1, 0.7 - y), 1e-6) << "y " << y;
    if (std::abs(y - 0.4) > 1e-9) EXPECT_NEAR(std::abs(s.gradient(1, 0)), 1.0, 1e-9) << "y " << y;
  }
}

TEST(OctomapField, InterpolatedGradientMatchesFiniteDifferences) {
  test::TempDir dir;
  auto field = make_field("octomap_field", "octomap_field", {{"map_file", std::string(write_box_map(dir, kBoxLo, kBoxHi))}});
  const FieldPtr snap = field->snapshot();
  const Points p = random_points(500, Vec3(0.3, 0.3, 0.3), Vec3(3.7, 3.7, 3.7), 2);
  FieldSamples s;
  snap->evaluate(p, s, true);
  const double h = 1e-6;
  int checked = 0;
  for (int i = 0; i < p.cols(); ++i) {
    // Skip points within h of a cell-centre plane, where the interpolant's derivative jumps.
    const Vec3 u = (p.col(i).array() / kRes - 0.5).matrix();
    if (((u.array() - u.array().round()).abs() < 1e-4).any()) continue;
    for (int a = 0; a < 3; ++a) {
      Points pm = p.col(i), pp = p.col(i);
      pm(a, 0) -= h;
      pp(a, 0) += h;
      const double fd = (snap->distance(pp.col(0)) - snap->distance(pm.col(0))) / (2 * h);
      EXPECT_NEAR(s.gradient(a, i), fd, 1e-5) << "axis " << a << " at " << p.col(i).transpose();
    }
    ++checked;
  }
  EXPECT_GT(checked, 450);
  // Next to a face, the gradient points away from the box.
  const Vec3 g = query(*field, Points(Vec3(2.0, 2.0, 2.6))).gradient.col(0);
  EXPECT_GT(g.z(), 0.9);
}

TEST(OctomapField, UnknownSpaceFollowsThePolicyAndIsReported) {
  test::TempDir dir;
  const std::string map = write_box_map(dir, kBoxLo, kBoxHi, 3.0);  // x >= 3 unknown
  const Points p = (Points(3, 4) << 3.5, 2.9, 0.5, -2.0,  //
                    0.5, 0.5, 0.5, 1.0,                   //
                    3.5, 3.5, 3.5, 1.0).finished();
  const test::ParamList common = {{"map_file", std::string(map)}, {"bounds_min", vec(0, 0, 0)},
                                  {"bounds_max", vec(3.95, 3.95, 3.95)}, {"max_distance", 2.0}};
  auto with = [&](const std::string& policy) {
    test::ParamList params = common;
    params.push_back({"unknown_space", policy});
    params.push_back({"unknown_distance", 0.7});
    return query(*make_field("octomap_field", "octomap_field", params), p);
  };
  const FieldSamples fixed = with("fixed"), occupied = with("occupied"), free = with("free");
  for (const FieldSamples* s : {&fixed, &occupied, &free}) {
    EXPECT_EQ(s->status[0], PointStatus::kUnknown);
    EXPECT_EQ(s->status[1], PointStatus::kObserved);
    EXPECT_EQ(s->status[2], PointStatus::kObserved);
    EXPECT_EQ(s->status[3], PointStatus::kOutside);
  }
  EXPECT_EQ(fixed.distance[0], 0.7);
  EXPECT_EQ(fixed.distance[3], 0.7);
  // Unknown space is solid under occupied: 0.5 m deep behind the unknown front at x = 3 (signed,
  // zero on the front), and outside the box deeper still by the distance to the box.
  EXPECT_NEAR(occupied.distance[0], -0.5, kRes);
  EXPECT_NEAR(occupied.distance[3], -0.05 - 2.0, 1e-9);
  EXPECT_NEAR(occupied.distance[1], 0.1, kRes);  // the unknown front at x = 3 is an obstacle
  EXPECT_NEAR(free.distance[0], 2.0 - 0.05, 1e-6);  // nothing within max_distance
  EXPECT_NEAR(free.distance[3], 2.0 - 0.05, 1e-6);
  EXPECT_GT(free.distance[1], 1.0);
  // Known points far from the unknown region agree between the free and fixed policies.
  EXPECT_EQ(free.distance[2], fixed.distance[2]);

  // unknown_margin: unknown cells (and outside points) read that much less under free, observed
  // cells as before; blended corner by corner, so that the field stays continuous at x = 3.
  test::ParamList margin_params = common;
  margin_params.push_back({"unknown_space", std::string("free")});
  margin_params.push_back({"unknown_margin", 0.4});
  auto with_margin = make_field("octomap_field", "octomap_field", margin_params);
  const FieldSamples m = query(*with_margin, p);
  EXPECT_NEAR(m.distance[0], free.distance[0] - 0.4, 1e-6);
  EXPECT_NEAR(m.distance[3], free.distance[3] - 0.4, 1e-6);
  EXPECT_EQ(m.distance[1], free.distance[1]);
  EXPECT_EQ(m.distance[2], free.distance[2]);
  EXPECT_NE(with_margin->snapshot()->describe().find("less a 0.4 m margin"), std::string::npos);
  double previous = with_margin->snapshot()->distance(Vec3(2.7, 0.5, 3.5));
  for (double x = 2.71; x < 3.3; x += 0.01) {
    const double d = with_margin->snapshot()->distance(Vec3(x, 0.5, 3.5));
    EXPECT_LE(std::abs(d - previous), 0.01 * (1.0 + 0.4 / kRes) + 1e-9) << x;
    previous = d;
  }
  // unknown_max_distance: no unknown cell (nor outside point) reads more than the ceiling, after
  // the margin; observed cells as before.
  test::ParamList ceiling_params = margin_params;
  ceiling_params.push_back({"unknown_max_distance", 1.0});
  auto with_ceiling = make_field("octomap_field", "octomap_field", ceiling_params);
  const FieldSamples c = query(*with_ceiling, p);
  EXPECT_NEAR(c.distance[0], 1.0, 1e-6);
  EXPECT_NEAR(c.distance[3], 1.0, 1e-6);
  EXPECT_EQ(c.distance[1], m.distance[1]);
  EXPECT_EQ(c.distance[2], m.distance[2]);
  EXPECT_NE(with_ceiling->snapshot()->describe().find("at most 1 m"), std::string::npos);
  margin_params.back() = {"unknown_margin", 2.0};  // not below max_distance
  EXPECT_THAT([&] { make_field("octomap_field", "octomap_field", margin_params); },
              ::testing::ThrowsMessage<Error>(HasSubstr("'unknown_margin' must be < max_distance")));
}

/// A wall of points at x = wall_x, 0.03 m apart.
PointCloud wall(double wall_x) {
  PointCloud c;
  for (double y = -2.0; y <= 2.0; y += 0.03)
    for (double z = -0.5; z <= 2.5; z += 0.03) c.points.emplace_back(wall_x, y, z);
  return c;
}

TEST(OctomapField, IntegratesCloudsIncrementallyAndSaves) {
  test::TempDir dir;
  const test::ParamList params = {{"bounds_min", vec(-1, -3, -1)}, {"bounds_max", vec(5, 3, 3)}, {"max_distance", 3.0},
                                  {"unknown_space", std::string("fixed")}, {"unknown_distance", -1.0}};
  auto field = make_field("octomap_field", "octomap_field", params);
  ASSERT_NE(field->map_updater(), nullptr);
  const std::uint64_t before = field->snapshot()->revision();
  EXPECT_EQ(query(*field, Points(Vec3(1, 0, 1))).status[0], PointStatus::kUnknown);

  const IntegrationReport first = field->map_updater()->integrate(wall(3.0), Pose{});
  EXPECT_GT(first.points_used, 10000u);
  // The wall's rays rise to atan(2.5 / 3) = 40 degrees: (1, 0, 0.5) lies on them, (1, 0, 1) at
  // 45 degrees does not (every voxel within 1.2 m of the sensor at that height stays unknown).
  FieldSamples s = query(*field, (Points(3, 3) << 1, 4, 1, 0, 0, 0, 0.5, 0.5, 1).finished());
  EXPECT_EQ(s.status[0], PointStatus::kObserved);
  EXPECT_NEAR(s.distance[0], 2.0, kRes);
  EXPECT_EQ(s.status[1], PointStatus::kUnknown);  // behind the wall
  EXPECT_EQ(s.status[2], PointStatus::kUnknown);  // above the rays
  EXPECT_GT(field->snapshot()->revision(), before);

  // A second cloud: an obstacle nearer the sensor (its rays rise to 59 degrees), and rejected points.
  PointCloud second = wall(1.5);
  second.points.emplace_back(std::nan(""), 0.0, 0.0);
  field->map_updater()->integrate(second, Pose{});
  EXPECT_NEAR(query(*field, Points(Vec3(1, 0, 1))).distance[0], 0.5, kRes);

  // The incrementally updated EDT equals a fresh one over the saved map.
  field->save(dir.file("walls.bt"));
  field->save(dir.file("walls.ot"));
  const Points probe = random_points(3000, Vec3(-0.9, -2.9, -0.9), Vec3(4.9, 2.9, 2.9), 3);
  const FieldSamples incremental = query(*field, probe);
  for (const char* name : {"walls.bt", "walls.ot"}) {
    test::ParamList reload = params;
    reload.push_back({"map_file", dir.file(name)});
    const FieldSamples fresh = query(*make_field("octomap_field", "octomap_field", reload), probe);
    for (int i = 0; i < probe.cols(); ++i) {
      ASSERT_EQ(fresh.status[i], incremental.status[i]) << name << " " << probe.col(i).transpose();
      ASSERT_NEAR(fresh.distance[i], incremental.distance[i], 1e-5) << name << " " << probe.col(i).transpose();
    }
  }
  EXPECT_GT(field->memory_bytes(), 60u * 60 * 40 * 30);
}

TEST(OctomapField, PointsOnVoxelFacesHaveTheStatusOctoMapGivesThem) {
  // A point on a voxel face or corner belongs to the voxel OctoMap's coordToKey() picks (floor
  // of coordinate / resolution in double); the field must agree, whatever the compiler does
  // with float roundings. The sensor at the origin puts many observed/unknown borders on faces.
  test::TempDir dir;
  auto field = make_field("octomap_field", "octomap_field",
                          {{"bounds_min", vec(-1, -3, -1)}, {"bounds_max", vec(5, 3, 3)}, {"unknown_space", std::string("fixed")}});
  field->map_updater()->integrate(wall(3.0), Pose{});
  field->save(dir.file("wall.bt"));
  octomap::OcTree tree(kRes);
  ASSERT_TRUE(tree.readBinary(dir.file("wall.bt")));
  std::vector<Vec3> corners;
  for (int x = -9; x <= 49; ++x)
    for (int y = -29; y <= 29; ++y)
      for (int z = -9; z <= 29; z += 2) corners.emplace_back(x * kRes, y * kRes, z * kRes);
  Points p(3, static_cast<Eigen::Index>(corners.size()));
  for (std::size_t i = 0; i < corners.size(); ++i) p.col(static_cast<Eigen::Index>(i)) = corners[i];
  const FieldSamples s = query(*field, p, false);
  int observed = 0, unknown = 0;
  for (Eigen::Index i = 0; i < p.cols(); ++i) {
    const bool in_tree = tree.search(p(0, i), p(1, i), p(2, i)) != nullptr;
    ASSERT_EQ(s.status[i], in_tree ? PointStatus::kObserved : PointStatus::kUnknown) << p.col(i).transpose();
    ++(in_tree ? observed : unknown);
  }
  EXPECT_GT(observed, 5000);
  EXPECT_GT(unknown, 5000);
}

TEST(OctomapField, CountsRejectedPointsAndRejectsBadPoses) {
  auto field = make_field("octomap_field", "octomap_field",
                          {{"bounds_min", vec(-1, -1, -1)}, {"bounds_max", vec(1, 1, 1)}, {"max_range", 5.0}, {"min_range", 0.2}});
  PointCloud cloud;
  cloud.points = {Vec3(0.5, 0, 0), Vec3(10, 0, 0), Vec3(0, std::numeric_limits<double>::infinity(), 0), Vec3(0.1, 0, 0)};
  const IntegrationReport r = field->map_updater()->integrate(cloud, Pose{});
  EXPECT_EQ(r.points_used, 1u);
  EXPECT_EQ(r.points_rejected_too_far, 1u);
  EXPECT_EQ(r.points_rejected_too_close, 1u);
  EXPECT_EQ(r.points_rejected_non_finite, 1u);
  Pose bad;
  bad.orientation.coeffs() << 0, 0, 0, 2;
  EXPECT_THAT([&] { field->map_updater()->integrate(cloud, bad); },
              ::testing::ThrowsMessage<Error>(HasSubstr("not a unit quaternion")));
}

// OctoMap's 16-bit keys reach [-3276.8, 3276.8) m at 0.1 m; its ray casting skips a ray beyond
// that with only a warning on stderr, so such points must be counted, not called integrated.
TEST(OctomapField, PointsBeyondTheKeyRangeAreCountedOutsideTheBounds) {
  // Not publishing: an EDT over a map 3 km across is not what is tested here.
  const auto make = [](const test::ParamList& params) {
    auto field = make_field("octomap_field", "octomap_field", params);
    field->map_updater()->set_publishing(false);
    return field;
  };
  auto field = make({});
  PointCloud cloud;
  cloud.points = {Vec3(2, 0, 0), Vec3(1e5, 0, 0), Vec3(0, -3276.85, 0), Vec3(0, 0, 3276.75), Vec3(1e300, 0, 0)};
  IntegrationReport r = field->map_updater()->integrate(cloud, Pose{});
  EXPECT_EQ(r.points_used, 2u);
  EXPECT_EQ(r.points_rejected_outside_bounds, 3u);
  // A ray cut at max_range ends inside the range: its free space is kept, its end not marked.
  auto ranged = make({{"max_range", 30.0}});
  r = ranged->map_updater()->integrate(cloud, Pose{});
  EXPECT_EQ(r.points_used, 1u);
  EXPECT_EQ(r.points_rejected_too_far, 4u);
  EXPECT_EQ(r.points_rejected_outside_bounds, 0u);
  // From a sensor beyond the range no ray can be cast; at 1 m voxels the same place is inside.
  Pose far;
  far.position = Vec3(4000, 0, 0);
  r = field->map_updater()->integrate(cloud, far);
  EXPECT_EQ(r.points_used, 0u);
  EXPECT_EQ(r.points_rejected_outside_bounds, 5u);
  auto coarse = make({{"resolution", 1.0}});
  EXPECT_EQ(coarse->map_updater()->integrate(cloud, far).points_used, 3u);
}

// What flight_octomap.yaml's robot_radius_margin (3 cm) rests on: mapped from noisy LiDAR scans
// (3 cm, as a VLP-16), the field reads no farther than the exact distance to vertical poles and a
// wall off the voxel lattice by more than the margin, in the observed plane of the sensor, and
// nearer almost everywhere. The field reads the distance to the occupied voxels' boxes, which
// hold the surfaces except where a round surface only clips a voxel's corner: its few returns
// lose against the rays through the voxel's free part, the voxel stays free, and the nearest
// occupied box lies beyond the surface (measured with noise seeds 1-12: 2.7 cm at one voxel on a
// pole's diagonal for 9 of them, at most 0.8 cm for the others).
TEST(OctomapField, NoisyScansOfPolesAndAWallReadNoFartherThanTheTruthPlusTheFlightMargin) {
  std::vector<Primitive> solids;
  for (const auto& [x, y, r] :
       {std::tuple{2.03, 0.47, 0.45}, std::tuple{4.11, -1.26, 0.4}, std::tuple{3.57, 1.88, 0.5}}) {
    Primitive pole;
    pole.type = Primitive::Type::kCylinder;
    pole.centre = Vec3(x, y, 1.5);
    pole.radius = r;
    pole.height = 3.0;
    solids.push_back(pole);
  }
  Primitive wall_box;
  wall_box.type = Primitive::Type::kBox;
  wall_box.centre = Vec3(6.537, 0.0, 1.5);
  wall_box.size = Vec3(0.2, 8.0, 3.0);
  solids.push_back(wall_box);
  const World world(solids);
  auto field = make_field("octomap_field", "octomap_field",
                          {{"resolution", kRes}, {"max_distance", 2.0}, {"unknown_space", std::string("free")}});
  LidarOptions options;
  options.range_noise_stddev = 0.03;
  options.max_range = 10.0;
  Lidar lidar(options);
  for (const Vec3& at : {Vec3(0.0, 0.0, 1.5), Vec3(0.2, -2.5, 1.5), Vec3(3.0, -3.0, 1.5), Vec3(5.2, 0.3, 1.5),
                         Vec3(3.0, 3.5, 1.5), Vec3(0.5, 2.8, 1.5)}) {
    Pose pose;
    pose.position = at;
    field->map_updater()->integrate(lidar.capture(world, pose).cloud, pose);
  }
  double worst = -1.0;
  Vec3 worst_at = Vec3::Zero();
  int checked = 0, nearer = 0;
  for (double x = -0.5; x <= 6.3; x += 0.013)
    for (double y = -3.5; y <= 3.5; y += 0.013) {
      const Vec3 p(x, y, 1.5);
      const double exact = world.distance(p);
      if (exact < 0.1 || exact > 1.5) continue;
      FieldSamples s;
      field->snapshot()->evaluate(Points(p), s, false);
      if (s.status[0] != PointStatus::kObserved) continue;
      ++checked;
      if (s.distance[0] <= exact) ++nearer;
      if (s.distance[0] - exact > worst) {
        worst = s.distance[0] - exact;
        worst_at = p;
      }
    }
  EXPECT_GT(checked, 50000);
  constexpr double kFlightMargin = 0.03;  // flight_octomap.yaml's robot_radius_margin
  EXPECT_LE(worst, kFlightMargin)
      << "the field reads " << worst << " m farther than the truth at " << worst_at.transpose();
  EXPECT_GT(nearer, checked * 99 / 100) << nearer << " of " << checked;
}

TEST(OctomapField, FollowsAGrowingMapWhenNoBoundsAreGiven) {
  auto field = make_field("octomap_field", "octomap_field", {{"max_distance", 1.0}});
  EXPECT_EQ(field->snapshot(), nullptr);  // nothing mapped yet
  field->map_updater()->integrate(wall(2.0), Pose{});
  ASSERT_NE(field->snapshot(), nullptr);
  EXPECT_TRUE(field->snapshot()->bounds().contains(Vec3(2.0, 1.9, 2.4)));
  field->map_updater()->integrate(wall(6.0), Pose{});
  EXPECT_TRUE(field->snapshot()->bounds().contains(Vec3(6.0, 0, 0)));
  EXPECT_NEAR(field->snapshot()->distance(Vec3(5.5, 0, 1)), 0.5, kRes);
}

TEST(OctomapField, WithPublishingOffOnlyTheTreeIsUpdatedUntilItIsTurnedOn) {
  test::TempDir dir;
  auto field = make_field("octomap_field", "octomap_field", {{"max_distance", 1.0}});
  MapUpdater* updater = field->map_updater();
  updater->set_publishing(false);
  updater->integrate(wall(2.0), Pose{});
  EXPECT_EQ(field->snapshot(), nullptr);  // no EDT was built
  const std::size_t tree_only = field->memory_bytes();
  field->save(dir.file("wall.bt"));  // what `c3to map` does
  EXPECT_GT(std::filesystem::file_size(dir.file("wall.bt")), 100u);
  updater->set_publishing(true);
  ASSERT_NE(field->snapshot(), nullptr);
  EXPECT_GT(field->memory_bytes(), tree_only);
  EXPECT_NEAR(field->snapshot()->distance(Vec3(1.5, 0, 1)), 0.5, kRes);
  const FieldSamples reloaded =
      query(*make_field("octomap_field", "octomap_field", {{"max_distance", 1.0}, {"map_file", dir.file("wall.bt")}}),
            Points(Vec3(1.5, 0, 1)));
  EXPECT_NEAR(reloaded.distance[0], 0.5, kRes);
}

TEST(OctomapField, ServesABoundsBoxOverTheMemoryLimitCoarserAndRefusesOneNoLevelFits) {
  // 2000 x 2000 x 200 cells at 0.1 m do not fit 100 MiB; at 0.8 m they do (z: +-10 m are not on
  // the 0.8 m lattice, so 26 cells from -10.4 to 10.4 m).
  auto coarse = make_field("octomap_field", "octomap_field",
                           {{"bounds_min", vec(-100, -100, -10)}, {"bounds_max", vec(100, 100, 10)}, {"max_edt_memory_mb", 100.0}});
  EXPECT_THAT(coarse->snapshot()->describe(), HasSubstr("EDT 250 x 250 x 26 cells of 0.8 m, coarser than the map"));
  // With max_distance 0.5 m cells may not exceed 0.4 m: 500 x 500 x 50 of them need more.
  EXPECT_THAT(
      [] {
        make_field("octomap_field", "octomap_field",
                   {{"bounds_min", vec(-100, -100, -10)}, {"bounds_max", vec(100, 100, 10)}, {"max_distance", 0.5},
                    {"max_edt_memory_mb", 100.0}});
      },
      ::testing::ThrowsMessage<Error>(::testing::AllOf(HasSubstr("new map"), HasSubstr("2000 x 2000 x 200 cells"),
                                                       HasSubstr("more than max_edt_memory_mb = 100"),
                                                       HasSubstr("0.4 m cells"), HasSubstr("500 x 500 x 50 cells"))));
}

std::string expect_load_error(const std::string& path) {
  try {
    make_field("octomap_field", "octomap_field", {{"map_file", path}});
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
    return e.what();
  }
  ADD_FAILURE() << path << " was accepted";
  return "";
}

TEST(OctomapField, RejectsBadFilesWithTheirMessage) {
  test::TempDir dir;
  const std::string good = write_box_map(dir, kBoxLo, kBoxHi);
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  EXPECT_THAT(expect_load_error(dir.write("cut.bt", bytes.substr(0, bytes.size() / 2))), HasSubstr("truncated or corrupt"));
  EXPECT_THAT(expect_load_error(dir.write("long.bt", bytes + "xyz")), HasSubstr("bytes left after"));
  EXPECT_THAT(expect_load_error(dir.write("text.bt", "hello\n")), HasSubstr("not an OctoMap binary file"));
  // Node data that would make OctoMap's reader run past the end or below the tree's 16 levels.
  const std::string header = bytes.substr(0, bytes.find("data\n") + 5);
  std::string endless = header, deep = header;
  for (int i = 0; i < 8; ++i) endless += "\xff\xff";
  for (int i = 0; i < 17; ++i) deep += std::string("\x03\x00", 2);
  deep += std::string("\x00\x00", 2);
  EXPECT_THAT(expect_load_error(dir.write("endless.bt", endless)), HasSubstr("truncated or corrupt .bt file"));
  EXPECT_THAT(expect_load_error(dir.write("deep.bt", deep)), HasSubstr("a node below the tree's 16 levels"));
  {
    octomap::OcTree tree(0.1);
    tree.updateNode(octomap::point3d(0.5f, 0.5f, 0.5f), true);
    tree.updateNode(octomap::point3d(-2.5f, 1.5f, 0.5f), false);
    tree.write(dir.file("full.ot"));
    std::ifstream in(dir.file("full.ot"), std::ios::binary);
    const std::string ot((std::istreambuf_iterator<char>(in)), {});
    EXPECT_THAT(expect_load_error(dir.write("cut.ot", ot.substr(0, ot.size() - 7))), HasSubstr("truncated or corrupt .ot file"));
    EXPECT_THAT(expect_load_error(dir.write("long.ot", ot + "x")), HasSubstr("bytes left after"));
  }
  EXPECT_THAT(expect_load_error(dir.write("type.ot", "# Octomap OcTree file\nid FancyTree\nsize 1\nres 0.1\ndata\n\x01\x02")),
              HasSubstr("tree id 'FancyTree': expected 'OcTree' (not a tree type the OctoMap library knows"));
  octomap::ColorOcTree color(0.1);
  color.updateNode(octomap::point3d(0, 0, 0), true);
  color.write(dir.file("color.ot"));
  EXPECT_THAT(expect_load_error(dir.file("color.ot")), HasSubstr("tree id 'ColorOcTree': expected 'OcTree'"));
  // OctoMap's binary reader would read either of these as an OcTree without a word.
  color.writeBinary(dir.file("color.bt"));
  EXPECT_THAT(expect_load_error(dir.file("color.bt")),
              HasSubstr("tree id 'ColorOcTree': expected 'OcTree' (another OctoMap tree type"));
  std::string renamed = bytes;
  renamed.replace(renamed.find("id OcTree"), 9, "id FooTree");
  EXPECT_THAT(expect_load_error(dir.write("foo.bt", renamed)), HasSubstr("tree id 'FooTree': expected 'OcTree'"));
  std::string no_id = bytes;
  no_id.erase(no_id.find("id OcTree\n"), 10);
  EXPECT_THAT(expect_load_error(dir.write("noid.bt", no_id)), HasSubstr("the header has no 'id' line"));
  renamed.replace(renamed.find("id FooTree"), 10, "id 1");  // OctoMap's deprecated id of an OcTree
  EXPECT_NO_THROW(make_field("octomap_field", "octomap_field", {{"map_file", dir.write("old.bt", renamed)}}));
  EXPECT_THAT(expect_load_error(dir.file("missing.bt")), HasSubstr("cannot open"));
  EXPECT_THAT(expect_load_error(dir.write("map.vdb", "")), HasSubstr("unknown OctoMap extension '.vdb'"));
  auto field = make_field("octomap_field", "octomap_field", {{"map_file", good}});
  EXPECT_THAT([&] { field->save(dir.file("out.png")); }, ::testing::ThrowsMessage<Error>(HasSubstr("saves .bt or .ot")));
}

}  // namespace
}  // namespace c3to
