#include "voxel_grid.hpp"

namespace c3to::voxel {

VoxelGrid::VoxelGrid(double voxel_size, int block_size)
    : voxel_size_(voxel_size), inv_voxel_(1.0 / voxel_size), side_(block_size) {
  shift_ = 0;
  while ((1 << shift_) < side_) ++shift_;
  mask_ = side_ - 1;
  count_ = side_ * side_ * side_;
}

Block* VoxelGrid::get_or_create(const Index3& block_key, bool* created) {
  auto& slot = blocks_[pack_key(block_key)];
  if (created) *created = !slot;
  if (slot) return slot.get();
  slot = std::make_unique<Block>();
  Block* b = slot.get();
  b->key = block_key;
  b->tsdf.resize(count_);
  b->esdf.resize(count_);
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        const int here = (dx + 1) * 9 + (dy + 1) * 3 + (dz + 1);
        if (here == 13) {
          b->neighbours[13] = b;
          continue;
        }
        Block* n = find(block_key + Index3(dx, dy, dz));
        b->neighbours[here] = n;
        if (n) n->neighbours[26 - here] = b;
      }
    }
  }
  return b;
}

}  // namespace c3to::voxel
