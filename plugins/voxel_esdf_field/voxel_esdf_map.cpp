#include "voxel_esdf_map.hpp"
#include <c3to/timing.hpp>

#include "map_file.hpp"

#include <c3to/error.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <sstream>

namespace c3to::voxel {

namespace {

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

}  // namespace

VoxelEsdfMap::VoxelEsdfMap(const Config& config, const std::string& origin)
    : config_((config.validate(origin), config)),
      grid_(config_.voxel_size, config_.block_size),
      tsdf_(std::make_unique<TsdfIntegrator>(config_, grid_)),
      esdf_(std::make_unique<EsdfUpdater>(config_, grid_)) {
  publish();
}

FrameReport VoxelEsdfMap::integrate(const PointCloud& cloud, const PointCloud& free_ray_ends, const Pose& sensor) {
  refuse_on_mirror("integrating a scan");
  const auto t_start = std::chrono::steady_clock::now();
  const double qn = sensor.orientation.norm();
  if (!(std::abs(qn - 1.0) < 1e-6) || !sensor.position.allFinite()) {
    std::ostringstream s;
    s << "voxel_esdf_field: integrate() needs a sensor pose with a finite position and a unit quaternion; got position ["
      << sensor.position.transpose() << "], quaternion norm " << qn;
    throw Error(s.str());
  }
  FrameReport report;
  TsdfFrameResult frame;
  const double cpu_start = thread_cpu_ms();
  if (config_.free_rays) {
    tsdf_->integrate(cloud, free_ray_ends, sensor.position, frame);
  } else {
    tsdf_->integrate(cloud, PointCloud{}, sensor.position, frame);
    frame.free_rays_ignored = free_ray_ends.size();
  }
  report.tsdf_ms = ms_since(t_start);
  const double cpu_esdf = thread_cpu_ms();
  report.tsdf_cpu_ms = cpu_esdf - cpu_start;
  report.integration.points_used = frame.points_used;
  report.integration.points_rejected_non_finite = frame.points_non_finite;
  report.integration.points_rejected_too_close = frame.points_too_close;
  report.integration.points_rejected_too_far = frame.points_too_far;
  report.integration.points_rejected_outside_bounds = frame.points_outside_bounds;
  report.integration.points_rejected_capacity = frame.points_over_capacity;
  report.integration.free_rays_used = frame.free_rays_used;
  report.integration.free_rays_ignored = frame.free_rays_ignored;
  report.grazing_updates = frame.grazing_updates;
  allocate_around_surfaces(frame.touched, frame.created);
  report.blocks_created = frame.created.size();

  const auto t_esdf = std::chrono::steady_clock::now();
  if (!frame.touched.empty() || !frame.created.empty()) report.esdf = esdf_->update(frame.touched, frame.created);
  report.esdf_ms = ms_since(t_esdf);
  const double cpu_publish = thread_cpu_ms();
  report.esdf_cpu_ms = cpu_publish - cpu_esdf;

  const auto t_publish = std::chrono::steady_clock::now();
  if (!frame.touched.empty() || !frame.created.empty()) publish();
  report.publish_ms = ms_since(t_publish);
  report.publish_cpu_ms = thread_cpu_ms() - cpu_publish;
  report.integration.time_ms = ms_since(t_start);
  return report;
}

void VoxelEsdfMap::allocate_around_surfaces(const std::vector<Block*>& blocks, std::vector<Block*>& created) {
  if (config_.unknown_space != UnknownPolicy::kFree) return;
  const float band = static_cast<float>(config_.truncation());
  const double block_metres = grid_.block_size() * grid_.voxel_size();
  const std::size_t max_blocks = tsdf_->max_blocks();
  auto holds_surface = [&](const Block& b) {
    for (const TsdfVoxel& t : b.tsdf)
      if (t.weight > 0.0f && t.distance < band) return true;
    return false;
  };
  // Enough rings of blocks that the ESDF reaches, around every surface, the distance at which
  // unseen space reads its ceiling: beyond the allocated blocks unseen space reads the ceiling
  // (or esdf_max_distance less the margin), and a ring too thin for that would let the reading
  // jump up at its edge, a gradient into unseen space (over a pole's unseen top).
  const double reach = std::min(config_.esdf_max_distance, config_.unknown_max_distance + config_.unknown_margin);
  const int rings = std::max(1, static_cast<int>(std::ceil(reach / block_metres - 1e-9)));
  const Aabb bounds = config_.bounds();
  for (Block* b : blocks) {
    if (!holds_surface(*b)) continue;
    for (int dx = -rings; dx <= rings; ++dx)
      for (int dy = -rings; dy <= rings; ++dy)
        for (int dz = -rings; dz <= rings; ++dz) {
          if (grid_.num_blocks() >= max_blocks) return;
          const Index3 key = b->key + Index3(dx, dy, dz);
          if (grid_.find(key)) continue;
          if (!bounds.empty()) {
            const Vec3 lo = key.cast<double>() * block_metres, hi = lo + Vec3::Constant(block_metres);
            if ((lo.array() > bounds.max.array()).any() || (hi.array() < bounds.min.array()).any()) continue;
          }
          created.push_back(grid_.get_or_create(key));
        }
  }
}

void VoxelEsdfMap::publish() {
  const std::uint64_t revision = revision_ + 1;
  grid_.for_each_block([&](Block* b) {
    if (b->dirty || !b->published) {
      b->dirty = false;
      std::shared_ptr<const SnapshotBlock> copy = make_snapshot_block(*b, config_.esdf_max_distance);
      // A block the scan visited but whose reading did not change keeps its copy: the
      // snapshot shares it, and a mirror is not sent it again.
      if (b->published && copy->distance == b->published->distance && copy->observed == b->published->observed) return;
      b->published = std::move(copy);
      b->published_revision = revision;
      published_[pack_key(b->key)] = b->published;
      extend(b->key);
    }
  });
  make_snapshot(revision);
}

void VoxelEsdfMap::extend(const Index3& key) {
  const double block_metres = grid_.block_size() * grid_.voxel_size();
  const Vec3 lo = key.cast<double>() * block_metres;
  extent_.extend(lo);
  extent_.extend(lo + Vec3::Constant(block_metres));
}

void VoxelEsdfMap::make_snapshot(std::uint64_t revision) {
  const Aabb box = config_.bounds().empty() ? extent_ : config_.bounds();
  revision_ = revision;
  std::ostringstream d;
  d << "voxel_esdf_field: " << config_.voxel_size << " m voxels, " << published_.size() << " blocks of "
    << grid_.block_size() << "^3, " << (config_.non_projective ? "non-projective" : "projective")
    << " TSDF, ESDF max " << config_.esdf_max_distance << " m, unknown = " << to_string(config_.unknown_space);
  if (config_.unknown_space == UnknownPolicy::kFree && config_.unknown_margin > 0.0)
    d << " less a " << config_.unknown_margin << " m margin";
  if (config_.unknown_space == UnknownPolicy::kFree && std::isfinite(config_.unknown_max_distance))
    d << " and at most " << config_.unknown_max_distance << " m";
  if (mirror_) d << ", a mirror of another map's revision " << held_revision_;
  d << ", revision " << revision_;
  const UnknownReading unknown{config_.unknown_value(), config_.unknown_space == UnknownPolicy::kFree,
                               config_.unknown_margin, config_.unknown_max_distance};
  snapshot_ = std::make_shared<EsdfSnapshot>(published_, config_.voxel_size, config_.block_size, box, unknown,
                                             revision_, d.str());
}

void VoxelEsdfMap::replace_grid(VoxelGrid grid) {
  grid_ = std::move(grid);
  tsdf_ = std::make_unique<TsdfIntegrator>(config_, grid_);
  esdf_ = std::make_unique<EsdfUpdater>(config_, grid_);
  published_.clear();
  extent_ = Aabb{};
}

void VoxelEsdfMap::refuse_on_mirror(const char* what) const {
  if (mirror_) {
    throw Error(std::string("voxel_esdf_field: ") + what +
                " needs a map of its own, and this one mirrors another map's snapshots (apply_changes); load() a map "
                "file to make it one");
  }
}

std::size_t VoxelEsdfMap::memory_bytes() const {
  // A mirror holds the snapshot copies only; bytes_per_block() includes each block's share of
  // the frame accumulators.
  if (mirror_) return published_.size() * static_cast<std::size_t>(grid_.voxels_per_block()) * (sizeof(float) + 1);
  return grid_.num_blocks() * bytes_per_block(config_.block_size);
}

void VoxelEsdfMap::save(const std::string& path) const {
  refuse_on_mirror("saving");
  write_map_file(path, config_, grid_);
}

void VoxelEsdfMap::load(const std::string& path) {
  // Read everything first: a bad file leaves the current map untouched.
  Config loaded = config_;
  VoxelGrid grid = read_map_file(path, &loaded);
  loaded.validate(path);
  config_ = loaded;
  replace_grid(std::move(grid));
  mirror_ = false;
  held_revision_ = 0;
  std::vector<Block*> loaded_blocks, created;
  grid_.for_each_block([&](Block* b) { loaded_blocks.push_back(b); });
  allocate_around_surfaces(loaded_blocks, created);
  esdf_->rebuild();
  publish();
}

}  // namespace c3to::voxel
