#pragma once
// TSDF integration of one point cloud by ray casting (Amanatides-Woo traversal) from the sensor
// origin to each point plus the truncation distance. Every ray's contribution is first
// accumulated per voxel for the whole frame and then merged once into the map, so that:
//  - the voxel normal of the non-projective update comes from the map before this frame;
//  - a frame that contradicts the map (stored inside, now seen through; stored free, now
//    behind a new surface) replaces the stored value instead of being averaged away: a moved
//    obstacle shows after one scan.

#include "config.hpp"
#include "frame_normals.hpp"
#include "voxel_grid.hpp"

#include <c3to/types.hpp>

#include <vector>

namespace c3to::voxel {

struct TsdfFrameResult {
  std::size_t points_used = 0;
  std::size_t points_non_finite = 0;
  std::size_t points_too_close = 0;       ///< closer than min_range (or at the sensor)
  std::size_t points_too_far = 0;         ///< beyond max_range
  std::size_t points_outside_bounds = 0;  ///< rays that miss the bounds
  std::size_t points_over_capacity = 0; ///< rays cut short because the memory cap was reached
  std::size_t grazing_updates = 0;      ///< voxel updates rejected for a grazing ray
  std::size_t free_rays_used = 0;       ///< free rays that were traversed
  std::size_t free_rays_ignored = 0;    ///< free rays non-finite, at the sensor, missing the bounds or over capacity
  std::vector<Block*> touched;          ///< blocks whose TSDF changed
  std::vector<Block*> created;          ///< blocks allocated by this frame
};

/// Size of the per-voxel frame accumulator (counted in bytes_per_block).
constexpr std::size_t kAccumulatorBytes = 12;

class TsdfIntegrator {
 public:
  TsdfIntegrator(const Config& config, VoxelGrid& grid);
  /// `origin` must be finite (checked by the caller). `free_ray_ends` are the end points of rays
  /// that returned nothing: each carves free space (the truncation value, weight 1) along
  /// origin -> end up to min(its length, max_range), in the voxels whose centre it passes within
  /// free_ray_radius_voxels, and marks no surface. It leaves alone every voxel that the map holds
  /// within the truncation band (near or behind a surface) and every voxel within the band of one
  /// of this cloud's returns, and it stops at the first such voxel behind a surface: a no-return
  /// never clears what a return marked, nor the unseen inside of an obstacle.
  void integrate(const PointCloud& cloud, const PointCloud& free_ray_ends, const Vec3& origin, TsdfFrameResult& result);
  std::size_t max_blocks() const { return max_blocks_; }

 private:
  struct Accumulator {
    float sum_wd = 0.0f;
    float sum_w = 0.0f;
    std::int8_t normal[3] = {0, 0, 0};
    std::uint8_t normal_state = 0;  ///< one of kNormal*
  };
  static constexpr std::uint8_t kNormalUnknown = 0, kNormalValid = 1, kNormalNone = 2, kNormalMask = 3;
  /// Flag in normal_state: a return of this frame reached the voxel within its truncation band.
  static constexpr std::uint8_t kReturnBand = 4;
  /// Flag in normal_state: a return of this frame put the voxel behind its surface.
  static constexpr std::uint8_t kReturnInside = 8;
  static_assert(sizeof(Accumulator) == kAccumulatorBytes, "bytes_per_block() counts the accumulator");

  bool cast(const Vec3& origin, const Vec3& dir, double range, const Eigen::Vector3f* hit_normal,
            TsdfFrameResult& result);
  /// One free ray from `origin` along unit `dir` for `range` metres (see integrate()); false
  /// when it misses the map box or reaches the memory cap.
  bool cast_free(const Vec3& origin, const Vec3& dir, double range, TsdfFrameResult& result);
  /// Clips origin + t dir, t in [t0, t1], to the map box; false when nothing is left.
  bool clip(const Vec3& origin, const Vec3& dir, double* t0, double* t1) const;
  /// The block `block_key`, found from `current`'s neighbours or the hash, created when missing;
  /// null when the memory cap is reached.
  Block* block_for(Block* current, const Index3& block_key, TsdfFrameResult& result);
  Accumulator& accumulator(Block* b, int i);
  /// Unit normal (TSDF gradient direction) of voxel i of b from the stored map; false if unknown.
  bool normal(Block* b, int i, Eigen::Vector3f* n) const;
  /// |cos| between `dir` and the map normal of voxel i of b (cached in `acc` for the frame).
  bool map_normal_cos(Block* b, int i, Accumulator& acc, const Vec3& dir, double* cos_theta) const;
  void merge(TsdfFrameResult& result);

  const Config& config_;
  VoxelGrid& grid_;
  std::size_t max_blocks_;
  double cos_max_incidence_;
  double free_clip_sq_;  ///< free-space updates need the ray this close to the voxel centre (squared)
  Aabb clip_box_;
  std::vector<std::vector<Accumulator>> scratch_;
  std::vector<Block*> scratch_blocks_;
  FrameNormals normals_;
};

/// Bytes one block costs (voxels, block record, published copy), for the memory cap and report.
std::size_t bytes_per_block(int block_size);

}  // namespace c3to::voxel
