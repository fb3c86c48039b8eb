#pragma once
// The block-hashed sparse voxel grid shared by the TSDF integrator, the ESDF updater and the
// snapshot builder. Voxel (i, j, k) covers [i, i+1) x [j, j+1) x [k, k+1) times voxel_size, its
// centre is (i + 0.5) * voxel_size; blocks of B^3 voxels (B a power of two) live in a hash map
// and keep pointers to their 26 neighbours, so that stencils cross block borders without a
// hash lookup.

#include "config.hpp"

#include <c3to/types.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

namespace c3to::voxel {

using Index3 = Eigen::Vector3i;

/// Voxel coordinates are kept within +-kMaxVoxelCoord so that a site fits in three int16.
constexpr int kMaxVoxelCoord = kMaxVoxelCoordForConfig;
constexpr float kUnreached = std::numeric_limits<float>::infinity();
/// `EsdfVoxel::own[0]` of a voxel that is not a surface site.
constexpr std::int8_t kNotSite = -128;
/// Site offsets are quantised to voxel_size / kOffsetScale per axis, within +-1 voxel.
constexpr float kOffsetScale = 127.0f;

struct TsdfVoxel {
  float distance = 0.0f;  ///< truncated signed distance, metres (meaningful when weight > 0)
  float weight = 0.0f;    ///< 0: never observed
};

/// ESDF state of one voxel: the unsigned distance to its closest known surface point and that
/// point, stored as the voxel coordinates of the site it came from plus a quantised offset.
struct EsdfVoxel {
  float distance = kUnreached;  ///< unsigned, metres; kUnreached when no site within the max
  std::int16_t site[3] = {0, 0, 0};
  std::int8_t offset[3] = {0, 0, 0};  ///< site's surface point - site voxel centre, quantised
  std::int8_t own[3] = {kNotSite, 0, 0};  ///< this voxel's own surface point when it is a site
  bool is_site() const { return own[0] != kNotSite; }
};
static_assert(sizeof(EsdfVoxel) == 16, "EsdfVoxel is meant to stay 16 bytes");

struct SnapshotBlock;

struct Block {
  Index3 key;
  std::vector<TsdfVoxel> tsdf;
  std::vector<EsdfVoxel> esdf;
  std::array<Block*, 27> neighbours{};  ///< index (dx+1)*9 + (dy+1)*3 + (dz+1); [13] is this
  int scratch = -1;                     ///< frame accumulator slot of the TSDF integrator
  std::uint32_t stamp = 0;              ///< frame in which the block was last visited by a pass
  bool dirty = true;                    ///< changed since the last published snapshot
  /// The map revision whose snapshot took the copy `published` (what a mirror of the map
  /// receives: VoxelEsdfMap::export_changes).
  std::uint64_t published_revision = 0;
  std::shared_ptr<const SnapshotBlock> published;
};

inline std::uint64_t pack_key(const Index3& k) {
  constexpr std::int64_t bias = 1 << 20;
  return (static_cast<std::uint64_t>(k.x() + bias) << 42) | (static_cast<std::uint64_t>(k.y() + bias) << 21) |
         static_cast<std::uint64_t>(k.z() + bias);
}

struct KeyHash {
  std::size_t operator()(std::uint64_t x) const {
    x ^= x >> 31;
    x *= 0x7fb5d329728ea185ULL;
    x ^= x >> 27;
    x *= 0x81dadef4bc2dd44dULL;
    x ^= x >> 33;
    return static_cast<std::size_t>(x);
  }
};

class VoxelGrid {
 public:
  /// `block_size` must be 4, 8 or 16 and `voxel_size` > 0 (checked by the caller's config).
  VoxelGrid(double voxel_size, int block_size);

  double voxel_size() const { return voxel_size_; }
  int block_size() const { return side_; }
  int voxels_per_block() const { return count_; }
  std::size_t num_blocks() const { return blocks_.size(); }

  Block* find(const Index3& block_key) const {
    const auto it = blocks_.find(pack_key(block_key));
    return it == blocks_.end() ? nullptr : it->second.get();
  }
  /// The block, created (and linked to its neighbours) when missing; `created` says which.
  Block* get_or_create(const Index3& block_key, bool* created = nullptr);
  void clear() { blocks_.clear(); }
  template <class F>
  void for_each_block(F&& f) const {
    for (const auto& kv : blocks_) f(kv.second.get());
  }

  Index3 voxel_of(const Vec3& p) const {
    return Index3(static_cast<int>(std::floor(p.x() * inv_voxel_)), static_cast<int>(std::floor(p.y() * inv_voxel_)),
                  static_cast<int>(std::floor(p.z() * inv_voxel_)));
  }
  Vec3 centre(const Index3& v) const { return (v.cast<double>().array() + 0.5).matrix() * voxel_size_; }
  Index3 block_of(const Index3& v) const { return Index3(v.x() >> shift_, v.y() >> shift_, v.z() >> shift_); }
  int local_index(const Index3& v) const {
    return (v.x() & mask_) | ((v.y() & mask_) << shift_) | ((v.z() & mask_) << (2 * shift_));
  }
  Index3 local_coords(int i) const { return Index3(i & mask_, (i >> shift_) & mask_, i >> (2 * shift_)); }
  Index3 voxel_coords(const Block& b, int i) const { return b.key * side_ + local_coords(i); }

  /// The voxel at offset (dx, dy, dz) in {-1, 0, 1}^3 from voxel `i` of `b`: its block (null
  /// when not allocated) and local index.
  Block* neighbour(Block* b, int i, int dx, int dy, int dz, int* j) const {
    int x = (i & mask_) + dx, y = ((i >> shift_) & mask_) + dy, z = (i >> (2 * shift_)) + dz;
    const int bx = x < 0 ? -1 : (x >= side_ ? 1 : 0);
    const int by = y < 0 ? -1 : (y >= side_ ? 1 : 0);
    const int bz = z < 0 ? -1 : (z >= side_ ? 1 : 0);
    Block* n = b->neighbours[(bx + 1) * 9 + (by + 1) * 3 + (bz + 1)];
    x -= bx * side_;
    y -= by * side_;
    z -= bz * side_;
    *j = x | (y << shift_) | (z << (2 * shift_));
    return n;
  }

 private:
  double voxel_size_;
  double inv_voxel_;
  int side_;
  int shift_;
  int mask_;
  int count_;
  std::unordered_map<std::uint64_t, std::unique_ptr<Block>, KeyHash> blocks_;
};

}  // namespace c3to::voxel
