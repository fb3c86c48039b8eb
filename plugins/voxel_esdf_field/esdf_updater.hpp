#pragma once
// Incremental Euclidean ESDF in the style of FIESTA and Voxfield, on surface *sites* instead of
// occupied voxel centres:
//  - a site is an observed voxel with a 6-neighbour of the opposite TSDF sign (a zero crossing);
//    its surface point is the voxel centre moved along the TSDF gradient onto the crossing
//    (sub-voxel correction, Voxfield's "finer" ESDF). Distances are then |x - point|, so the
//    sign convention cannot flip: a voxel centre 2 cm in front of a plane reads +2 cm, one 2 cm
//    behind reads -2 cm (the sign comes from the voxel's own TSDF);
//  - every voxel keeps its closest site (coordinates) and that site's surface point;
//  - a scan changes some sites. Removed or moved sites start a delete wave (clearing every voxel
//    whose site is gone, collecting the boundary of the cleared region) and new sites plus that
//    boundary start an insert wave (Dijkstra-like, bucketed by distance, over 26 neighbours),
//    bounded by esdf_max_distance. Only the region whose closest site changed is touched.

#include "config.hpp"
#include "voxel_grid.hpp"

#include <vector>

namespace c3to::voxel {

struct EsdfStats {
  std::size_t sites_added = 0;
  std::size_t sites_removed = 0;
  std::size_t sites_moved = 0;
  std::size_t voxels_cleared = 0;
  std::size_t voxels_updated = 0;
};

class EsdfUpdater {
 public:
  EsdfUpdater(const Config& config, VoxelGrid& grid);

  /// Re-evaluates the sites in and around `touched` blocks, seeds the new `created` blocks from
  /// their neighbours, and propagates.
  EsdfStats update(const std::vector<Block*>& touched, const std::vector<Block*>& created);
  /// Re-evaluates every site and recomputes the whole ESDF (after loading a map).
  EsdfStats rebuild();
  /// Mirrors another map's site: voxel i of b gets the quantised surface offset `own` (own[0]
  /// kNotSite: no site). Takes effect at update_mirrored().
  void set_own(Block* b, int i, const std::int8_t own[3]);
  /// After the sites of changed blocks were mirrored (set_own): seeds the new `created` blocks
  /// from their neighbours and propagates, as update() does after evaluating the sites itself.
  EsdfStats update_mirrored(const std::vector<Block*>& created);

  /// Low-level access for tests: makes voxel i of b a site with surface point `point` (within
  /// one voxel of its centre), or no site; the change takes effect at propagate().
  void set_site(Block* b, int i, const Vec3& point);
  void clear_site(Block* b, int i);
  EsdfStats propagate();

  /// The surface point a voxel's ESDF state refers to (valid when its distance is finite).
  Vec3 site_point(const EsdfVoxel& e) const;
  /// The surface point voxel i of b would have as a site from the current TSDF; false if none.
  bool evaluate_site(Block* b, int i, Eigen::Vector3f* offset) const;

 private:
  struct Item {
    Block* block;
    int index;
    float distance;
  };
  void push(Block* b, int i, float d);
  void assign_own(Block* b, int i, const std::int8_t q[3], bool was_site);
  bool reference_valid(const EsdfVoxel& e);
  /// Seeds the new `created` blocks from every reached voxel of their older neighbours.
  void seed_created(const std::vector<Block*>& created);
  void clear_wave();
  void insert_wave();

  const Config& config_;
  VoxelGrid& grid_;
  float bucket_width_;
  std::vector<std::vector<Item>> buckets_;
  std::size_t lowest_bucket_ = 0;
  std::vector<std::pair<Block*, int>> clear_seeds_;
  std::vector<std::pair<Block*, int>> insert_seeds_;
  std::uint32_t pass_ = 0;
  EsdfStats stats_;
  Block* site_cache_ = nullptr;
};

}  // namespace c3to::voxel
