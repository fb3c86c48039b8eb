#pragma once
// The voxels a scan's free rays (rays that returned nothing, MapUpdater::integrate_with_free_rays)
// clear in an OctoMap: those each ray passes from the sensor to its end (cut at max_range; the end
// voxel not included, as OctoMap's own rays), up to the first voxel the scan's returns mark
// occupied or the map holds occupied, where the ray stops: a no-return clears unobserved and free
// space only, never a return's obstacle nor what lies behind it.

#include <c3to/distance_field.hpp>
#include <c3to/types.hpp>

#include <octomap/OcTree.h>

#include <vector>

namespace c3to::octomap_field {

struct FreeRayCells {
  /// Voxels to update as free, none of them in the scan's own free or occupied cells, and none
  /// already at the lower clamp (an update would not change them: most of the open space around
  /// a vehicle after a few scans).
  std::vector<octomap::OcTreeKey> cells;
  std::size_t rays_used = 0;     ///< rays cast (with `discretize`, rays ending in one voxel count each)
  std::size_t rays_ignored = 0;  ///< non-finite, at the sensor, or ending beyond the octree's key range
};

/// `scan_free` and `scan_occupied` are the cells the scan's returns update (computeUpdate); with
/// `discretize` rays ending in the same voxel are cast once. `origin` must lie in the octree's
/// key range; max_range < 0: unlimited.
FreeRayCells free_ray_cells(const octomap::OcTree& tree, const PointCloud& ends, const Vec3& origin, double max_range,
                            bool discretize, const octomap::KeySet& scan_free, const octomap::KeySet& scan_occupied);

}  // namespace c3to::octomap_field
