#include "frame_normals.hpp"

#include <Eigen/Eigenvalues>

namespace c3to::voxel {

void FrameNormals::build(const std::vector<Vec3>& points, const std::vector<char>& use) {
  bins_.clear();
  cache_.clear();
  bins_.reserve(points.size() / 4 + 16);
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!use[k]) continue;
    const Index3 v = grid_.voxel_of(points[k]);
    // Moments about the voxel centre keep the covariance free of cancellation.
    const Eigen::Vector3d local = points[k] - grid_.centre(v);
    Moments& m = bins_[pack_key(v)];
    ++m.count;
    m.sum += local;
    m.outer += local * local.transpose();
  }
}

bool FrameNormals::normal_at(const Vec3& p, Eigen::Vector3f* n) {
  const Index3 v = grid_.voxel_of(p);
  const std::uint64_t key = pack_key(v);
  auto cached = cache_.find(key);
  if (cached == cache_.end()) {
    Moments total;
    const double s = grid_.voxel_size();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = bins_.find(pack_key(v + Index3(dx, dy, dz)));
          if (it == bins_.end()) continue;
          // Shift the neighbour's moments to this voxel's centre.
          const Eigen::Vector3d d(dx * s, dy * s, dz * s);
          const Moments& m = it->second;
          total.count += m.count;
          total.sum += m.sum + m.count * d;
          total.outer += m.outer + m.sum * d.transpose() + d * m.sum.transpose() + m.count * d * d.transpose();
        }
    Cached c;
    if (total.count >= 6) {
      const Eigen::Vector3d mean = total.sum / total.count;
      const Eigen::Matrix3d cov = total.outer / total.count - mean * mean.transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
      eig.computeDirect(cov);
      const Eigen::Vector3d l = eig.eigenvalues();  // ascending
      // Planar: the thinnest direction clearly thinner than the others.
      if (l[1] > 0.0 && l[0] <= 0.2 * l[1]) {
        c.valid = true;
        c.normal = eig.eigenvectors().col(0).cast<float>().normalized();
      }
    }
    cached = cache_.emplace(key, c).first;
  }
  if (!cached->second.valid) return false;
  *n = cached->second.normal;
  return true;
}

}  // namespace c3to::voxel
