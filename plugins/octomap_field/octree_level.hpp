#pragma once
// The octree seen at a coarser level: cells of 2^level x 2^level x 2^level finest voxels (the
// octree's own inner-node lattice, so a cell is exactly the region of one node at depth
// tree_depth - level), each classified conservatively from the leaves inside it. octomap_field
// builds its EDT over these cells when the EDT at the map's resolution does not fit its memory
// limit (level 0 is the map's own voxels, and classifies each voxel as the octree does).

#include <octomap/OcTree.h>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace c3to::octomap_field {

/// What a cell holds.
enum class CellState : std::uint8_t {
  kUnknown = 0,   ///< not occupied, and not every voxel of it observed
  kFree = 1,      ///< every voxel of it observed free
  kOccupied = 2,  ///< at least one occupied voxel lies in it (occupied wins)
};

/// The deepest level `classify_cells` accepts: a cell's observed volume is counted in finest
/// voxels in 32 bits (8^10 = 2^30).
constexpr int kMaxCellLevel = 10;

/// Lattice index (at the finest level) of OcTree key k on one axis: k - coordToKey(0.0), so that
/// voxel v spans [v, v + 1) * resolution; cell c at `level` holds voxels [c, c + 1) * 2^level.
inline int key_offset(const octomap::OcTree& tree) { return int(tree.coordToKey(0.0)); }

/// The states of the cells `first` .. `first + size - 1` at `level` (lattice indices at that
/// level, x fastest, then y, then z) from the tree's leaves. Every voxel of those cells must lie
/// in the tree's key range (the caller checks). Cost: the leaves overlapping the box plus one
/// visit per cell.
std::vector<CellState> classify_cells(const octomap::OcTree& tree, int level, const Eigen::Vector3i& first,
                                      const Eigen::Vector3i& size);

}  // namespace c3to::octomap_field
