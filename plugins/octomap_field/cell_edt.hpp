#pragma once
// DynamicEDT3D over a grid of cells that octomap_field sets: the octree's voxels, or the cells of
// a coarser level (octree_level.hpp), and the bytes such a grid takes.

#include "edt_grid.hpp"

#include <dynamicEDT3D/dynamicEDT3D.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>

namespace c3to::octomap_field {

/// Bytes DynamicEDT3D allocates for a grid: one cell record (distance, closest obstacle,
/// squared distance, queue state) and one occupancy flag per cell, plus its row pointers.
inline std::size_t edt_library_bytes(const Eigen::Vector3i& n) {
  constexpr std::size_t kCellRecord = sizeof(float) + 4 * sizeof(int) + sizeof(char) + sizeof(bool);
  const std::size_t cells = std::size_t(n.x()) * n.y() * n.z();
  const std::size_t rows = std::size_t(n.x()) * n.y();
  return cells * (((kCellRecord + 3) / 4) * 4 + sizeof(bool)) + rows * 2 * sizeof(void*) + n.x() * 2 * sizeof(void*);
}

/// DynamicEDT3D over a grid whose obstacle cells the plugin sets: the octree's voxels, or the
/// cells of a coarser level (octree_level.hpp). Distances are in cells, between cell centres.
class CellEdt : private DynamicEDT3D {
 public:
  /// `obstacle(i)` says whether cell i (x fastest) is an obstacle; distances saturate near
  /// `max_distance_cells` (DynamicEDTOctomap's rounding of its maximum distance).
  template <class IsObstacle>
  CellEdt(double max_distance_cells, const EdtGridLayout& layout, IsObstacle obstacle)
      : DynamicEDT3D(int(max_distance_cells + 1) * int(max_distance_cells + 1)) {
    const Eigen::Vector3i& n = layout.size;
    initializeEmpty(n.x(), n.y(), n.z(), false);
    for (int z = 0; z < n.z(); ++z)
      for (int y = 0; y < n.y(); ++y)
        for (int x = 0; x < n.x(); ++x) {
          if (!obstacle(layout.index(x, y, z))) continue;
          // As DynamicEDTOctomap initialises: an obstacle whose 26 neighbours are all obstacles
          // is its own nearest obstacle and needs no queueing (most of an unknown-as-occupied
          // margin). A cell on the grid's faces is always queued.
          bool surrounded = x > 0 && y > 0 && z > 0 && x < n.x() - 1 && y < n.y() - 1 && z < n.z() - 1;
          for (int dz = -1; surrounded && dz <= 1; ++dz)
            for (int dy = -1; surrounded && dy <= 1; ++dy)
              for (int dx = -1; surrounded && dx <= 1; ++dx)
                if (!obstacle(layout.index(x + dx, y + dy, z + dz))) surrounded = false;
          if (surrounded) {
            dataCell& c = data[x][y][z];
            c.obstX = x;
            c.obstY = y;
            c.obstZ = z;
            c.sqdist = 0;
            c.dist = 0.0f;
            c.queueing = fwProcessed;
            c.needsRaise = false;
          } else {
            setObstacle(x, y, z);
          }
        }
  }

  /// Makes the cell an obstacle or free (it must be the other now).
  void set(int x, int y, int z, bool obstacle) {
    if (obstacle) setObstacle(x, y, z);
    else removeObstacle(x, y, z);
  }
  void update() { DynamicEDT3D::update(true); }
  /// Distance in cells from cell (x, y, z)'s centre to the nearest obstacle cell's centre.
  float distance(int x, int y, int z) const { return data[x][y][z].dist; }
  /// The obstacle cell nearest to cell (x, y, z)'s centre, as an offset from it; none when no
  /// obstacle lies within the maximum distance.
  NearestObstacle nearest(int x, int y, int z) const {
    const dataCell& c = data[x][y][z];
    if (c.obstX == invalidObstData) return NearestObstacle{};
    return NearestObstacle{std::int16_t(c.obstX - x), std::int16_t(c.obstY - y), std::int16_t(c.obstZ - z)};
  }
};

}  // namespace c3to::octomap_field
