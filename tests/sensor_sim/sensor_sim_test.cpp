// The simulated sensors against analytic ray-primitive hits.

#include <c3to/error.hpp>
#include <c3to/sensor_sim.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using c3to::Primitive;
using c3to::Vec3;

c3to::World one_plane(const Vec3& point, const Vec3& normal) {
  Primitive plane;
  plane.type = Primitive::Type::kPlane;
  plane.centre = point;
  plane.normal = normal;
  return c3to::World({plane});
}

c3to::World mixed_world() {
  c3to::World w;
  Primitive sphere;
  sphere.type = Primitive::Type::kSphere;
  sphere.centre = Vec3(3, 0, 1);
  sphere.radius = 1.0;
  w.add(sphere);
  Primitive box;
  box.type = Primitive::Type::kBox;
  box.centre = Vec3(-2, 2, 1);
  box.size = Vec3(1, 2, 3);
  w.add(box);
  Primitive cyl;
  cyl.type = Primitive::Type::kCylinder;
  cyl.centre = Vec3(0, -3, 1);
  cyl.radius = 0.5;
  cyl.height = 2.0;
  w.add(cyl);
  Primitive ground;
  ground.type = Primitive::Type::kPlane;
  ground.centre = Vec3(0, 0, -0.5);
  ground.normal = Vec3::UnitZ();
  w.add(ground);
  return w;
}

TEST(CastRay, MatchesAnalyticHitsOnEachPrimitive) {
  const c3to::World w = mixed_world();
  double r = 0;
  // Towards the sphere centre: hit at |o - c| - radius.
  ASSERT_TRUE(c3to::cast_ray(w, Vec3(0, 0, 1), Vec3::UnitX(), 100, &r));
  EXPECT_NEAR(r, 2.0, 1e-12);
  // Straight down onto the plane.
  ASSERT_TRUE(c3to::cast_ray(w, Vec3(0, 0, 1), -Vec3::UnitZ(), 100, &r));
  EXPECT_NEAR(r, 1.5, 1e-12);
  // Onto the box face x = -1.5.
  ASSERT_TRUE(c3to::cast_ray(w, Vec3(0, 2, 1), -Vec3::UnitX(), 100, &r));
  EXPECT_NEAR(r, 1.5, 1e-12);
  // Onto the cylinder side, and onto its top cap from above.
  ASSERT_TRUE(c3to::cast_ray(w, Vec3(0, 0, 1), -Vec3::UnitY(), 100, &r));
  EXPECT_NEAR(r, 2.5, 1e-12);
  ASSERT_TRUE(c3to::cast_ray(w, Vec3(0, -3, 5), -Vec3::UnitZ(), 100, &r));
  EXPECT_NEAR(r, 3.0, 1e-12);
  // Upwards: nothing; beyond max range: a miss.
  EXPECT_FALSE(c3to::cast_ray(w, Vec3(0, 0, 1), Vec3::UnitZ(), 100, &r));
  EXPECT_FALSE(c3to::cast_ray(w, Vec3(0, 0, 1), Vec3::UnitX(), 1.9, &r));
}

TEST(CastRay, RandomHitsLieOnTheSurfaceWithFreeSpaceBefore) {
  const c3to::World w = mixed_world();
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  int hits = 0;
  for (int i = 0; i < 500; ++i) {
    const Vec3 o(0.2 * g(rng), 0.2 * g(rng), 1.0 + 0.2 * g(rng));
    const Vec3 d = Vec3(g(rng), g(rng), g(rng)).normalized();
    double r = 0;
    if (!c3to::cast_ray(w, o, d, 50, &r)) continue;
    ++hits;
    EXPECT_NEAR(w.distance(o + r * d), 0.0, 1e-9);
    // Sphere tracing with the exact distance never finds an earlier hit.
    // (It stops only on a surface: where it stops is the first hit.)
    double t = 0;
    for (int k = 0; k < 1000000 && t < r; ++k) {
      const double step = w.distance(o + t * d);
      if (step < 1e-10) break;
      t += step;
    }
    EXPECT_NEAR(t, r, 1e-6);
  }
  EXPECT_GT(hits, 250);
}

TEST(DepthCamera, CentrePixelsSeeAWallAtTheRightRangeAndPose) {
  const c3to::World w = one_plane(Vec3(0, 5, 0), -Vec3::UnitY());
  c3to::DepthCameraOptions o;
  o.width = 8;
  o.height = 6;
  o.horizontal_fov_deg = 90;
  c3to::DepthCamera camera(o);
  c3to::Pose pose;
  pose.position = Vec3(0, 1, 0);
  pose.orientation = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ());  // look along +y
  const c3to::SensorScan scan = camera.capture(w, pose);
  ASSERT_EQ(scan.rays, 48u);
  ASSERT_EQ(scan.misses, 0u);
  for (const Vec3& p : scan.cloud.points) EXPECT_NEAR(p.y(), 5.0, 1e-9);
  // Pixel u = 0 looks left (sensor +y, world -x here), at 3.5 / 4 of the 45 degree half-width.
  EXPECT_NEAR(scan.cloud.points[0].x(), -4.0 * 7.0 / 8.0, 1e-9);
  EXPECT_EQ(scan.sensor.position, pose.position);
}

TEST(DepthCamera, NoiseIsSeededAndOfTheRequestedSpread) {
  const c3to::World w = one_plane(Vec3(4, 0, 0), -Vec3::UnitX());
  c3to::DepthCameraOptions o;
  o.width = 64;
  o.height = 48;
  o.range_noise_stddev = 0.01;
  o.seed = 7;
  c3to::DepthCamera a(o), b(o);
  const auto sa = a.capture(w, c3to::Pose{});
  const auto sb = b.capture(w, c3to::Pose{});
  ASSERT_EQ(sa.cloud.size(), sb.cloud.size());
  double sum_sq = 0;
  for (std::size_t i = 0; i < sa.cloud.size(); ++i) {
    EXPECT_EQ(sa.cloud.points[i], sb.cloud.points[i]);
    const Vec3 p = sa.cloud.points[i];
    const double true_range = 4.0 / (p.x() / p.norm());
    sum_sq += std::pow(p.norm() - true_range, 2);
  }
  EXPECT_NEAR(std::sqrt(sum_sq / sa.cloud.size()), 0.01, 0.001);
}

TEST(Lidar, RingsAndRangeLimits) {
  const c3to::World w = one_plane(Vec3(0, 0, -1), Vec3::UnitZ());
  c3to::LidarOptions o;
  o.channels = 3;
  o.horizontal_samples = 36;
  o.vertical_fov_min_deg = -45;
  o.vertical_fov_max_deg = 45;
  o.max_range = 10;
  c3to::Lidar lidar(o);
  const auto scan = lidar.capture(w, c3to::Pose{});
  EXPECT_EQ(scan.rays, 108u);
  // Only the -45 degree ring reaches the ground, at range sqrt(2).
  ASSERT_EQ(scan.cloud.size(), 36u);
  for (const Vec3& p : scan.cloud.points) {
    EXPECT_NEAR(p.z(), -1.0, 1e-9);
    EXPECT_NEAR(p.norm(), std::sqrt(2.0), 1e-9);
  }
}

TEST(SensorSim, BadOptionsAndPosesAreClearErrors) {
  c3to::DepthCameraOptions o;
  o.horizontal_fov_deg = 180;
  EXPECT_THROW(c3to::DepthCamera{o}, c3to::Error);
  c3to::LidarOptions l;
  l.max_range = -1;
  EXPECT_THROW(c3to::Lidar{l}, c3to::Error);
  c3to::DepthCamera camera(c3to::DepthCameraOptions{});
  c3to::Pose bad;
  bad.orientation = Eigen::Quaterniond(2, 0, 0, 0);
  try {
    camera.capture(c3to::World{}, bad);
    FAIL() << "expected an error";
  } catch (const c3to::Error& e) {
    EXPECT_NE(std::string(e.what()).find("unit quaternion"), std::string::npos);
  }
}

}  // namespace
