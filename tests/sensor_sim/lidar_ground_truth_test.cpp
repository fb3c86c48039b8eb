// The simulated LiDAR and depth camera cast into ground truths: VLP-16 defaults, ring layout,
// mount pose, agreement of the World, analytic, mesh and box ground truths, and bad options.

#include "mesh_shapes.hpp"

#include <c3to/error.hpp>
#include <c3to/ground_truth.hpp>
#include <c3to/sensor_sim.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace c3to {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A room 8 x 6 x 3 m (floor at z = 0) with a pillar: as primitives and as one closed mesh per
/// solid (boxes), so the same shape is cast by the closed-form and the Embree paths.
struct Room {
  std::vector<Aabb> solids{Aabb{Vec3(-4.2, -3.2, -0.2), Vec3(4.2, 3.2, 0.0)},   // floor
                           Aabb{Vec3(-4.2, -3.2, 3.0), Vec3(4.2, 3.2, 3.2)},    // ceiling
                           Aabb{Vec3(-4.2, -3.2, 0.0), Vec3(-4.0, 3.2, 3.0)},   // walls
                           Aabb{Vec3(4.0, -3.2, 0.0), Vec3(4.2, 3.2, 3.0)},
                           Aabb{Vec3(-4.0, -3.2, 0.0), Vec3(4.0, -3.0, 3.0)},
                           Aabb{Vec3(-4.0, 3.0, 0.0), Vec3(4.0, 3.2, 3.0)},
                           Aabb{Vec3(1.0, 0.5, 0.0), Vec3(1.6, 1.1, 3.0)}};  // pillar
  World world() const {
    World w;
    for (const Aabb& b : solids) w.add(test::box_primitive(b));
    return w;
  }
  io::TriangleMesh mesh() const {
    io::TriangleMesh m;
    for (const Aabb& b : solids) test::append(m, test::box_mesh(b));
    return m;
  }
};

Pose at(const Vec3& p, double yaw = 0.0) {
  Pose pose;
  pose.position = p;
  pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  return pose;
}

TEST(Lidar, DefaultsAreAVlp16) {
  const LidarOptions o;
  Lidar lidar(o);
  EXPECT_EQ(lidar.ray_directions().size(), 16u * 1800u);
  EXPECT_DOUBLE_EQ(lidar.period(), 0.1);
  EXPECT_EQ(o.min_range, 0.2);
  EXPECT_EQ(o.max_range, 100.0);
  std::set<long> elevations;
  for (const Vec3& d : lidar.ray_directions()) {
    EXPECT_NEAR(d.norm(), 1.0, 1e-12);
    elevations.insert(std::lround(std::asin(d.z()) * 180.0 / kPi * 1000.0));
  }
  // 16 rings from -15 to +15 degrees, 2 degrees apart.
  ASSERT_EQ(elevations.size(), 16u);
  EXPECT_EQ(*elevations.begin(), -15000);
  EXPECT_EQ(*elevations.rbegin(), 15000);
  // Azimuth steps of 0.2 degrees.
  const Vec3 a = lidar.ray_directions()[0], b = lidar.ray_directions()[1];
  EXPECT_NEAR(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()), 0.2 * kPi / 180.0, 1e-12);
}

TEST(Lidar, OtherRingCountsAreConfigurable) {
  LidarOptions o;
  o.channels = 64;
  o.horizontal_samples = 1024;
  o.vertical_fov_min_deg = -22.5;
  o.vertical_fov_max_deg = 22.5;
  Lidar lidar(o);
  EXPECT_EQ(lidar.ray_directions().size(), 64u * 1024u);
  EXPECT_NEAR(std::asin(lidar.ray_directions().back().z()) * 180 / kPi, 22.5, 1e-9);
}

TEST(Lidar, MeshAndAnalyticGroundTruthsGiveTheScanOfTheWorld) {
  const Room room;
  const World world = room.world();
  const AnalyticGroundTruth analytic(world);
  const MeshGroundTruth mesh(room.mesh(), "room mesh");
  const BoxesGroundTruth boxes(room.solids, "room boxes");
  LidarOptions o;
  o.horizontal_samples = 900;
  const Pose pose = at(Vec3(-1.0, -0.5, 1.2), 0.3);
  Lidar l1(o), l2(o), l3(o), l4(o);
  const SensorScan s_world = l1.capture(world, pose);
  const SensorScan s_analytic = l2.capture(analytic, pose);
  const SensorScan s_mesh = l3.capture(mesh, pose);
  const SensorScan s_boxes = l4.capture(boxes, pose);
  // A closed room: every ray hits.
  ASSERT_EQ(s_world.cloud.size(), s_world.rays);
  ASSERT_EQ(s_analytic.cloud.size(), s_world.cloud.size());
  ASSERT_EQ(s_mesh.cloud.size(), s_world.cloud.size());
  ASSERT_EQ(s_boxes.cloud.size(), s_world.cloud.size());
  double worst_mesh = 0, worst_boxes = 0;
  for (std::size_t i = 0; i < s_world.cloud.size(); ++i) {
    EXPECT_EQ(s_analytic.cloud.points[i], s_world.cloud.points[i]);
    worst_mesh = std::max(worst_mesh, (s_mesh.cloud.points[i] - s_world.cloud.points[i]).norm());
    worst_boxes = std::max(worst_boxes, (s_boxes.cloud.points[i] - s_world.cloud.points[i]).norm());
  }
  EXPECT_LT(worst_mesh, 1e-9);
  EXPECT_LT(worst_boxes, 1e-9);
  // Every hit lies on a surface of the room.
  for (const Vec3& p : s_mesh.cloud.points) ASSERT_LT(std::abs(world.distance(p)), 1e-9);
}

TEST(Lidar, MountPoseComposesWithTheBodyPose) {
  // Upside down, 10 cm ahead of and 5 cm below the body centre, as on the paper's vehicle.
  LidarOptions o;
  o.channels = 1;
  o.vertical_fov_min_deg = o.vertical_fov_max_deg = 10.0;  // one ring, 10 degrees up in the sensor frame
  o.horizontal_samples = 360;
  o.mount.position = Vec3(0.1, 0.0, -0.05);
  o.mount.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(kPi, Vec3::UnitX()));
  Lidar lidar(o);
  const Pose body = at(Vec3(1, 2, 1.5), kPi / 2);
  const Pose sensor = lidar.sensor_pose(body);
  EXPECT_TRUE(sensor.position.isApprox(Vec3(1, 2.1, 1.45)));
  // Upside down, the ring that looks 10 degrees up in the sensor frame looks 10 degrees down.
  Primitive floor;
  floor.type = Primitive::Type::kPlane;
  floor.centre = Vec3::Zero();
  floor.normal = Vec3::UnitZ();
  const AnalyticGroundTruth truth(World({floor}));
  const SensorScan scan = lidar.capture_from_body(truth, body);
  ASSERT_EQ(scan.cloud.size(), 360u);
  const double expected = 1.45 / std::tan(10.0 * kPi / 180.0);
  for (const Vec3& p : scan.cloud.points) {
    EXPECT_NEAR(p.z(), 0.0, 1e-9);
    EXPECT_NEAR((p - sensor.position).head<2>().norm(), expected, 1e-6);
  }
  EXPECT_TRUE(scan.sensor.position.isApprox(sensor.position));
}

TEST(Lidar, NoiseIsSeededAndMatchesItsStandardDeviation) {
  const Room room;
  const MeshGroundTruth mesh(room.mesh(), "room mesh");
  LidarOptions o;
  o.range_noise_stddev = 0.03;
  Lidar a(o), b(o);
  const Pose pose = at(Vec3(0, 0, 1.5));
  const SensorScan sa = a.capture(mesh, pose), sb = b.capture(mesh, pose);
  ASSERT_EQ(sa.cloud.size(), sb.cloud.size());
  for (std::size_t i = 0; i < sa.cloud.size(); i += 97) EXPECT_EQ(sa.cloud.points[i], sb.cloud.points[i]);
  o.range_noise_stddev = 0;
  Lidar exact(o);
  const SensorScan se = exact.capture(mesh, pose);
  double sum_sq = 0;
  for (std::size_t i = 0; i < se.cloud.size(); ++i) {
    sum_sq += std::pow((sa.cloud.points[i] - pose.position).norm() - (se.cloud.points[i] - pose.position).norm(), 2);
  }
  EXPECT_NEAR(std::sqrt(sum_sq / se.cloud.size()), 0.03, 0.001);
}

TEST(DepthCamera, CastsIntoAMeshLikeIntoTheWorld) {
  const Room room;
  const MeshGroundTruth mesh(room.mesh(), "room mesh");
  DepthCameraOptions o;
  o.width = 64;
  o.height = 48;
  DepthCamera c1(o), c2(o);
  const Pose pose = at(Vec3(-2, 0, 1.5), 0.4);
  const SensorScan sw = c1.capture(room.world(), pose), sm = c2.capture(mesh, pose);
  ASSERT_EQ(sw.cloud.size(), sm.cloud.size());
  ASSERT_GT(sw.cloud.size(), 1000u);
  for (std::size_t i = 0; i < sw.cloud.size(); ++i) EXPECT_LT((sw.cloud.points[i] - sm.cloud.points[i]).norm(), 1e-9);
  EXPECT_NEAR(c1.period(), 1.0 / 30.0, 1e-15);
}

TEST(Lidar, RangeLimitsApplyToGroundTruthScans) {
  const Room room;
  const MeshGroundTruth mesh(room.mesh(), "room mesh");
  LidarOptions o;
  o.horizontal_samples = 360;
  o.max_range = 2.0;
  Lidar lidar(o);
  const SensorScan s = lidar.capture(mesh, at(Vec3(0, 0, 1.5)));
  EXPECT_EQ(s.cloud.size() + s.misses, s.rays);
  EXPECT_GT(s.misses, 0u);
  for (const Vec3& p : s.cloud.points) EXPECT_LE((p - Vec3(0, 0, 1.5)).norm(), 2.0 + 1e-12);
}

TEST(Lidar, BadOptionsAndPosesAreClearErrors) {
  const auto message = [](auto make) {
    try {
      make();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  LidarOptions o;
  o.rate_hz = 0;
  EXPECT_NE(message([&] { Lidar{o}; }).find("rate_hz"), std::string::npos);
  o = LidarOptions{};
  o.mount.orientation = Eigen::Quaterniond(0.5, 0, 0, 0);
  EXPECT_NE(message([&] { Lidar{o}; }).find("mount"), std::string::npos);
  DepthCameraOptions c;
  c.rate_hz = -1;
  EXPECT_NE(message([&] { DepthCamera{c}; }).find("rate_hz"), std::string::npos);
  Lidar lidar{LidarOptions{}};
  Pose body;
  body.position.x() = std::nan("");
  EXPECT_NE(message([&] { lidar.sensor_pose(body); }).find("body pose"), std::string::npos);
  const Room room;
  const MeshGroundTruth mesh(room.mesh(), "room mesh");
  Pose bad;
  bad.orientation = Eigen::Quaterniond(2, 0, 0, 0);
  EXPECT_NE(message([&] { lidar.capture(mesh, bad); }).find("unit quaternion"), std::string::npos);
}

}  // namespace
}  // namespace c3to
