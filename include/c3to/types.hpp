#pragma once
// Core value types shared by every interface. All lengths are metres, all times seconds.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace c3to {

using Vec3 = Eigen::Vector3d;
/// Points stored as columns: a 3 x N matrix, the layout every batched query takes.
using Points = Eigen::Matrix3Xd;

/// Axis-aligned box. An empty box has min > max on some axis (the default).
struct Aabb {
  Vec3 min = Vec3::Constant(1.0);
  Vec3 max = Vec3::Constant(-1.0);

  static Aabb from_centre(const Vec3& centre, const Vec3& size) {
    return Aabb{centre - 0.5 * size, centre + 0.5 * size};
  }
  bool empty() const { return (min.array() > max.array()).any(); }
  bool contains(const Vec3& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  Vec3 size() const { return empty() ? Vec3::Zero() : Vec3(max - min); }
  Vec3 centre() const { return 0.5 * (min + max); }
  void extend(const Vec3& p) {
    if (empty()) {
      min = max = p;
    } else {
      min = min.cwiseMin(p);
      max = max.cwiseMax(p);
    }
  }
};

/// A rigid pose: the sensor or body frame expressed in the world frame.
/// `orientation` must be a unit quaternion; interfaces that take a pose reject others.
struct Pose {
  Vec3 position = Vec3::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();

  Vec3 transform(const Vec3& p_body) const { return position + orientation * p_body; }
};

/// A point cloud in the world frame (already transformed by the sensor pose), with an optional
/// per-point intensity (empty, or one value per point).
struct PointCloud {
  std::vector<Vec3> points;
  std::vector<float> intensities;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
};

/// A global path: waypoints in the world frame, in the order the vehicle flies them.
struct GlobalPath {
  std::vector<Vec3> waypoints;
};

}  // namespace c3to
