#pragma once
// Surface normals of one scan's own points, for the non-projective TSDF update of voxels the
// map has no normal for yet (first observations, often at grazing angles, where the projective
// distance is d / cos). The points are binned into voxels; a voxel's normal is the least-variance
// direction of the points in its 3 x 3 x 3 voxel neighbourhood. O(points), no search tree.

#include "voxel_grid.hpp"

#include <c3to/types.hpp>

#include <unordered_map>

namespace c3to::voxel {

class FrameNormals {
 public:
  explicit FrameNormals(double voxel_size) : grid_(voxel_size, 8) {}
  /// Bins the points (the caller passes only the finite, in-range ones).
  void build(const std::vector<Vec3>& points, const std::vector<char>& use);
  /// Unit normal at a hit point (any sign); false where the neighbourhood is too sparse or not
  /// planar enough to trust.
  bool normal_at(const Vec3& p, Eigen::Vector3f* n);

 private:
  struct Moments {
    int count = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  };
  struct Cached {
    bool valid = false;
    Eigen::Vector3f normal = Eigen::Vector3f::Zero();
  };
  VoxelGrid grid_;  // only for the voxel arithmetic
  std::unordered_map<std::uint64_t, Moments, KeyHash> bins_;
  std::unordered_map<std::uint64_t, Cached, KeyHash> cache_;
};

}  // namespace c3to::voxel
