#pragma once
// The voxel ESDF map: TSDF integration, incremental ESDF and snapshot publishing behind one
// class, used by the plugin (voxel_esdf_field.cpp), the tests and the benchmark.

#include "config.hpp"
#include "esdf_updater.hpp"
#include "snapshot.hpp"
#include "tsdf_integrator.hpp"
#include "voxel_grid.hpp"

#include <c3to/distance_field.hpp>

#include <memory>
#include <string>

namespace c3to::voxel {

/// What one integrate() did, with the two stages timed separately.
struct FrameReport {
  IntegrationReport integration;  ///< the generic counters (time_ms: the whole call)
  std::size_t grazing_updates = 0;
  std::size_t blocks_created = 0;
  EsdfStats esdf;
  double tsdf_ms = 0.0;      ///< wall clock
  double esdf_ms = 0.0;
  double publish_ms = 0.0;
  double tsdf_cpu_ms = 0.0;  ///< CPU time of the calling thread (robust on a loaded machine)
  double esdf_cpu_ms = 0.0;
  double publish_cpu_ms = 0.0;
};

class VoxelEsdfMap {
 public:
  /// Validates `config` (c3to::Error naming `origin` and the field otherwise).
  explicit VoxelEsdfMap(const Config& config, const std::string& origin = "voxel_esdf_field");

  /// Integrates a world-frame cloud seen from `sensor`, updates the ESDF and publishes a new
  /// snapshot. Throws c3to::Error for a non-unit quaternion or a non-finite sensor position;
  /// skips and counts non-finite, too close, too far and out-of-bounds points.
  FrameReport integrate(const PointCloud& cloud, const Pose& sensor) { return integrate(cloud, PointCloud{}, sensor); }
  /// The same with the rays that returned nothing, given by their end points (see
  /// TsdfIntegrator::integrate); ignored and counted when config().free_rays is off.
  FrameReport integrate(const PointCloud& cloud, const PointCloud& free_ray_ends, const Pose& sensor);

  /// The newest snapshot (never null: an empty map publishes an all-unknown snapshot).
  std::shared_ptr<const EsdfSnapshot> snapshot() const { return snapshot_; }

  /// Writes the TSDF (the ESDF is recomputed on load) to `path`; see map_file.hpp for the format.
  void save(const std::string& path) const;
  /// Replaces the map with the one in `path`; its voxel size, block size and truncation win
  /// over the configured ones. Throws c3to::Error for a missing, truncated or foreign file.
  void load(const std::string& path);

  /// The snapshot copies of the blocks republished since map revision `since` (the revision of
  /// the snapshot that was current then; 0: every block, a full export), for a mirror of this
  /// map (FieldSource::export_changes; map_changes.cpp for the payload). Throws c3to::Error when
  /// `since` is newer than the current revision, or for a mirror (it holds no TSDF to export).
  FieldChanges export_changes(std::uint64_t since) const;
  /// Makes this map a mirror of the exporter's: takes the blocks in `data` (from export_changes
  /// of a map with the same voxel size, block size and ESDF cap; a full export first clears the
  /// map) into its snapshot as they are, with no ESDF of its own to update, and publishes.
  /// Returns the exporter's revision now held. Checks everything before it changes anything
  /// (c3to::Error otherwise). A mirror serves snapshots only: integrate(), save() and
  /// export_changes() throw until load() makes it a map of its own again.
  std::uint64_t apply_changes(const std::uint8_t* data, std::size_t size);

  std::size_t memory_bytes() const;
  const Config& config() const { return config_; }
  VoxelGrid& grid() { return grid_; }
  EsdfUpdater& esdf() { return *esdf_; }
  /// Publishes a snapshot of the current state (integrate() does this itself).
  void publish();
  /// Whether the map mirrors another's changes (apply_changes) rather than integrating scans.
  bool is_mirror() const { return mirror_; }

 private:
  /// Under unknown_space: free, unobserved voxels read their ESDF distance, which exists only in
  /// allocated blocks: allocates the missing blocks around every block of `blocks` holding a
  /// surface, as many rings as it takes for the ESDF to reach unknown_max_distance +
  /// unknown_margin (at most esdf_max_distance) into unseen space, at least one (within the
  /// memory cap and the bounds). Appends the new blocks to `created`.
  void allocate_around_surfaces(const std::vector<Block*>& blocks, std::vector<Block*>& created);
  /// Makes `grid` the map, with a fresh integrator and ESDF updater and nothing published yet.
  void replace_grid(VoxelGrid grid);
  /// Grows extent_ by the block with `key`.
  void extend(const Index3& key);
  /// The snapshot of published_ at revision `revision`.
  void make_snapshot(std::uint64_t revision);
  /// Throws c3to::Error naming `what` for a mirror (it has no TSDF or ESDF of its own).
  void refuse_on_mirror(const char* what) const;

  Config config_;
  VoxelGrid grid_;
  std::unique_ptr<TsdfIntegrator> tsdf_;  // hold references to config_ and grid_
  std::unique_ptr<EsdfUpdater> esdf_;
  SnapshotBlocks published_;
  std::shared_ptr<const EsdfSnapshot> snapshot_;
  std::uint64_t revision_ = 0;
  std::uint64_t held_revision_ = 0;  ///< the exporter's revision the applied changes brought it to
  bool mirror_ = false;              ///< apply_changes() made it a copy of another map's snapshots
  Aabb extent_;                      ///< the union of the published blocks (the box of an unbounded map)
};

}  // namespace c3to::voxel
