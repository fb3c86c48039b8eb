#pragma once
// Settings of the voxel ESDF map. The plugin's parameter schema (voxel_esdf_field.cpp) documents
// each one with its default; this struct is what the core classes take.

#include <c3to/types.hpp>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <string>

namespace c3to::voxel {

/// Largest |voxel coordinate| a map may use (sites are stored as int16).
constexpr int kMaxVoxelCoordForConfig = 32000;

enum class UnknownPolicy { kOccupied, kFree, kFixed };

struct Config {
  double voxel_size = 0.1;            ///< metres, > 0
  int block_size = 8;                 ///< voxels per block side: 4, 8 or 16
  double truncation_voxels = 2.0;     ///< TSDF truncation distance, in voxels
  bool non_projective = true;         ///< Voxfield's |cos| correction against the voxel normal
  double max_incidence_deg = 80.0;    ///< rays more grazing than this to the normal are rejected
  double min_range = 0.1;             ///< metres; closer points are skipped and counted
  double max_range = 10.0;            ///< metres; farther points are skipped and counted
  double free_ray_radius_voxels = 0.3;  ///< free-space updates need the ray this close to the centre
  /// Rays that returned nothing (integrate_with_free_rays) carve free space up to
  /// min(their length, max_range), never a surface; false: they are ignored (a LiDAR that reports
  /// dark or specular surfaces as no return).
  bool free_rays = true;
  double max_weight = 1000.0;         ///< cap of the accumulated TSDF weight
  bool weight_dropoff = true;         ///< linear weight drop behind the surface
  double esdf_max_distance = 2.0;     ///< metres; the ESDF is propagated this far
  double site_update_voxels = 0.1;    ///< a site moving less than this (voxels) is not re-propagated
  UnknownPolicy unknown_space = UnknownPolicy::kOccupied;
  double unknown_distance = 0.2;      ///< metres, the value of unknown space under kFixed
  /// metres; under kFree an unobserved voxel reads its ESDF distance to the observed surfaces
  /// minus this (unallocated space: esdf_max_distance minus this): what was seen is assumed to
  /// reach this far into the space nobody has seen (the top of a pole the LiDAR's rings cut).
  double unknown_margin = 0.0;
  /// metres, > 0; under kFree no unobserved voxel reads more than this: unseen space never reads
  /// clearer than seen space this close to an obstacle (infinite: no ceiling).
  double unknown_max_distance = std::numeric_limits<double>::infinity();
  Aabb bounds;                        ///< map region; empty: unbounded
  std::size_t max_memory_mb = 2048;   ///< the grid never allocates beyond this

  double truncation() const { return truncation_voxels * voxel_size; }
  /// The distance unknown and outside points read under the policy.
  double unknown_value() const {
    switch (unknown_space) {
      case UnknownPolicy::kOccupied: return -voxel_size;
      case UnknownPolicy::kFree: return std::min(esdf_max_distance - unknown_margin, unknown_max_distance);
      case UnknownPolicy::kFixed: return unknown_distance;
    }
    return -voxel_size;
  }
  /// Throws c3to::Error naming `origin` and the field for any value out of range.
  void validate(const std::string& origin) const;
};

const char* to_string(UnknownPolicy policy);
/// "occupied", "free" or "fixed"; throws c3to::Error naming `origin` otherwise.
UnknownPolicy parse_unknown_space(const std::string& text, const std::string& origin);

}  // namespace c3to::voxel
