// voxel_esdf_field: a block-hashed TSDF with an incremental Euclidean ESDF (Voxfield-style),
// queried by trilinear interpolation with the exact gradient of the interpolant.
//
//   field: {plugin: voxel_esdf_field, params: {voxel_size: 0.1, unknown_space: occupied}}
//
// Snapshots are copy-on-write per block: after each integrate() the blocks that changed are
// copied into new immutable arrays, the others are shared with the previous snapshot. Those
// copies are also what another process's mirror of the map receives and serves as they are
// (export_changes / apply_changes, map_changes.cpp).

#include "map_file_inspector.hpp"
#include "voxel_esdf_map.hpp"

#include <c3to/distance_field.hpp>
#include <c3to/error.hpp>
#include <c3to/plugin.hpp>

#include <mutex>

namespace {

class VoxelEsdfFieldSource final : public c3to::FieldSource, public c3to::MapUpdater {
 public:
  static void declare(c3to::ParamSchema& s) { c3to::voxel::config_options().declare(s); }

  explicit VoxelEsdfFieldSource(const c3to::Params& p) : map_(c3to::voxel::config_options().read(p), p.origin()) {
    if (!map_.config().map_file.empty()) map_.load(map_.config().map_file);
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
  c3to::FieldChanges export_changes(std::uint64_t since) const override {
    std::lock_guard<std::mutex> lock(map_mutex_);
    return map_.export_changes(since);
  }
  std::uint64_t apply_changes(const std::uint8_t* data, std::size_t size) override {
    std::lock_guard<std::mutex> lock(map_mutex_);
    const std::uint64_t held = map_.apply_changes(data, size);
    std::lock_guard<std::mutex> publish(snapshot_mutex_);
    current_ = map_.snapshot();
    return held;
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
