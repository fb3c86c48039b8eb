#include "snapshot.hpp"

#include <algorithm>
#include <cmath>

namespace c3to::voxel {

std::shared_ptr<const SnapshotBlock> make_snapshot_block(const Block& block, double esdf_max_distance) {
  auto s = std::make_shared<SnapshotBlock>();
  const std::size_t n = block.tsdf.size();
  s->distance.resize(n);
  s->observed.resize(n);
  const float cap = static_cast<float>(esdf_max_distance);
  for (std::size_t i = 0; i < n; ++i) {
    const TsdfVoxel& t = block.tsdf[i];
    const float magnitude = std::min(block.esdf[i].distance, cap);
    s->observed[i] = t.weight > 0.0f ? 1 : 0;
    s->distance[i] = (t.weight > 0.0f && t.distance <= 0.0f) ? -magnitude : magnitude;
  }
  return s;
}

EsdfSnapshot::EsdfSnapshot(SnapshotBlocks blocks, double voxel_size, int block_size, Aabb bounds,
                           UnknownReading unknown, std::uint64_t revision, std::string description)
    : blocks_(std::move(blocks)),
      voxel_size_(voxel_size),
      inv_voxel_(1.0 / voxel_size),
      bounds_(bounds),
      unknown_(unknown),
      revision_(revision),
      description_(std::move(description)) {
  shift_ = 0;
  while ((1 << shift_) < block_size) ++shift_;
  mask_ = block_size - 1;
}

bool EsdfSnapshot::voxel_value(const Index3& v, float* distance) const {
  const Index3 key(v.x() >> shift_, v.y() >> shift_, v.z() >> shift_);
  const auto it = blocks_.find(pack_key(key));
  if (it == blocks_.end()) return false;
  const int i = (v.x() & mask_) | ((v.y() & mask_) << shift_) | ((v.z() & mask_) << (2 * shift_));
  if (!it->second->observed[i]) return false;
  *distance = it->second->distance[i];
  return true;
}

void EsdfSnapshot::evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const {
  // One-entry block cache: consecutive queries usually fall in the same block.
  std::uint64_t cached_key = ~0ULL;
  const SnapshotBlock* cached = nullptr;
  auto corner = [&](const Index3& v, double* value) -> bool {
    const Index3 key(v.x() >> shift_, v.y() >> shift_, v.z() >> shift_);
    const std::uint64_t k = pack_key(key);
    if (k != cached_key) {
      const auto it = blocks_.find(k);
      cached = it == blocks_.end() ? nullptr : it->second.get();
      cached_key = k;
    }
    if (cached) {
      const int i = (v.x() & mask_) | ((v.y() & mask_) << shift_) | ((v.z() & mask_) << (2 * shift_));
      if (cached->observed[i]) {
        *value = cached->distance[i];
        return true;
      }
      if (unknown_.from_esdf) {
        *value = std::min(cached->distance[i] - unknown_.margin, unknown_.ceiling);
        return false;
      }
    }
    *value = unknown_.value;
    return false;
  };

  for (Eigen::Index q = 0; q < points.cols(); ++q) {
    const Vec3 p = points.col(q);
    if (!p.allFinite() || !bounds_.contains(p)) {
      out.distance[q] = unknown_.value;
      out.status[q] = PointStatus::kOutside;
      if (with_gradients) out.gradient.col(q).setZero();
      continue;
    }
    const Vec3 g = p * inv_voxel_ - Vec3::Constant(0.5);
    const Vec3 base = g.array().floor();
    const Vec3 t = g - base;
    const Index3 v0 = base.cast<int>();
    double c[2][2][2];
    bool all_known = true;
    for (int dx = 0; dx < 2; ++dx)
      for (int dy = 0; dy < 2; ++dy)
        for (int dz = 0; dz < 2; ++dz) all_known &= corner(v0 + Index3(dx, dy, dz), &c[dx][dy][dz]);
    // Interpolate along z, then y, then x, keeping the partial derivatives.
    double cz[2][2], dcz[2][2];
    for (int dx = 0; dx < 2; ++dx)
      for (int dy = 0; dy < 2; ++dy) {
        cz[dx][dy] = c[dx][dy][0] + t.z() * (c[dx][dy][1] - c[dx][dy][0]);
        dcz[dx][dy] = c[dx][dy][1] - c[dx][dy][0];
      }
    double cy[2], dcy_dy[2], dcy_dz[2];
    for (int dx = 0; dx < 2; ++dx) {
      cy[dx] = cz[dx][0] + t.y() * (cz[dx][1] - cz[dx][0]);
      dcy_dy[dx] = cz[dx][1] - cz[dx][0];
      dcy_dz[dx] = dcz[dx][0] + t.y() * (dcz[dx][1] - dcz[dx][0]);
    }
    out.distance[q] = cy[0] + t.x() * (cy[1] - cy[0]);
    out.status[q] = all_known ? PointStatus::kObserved : PointStatus::kUnknown;
    if (with_gradients) {
      out.gradient(0, q) = (cy[1] - cy[0]) * inv_voxel_;
      out.gradient(1, q) = (dcy_dy[0] + t.x() * (dcy_dy[1] - dcy_dy[0])) * inv_voxel_;
      out.gradient(2, q) = (dcy_dz[0] + t.x() * (dcy_dz[1] - dcy_dz[0])) * inv_voxel_;
    }
  }
}

}  // namespace c3to::voxel
