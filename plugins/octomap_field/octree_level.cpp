#include "octree_level.hpp"

#include <algorithm>
#include <cassert>

namespace c3to::octomap_field {

std::vector<CellState> classify_cells(const octomap::OcTree& tree, int level, const Eigen::Vector3i& first,
                                      const Eigen::Vector3i& size) {
  assert(level >= 0 && level <= kMaxCellLevel);
  const int cell = 1 << level;  // finest voxels per cell and axis
  const std::size_t cells = std::size_t(size.x()) * std::size_t(size.y()) * std::size_t(size.z());
  std::vector<CellState> state(cells, CellState::kUnknown);
  if (cells == 0) return state;
  const int offset = key_offset(tree);
  octomap::OcTreeKey lo, hi;  // the finest keys of the box
  for (int a = 0; a < 3; ++a) {
    lo[a] = static_cast<octomap::key_type>(first[a] * cell + offset);
    hi[a] = static_cast<octomap::key_type>((first[a] + size[a]) * cell - 1 + offset);
  }
  auto index = [&](int x, int y, int z) {
    return std::size_t(x) + std::size_t(size.x()) * (std::size_t(y) + std::size_t(size.y()) * std::size_t(z));
  };
  // Free volume (in finest voxels) observed in each cell by leaves smaller than a cell; a leaf
  // at least a cell large covers whole cells and is the only leaf there. Not needed at level 0,
  // where every leaf covers whole cells.
  std::vector<std::uint32_t> free_volume(level > 0 ? cells : 0, 0);
  const unsigned depth = tree.getTreeDepth();
  for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it) {
    const int span = 1 << (depth - it.getDepth());
    const octomap::OcTreeKey key = it.getIndexKey();
    int from[3], to[3];  // the cells (relative to `first`) the leaf overlaps, [from, to)
    for (int a = 0; a < 3; ++a) {
      const int k0 = std::max(int(key[a]), int(lo[a])), k1 = std::min(int(key[a]) + span - 1, int(hi[a]));
      from[a] = (k0 - int(lo[a])) >> level;
      to[a] = ((k1 - int(lo[a])) >> level) + 1;
    }
    const bool occupied = tree.isNodeOccupied(*it);
    const bool whole = span >= cell;
    for (int z = from[2]; z < to[2]; ++z)
      for (int y = from[1]; y < to[1]; ++y)
        for (int x = from[0]; x < to[0]; ++x) {
          const std::size_t i = index(x, y, z);
          if (occupied) state[i] = CellState::kOccupied;
          else if (whole) state[i] = CellState::kFree;
          else free_volume[i] += std::uint32_t(span) * std::uint32_t(span) * std::uint32_t(span);
        }
  }
  if (level > 0) {
    const std::uint32_t full = std::uint32_t(cell) * std::uint32_t(cell) * std::uint32_t(cell);
    for (std::size_t i = 0; i < cells; ++i)
      if (state[i] == CellState::kUnknown && free_volume[i] == full) state[i] = CellState::kFree;
  }
  return state;
}

}  // namespace c3to::octomap_field
