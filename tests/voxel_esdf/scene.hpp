#pragma once
// Small scenes for the voxel ESDF tests: analytic worlds seen by a coarse simulated camera.

#include "voxel_esdf_map.hpp"

#include <c3to/sensor_sim.hpp>
#include <c3to/world.hpp>

#include <cmath>

namespace c3to::voxel::test {

inline Primitive plane(const Vec3& point, const Vec3& normal) {
  Primitive p;
  p.type = Primitive::Type::kPlane;
  p.centre = point;
  p.normal = normal.normalized();
  return p;
}

inline Primitive sphere(const Vec3& centre, double radius) {
  Primitive p;
  p.type = Primitive::Type::kSphere;
  p.centre = centre;
  p.radius = radius;
  return p;
}

inline Primitive box(const Vec3& centre, const Vec3& size) {
  Primitive p;
  p.type = Primitive::Type::kBox;
  p.centre = centre;
  p.size = size;
  return p;
}

/// Walls at x, y = +-half, a floor at z = 0 and a ceiling at z = height, so that every ray
/// returns (a miss carves no free space).
inline std::vector<Primitive> room(double half = 4.0, double height = 3.0) {
  return {plane(Vec3(half, 0, 0), -Vec3::UnitX()), plane(Vec3(-half, 0, 0), Vec3::UnitX()),
          plane(Vec3(0, half, 0), -Vec3::UnitY()), plane(Vec3(0, -half, 0), Vec3::UnitY()),
          plane(Vec3(0, 0, 0), Vec3::UnitZ()),     plane(Vec3(0, 0, height), -Vec3::UnitZ())};
}

inline World room_with(std::vector<Primitive> extra, double half = 4.0, double height = 3.0) {
  std::vector<Primitive> all = room(half, height);
  all.insert(all.end(), extra.begin(), extra.end());
  return World(all);
}

/// A camera at `position` looking at `target` (sensor x axis), z roughly up.
inline Pose look_at(const Vec3& position, const Vec3& target) {
  const Vec3 x = (target - position).normalized();
  Vec3 up = std::abs(x.z()) > 0.99 ? Vec3::UnitY() : Vec3::UnitZ();
  const Vec3 y = up.cross(x).normalized();
  const Vec3 z = x.cross(y);
  Eigen::Matrix3d r;
  r << x, y, z;
  Pose pose;
  pose.position = position;
  pose.orientation = Eigen::Quaterniond(r).normalized();
  return pose;
}

inline DepthCamera small_camera(int width = 96, int height = 72, double noise = 0.0) {
  DepthCameraOptions o;
  o.width = width;
  o.height = height;
  o.horizontal_fov_deg = 90;
  o.max_range = 10;
  o.range_noise_stddev = noise;
  return DepthCamera(o);
}

inline FrameReport scan(VoxelEsdfMap& map, DepthCamera& camera, const World& world, const Pose& pose) {
  const SensorScan s = camera.capture(world, pose);
  return map.integrate(s.cloud, s.sensor);
}

inline Config coarse_config(double voxel = 0.1) {
  Config c;
  c.voxel_size = voxel;
  c.esdf_max_distance = 1.0;
  return c;
}

}  // namespace c3to::voxel::test

namespace c3to::voxel::test {

/// The TSDF voxel of `v`, or null when its block is not allocated.
inline const TsdfVoxel* tsdf_at(VoxelEsdfMap& map, const Index3& v) {
  const Block* b = map.grid().find(map.grid().block_of(v));
  return b ? &b->tsdf[map.grid().local_index(v)] : nullptr;
}

inline const EsdfVoxel* esdf_at(VoxelEsdfMap& map, const Index3& v) {
  const Block* b = map.grid().find(map.grid().block_of(v));
  return b ? &b->esdf[map.grid().local_index(v)] : nullptr;
}

}  // namespace c3to::voxel::test
