// voxel_esdf_field: a block-hashed TSDF with an incremental Euclidean ESDF (Voxfield-style),
// queried by trilinear interpolation with the exact gradient of the interpolant.
//
//   field: {plugin: voxel_esdf_field, params: {voxel_size: 0.1, unknown_space: occupied}}
//
// Snapshots are copy-on-write per block: after each integrate() the blocks that changed are
// copied into new immutable arrays, the others are shared with the previous snapshot.

#include "map_file_inspector.hpp"
#include "voxel_esdf_map.hpp"

#include <c3to/error.hpp>
#include <c3to/plugin.hpp>

#include <mutex>

namespace {

using c3to::voxel::Config;

Config config_from(const c3to::Params& p) {
  Config c;
  c.voxel_size = p.real("voxel_size");
  c.block_size = static_cast<int>(p.integer("block_size"));
  c.truncation_voxels = p.real("truncation_voxels");
  c.non_projective = p.text("integration") == "non_projective";
  c.max_incidence_deg = p.real("max_incidence_deg");
  c.min_range = p.real("min_range");
  c.max_range = p.real("max_range");
  c.free_ray_radius_voxels = p.real("free_ray_radius_voxels");
  c.free_rays = p.flag("free_rays");
  c.max_weight = p.real("max_weight");
  c.weight_dropoff = p.flag("weight_dropoff");
  c.esdf_max_distance = p.real("esdf_max_distance");
  c.site_update_voxels = p.real("site_update_voxels");
  c.unknown_space = c3to::voxel::parse_unknown_space(p.text("unknown_space"), p.origin());
  c.unknown_distance = p.real("unknown_distance");
  c.unknown_margin = p.real("unknown_margin");
  // 0: no ceiling; a negative value reaches Config::validate and its error.
  if (p.real("unknown_max_distance") != 0.0) c.unknown_max_distance = p.real("unknown_max_distance");
  const c3to::Vec3 lo = p.vec3("bounds_min"), hi = p.vec3("bounds_max");
  if (lo != hi) {
    if ((lo.array() > hi.array()).any()) throw c3to::Error(p.origin() + ": 'bounds_min' must be <= 'bounds_max' on every axis");
    c.bounds = c3to::Aabb{lo, hi};
  }
  c.max_memory_mb = static_cast<std::size_t>(p.integer("max_memory_mb"));
  return c;
}

class VoxelEsdfFieldSource final : public c3to::FieldSource, public c3to::MapUpdater {
 public:
  static void declare(c3to::ParamSchema& s) {
    s.real("voxel_size", 0.1, "voxel edge length in metres").range(0.005, 10.0);
    s.integer("block_size", 8, "voxels per hash-block side: 4, 8 or 16").range(4, 16);
    s.real("truncation_voxels", 2.0, "TSDF truncation distance in voxels").range(0.5, 100.0);
    s.text("integration", "non_projective",
           "TSDF update: projective (distance along the ray) or non_projective (times |cos| to the surface normal of the scan's points, else of the map; Voxfield)")
        .one_of({"projective", "non_projective"});
    s.real("max_incidence_deg", 80.0, "non_projective: updates from rays more grazing than this to the surface normal are rejected")
        .range(1.0, 90.0);
    s.real("min_range", 0.1, "points closer to the sensor are skipped and counted (metres)").min(0.0);
    s.real("max_range", 10.0, "points farther from the sensor are skipped and counted (metres)").range(0.01, 1e4);
    s.real("free_ray_radius_voxels", 0.3,
           "free-space updates only from rays passing this close (voxels) to the voxel centre; corner-clipping rays would carve solids at silhouettes")
        .range(0.01, 1.0);
    s.flag("free_rays", true,
           "rays that returned nothing (a scan's free rays) carve free space up to min(their length, max_range), no "
           "surface, leave every voxel a return holds as (near) a surface as it is and stop inside one; false: ignored (a LiDAR that reports dark or "
           "specular surfaces as no return)");
    s.real("max_weight", 1000.0, "cap of the accumulated TSDF weight per voxel").min(1e-3);
    s.flag("weight_dropoff", true, "weight drops linearly to 0 from one voxel to the truncation distance behind the surface");
    s.real("esdf_max_distance", 2.0, "the ESDF is propagated this far from surfaces; farther observed space reads this value (metres)")
        .range(0.01, 1e3);
    s.real("site_update_voxels", 0.1, "a surface point moving less than this (voxels) between scans is not re-propagated")
        .range(0.0, 1.0);
    s.text("unknown_space", "occupied",
           "value of unobserved space (status unknown): occupied (-voxel_size), free (its distance to the observed surfaces, up to esdf_max_distance, minus unknown_margin) or fixed (unknown_distance)")
        .one_of({"occupied", "free", "fixed"});
    s.real("unknown_distance", 0.2, "distance of unobserved space under unknown_space: fixed (metres)");
    s.real("unknown_margin", 0.0,
           "under unknown_space: free, metres subtracted from unobserved space's distance: observed obstacles are taken to reach this far into unseen space (a pole's top above the LiDAR's rings)")
        .min(0.0);
    s.real("unknown_max_distance", 0.0,
           "under unknown_space: free, no unobserved point reads more than this (metres), so that unseen space never reads clearer than seen space this close to an obstacle; 0: no ceiling")
        .min(0.0);
    s.vec3("bounds_min", c3to::Vec3::Zero(), "lower corner of the mapped region; equal to bounds_max: unbounded");
    s.vec3("bounds_max", c3to::Vec3::Zero(), "upper corner of the mapped region");
    s.integer("max_memory_mb", 2048, "memory cap of the map; points needing new blocks beyond it are skipped and counted")
        .range(1, 1 << 20);
    s.path("map_file", "", "a map written by save() to start from (its voxel size, block size and truncation win)");
  }

  explicit VoxelEsdfFieldSource(const c3to::Params& p) : map_(config_from(p), p.origin()) {
    if (!p.text("map_file").empty()) map_.load(p.text("map_file"));
    current_ = map_.snapshot();
  }

  c3to::FieldPtr snapshot() const override {
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    return current_;
  }
  c3to::MapUpdater* map_updater() override { return this; }

  c3to::IntegrationReport integrate(const c3to::PointCloud& cloud, const c3to::Pose& sensor) override {
    std::lock_guard<std::mutex> lock(map_mutex_);
    const c3to::voxel::FrameReport r = map_.integrate(cloud, sensor);
    std::lock_guard<std::mutex> publish(snapshot_mutex_);
    current_ = map_.snapshot();
    return r.integration;
  }

  c3to::IntegrationReport integrate_with_free_rays(const c3to::PointCloud& cloud, const c3to::PointCloud& free_ray_ends,
                                                   const c3to::Pose& sensor) override {
    std::lock_guard<std::mutex> lock(map_mutex_);
    const c3to::voxel::FrameReport r = map_.integrate(cloud, free_ray_ends, sensor);
    std::lock_guard<std::mutex> publish(snapshot_mutex_);
    current_ = map_.snapshot();
    return r.integration;
  }

  void save(const std::string& path) const override {
    std::lock_guard<std::mutex> lock(map_mutex_);
    map_.save(path);
  }
  std::size_t memory_bytes() const override {
    std::lock_guard<std::mutex> lock(map_mutex_);
    return map_.memory_bytes();
  }

 private:
  mutable std::mutex map_mutex_;       // integrate, save, memory: one at a time
  mutable std::mutex snapshot_mutex_;  // only guards the pointer swap
  c3to::voxel::VoxelEsdfMap map_;
  c3to::FieldPtr current_;
};

}  // namespace

C3TO_PLUGIN("voxel_esdf_field",
            c3to::make_class<c3to::FieldSource, VoxelEsdfFieldSource>(
                "voxel_esdf_field",
                "TSDF + incremental Euclidean ESDF on a block-hashed voxel grid (Voxfield-style), trilinear queries"),
            c3to::voxel::map_file_inspector_class())
