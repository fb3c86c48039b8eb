#pragma once
// Settings of the voxel ESDF map: what the core classes take, and the options of the
// voxel_esdf_field plugin. config_options() (config.cpp) binds every member to its parameter
// once: the schema, the copy from parameters and the range check of validate() come from it.

#include <c3to/option_table.hpp>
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
  double voxel_size = 0.1;            ///< metres, in [0.005, 10]
  int block_size = 8;                 ///< voxels per block side: 4, 8 or 16
  double truncation_voxels = 2.0;     ///< TSDF truncation distance, in voxels, in [0.5, 100]
  bool non_projective = true;         ///< Voxfield's |cos| correction against the voxel normal
  double max_incidence_deg = 80.0;    ///< rays more grazing than this to the normal are rejected, in [1, 90]
  double min_range = 0.1;             ///< metres; closer points are skipped and counted
  double max_range = 10.0;            ///< metres, > min_range; farther points are skipped and counted
  double free_ray_radius_voxels = 0.3;  ///< free-space updates need the ray this close to the centre, in [0.01, 1]
  /// Rays that returned nothing (integrate_with_free_rays) carve free space up to
  /// min(their length, max_range), never a surface; false: they are ignored (a LiDAR that reports
  /// dark or specular surfaces as no return).
  bool free_rays = true;
  double max_weight = 1000.0;         ///< cap of the accumulated TSDF weight, >= 1e-3
  bool weight_dropoff = true;         ///< linear weight drop behind the surface
  double esdf_max_distance = 2.0;     ///< metres, > voxel_size; the ESDF is propagated this far
  double site_update_voxels = 0.1;    ///< a site moving less than this (voxels) is not re-propagated, in [0, 1]
  UnknownPolicy unknown_space = UnknownPolicy::kOccupied;
  double unknown_distance = 0.2;      ///< metres, the value of unknown space under kFixed
  /// metres, in [0, esdf_max_distance); under kFree an unobserved voxel reads its ESDF distance
  /// to the observed surfaces minus this (unallocated space: esdf_max_distance minus this): what
  /// was seen is assumed to reach this far into the space nobody has seen (the top of a pole the
  /// LiDAR's rings cut).
  double unknown_margin = 0.0;
  /// metres, > 0; under kFree no unobserved voxel reads more than this: unseen space never reads
  /// clearer than seen space this close to an obstacle (infinite: no ceiling; the parameter
  /// writes that as 0).
  double unknown_max_distance = std::numeric_limits<double>::infinity();
  /// The map region; bounds_min == bounds_max: unbounded (see bounds()).
  Vec3 bounds_min = Vec3::Zero();
  Vec3 bounds_max = Vec3::Zero();
  std::size_t max_memory_mb = 2048;   ///< the grid never allocates beyond this, in [1, 2^20]
  /// A map written by save() that the plugin starts from (its voxel size, block size and
  /// truncation win); empty: an empty map. The core classes ignore it.
  std::string map_file;

  double truncation() const { return truncation_voxels * voxel_size; }
  /// The map region; empty (unbounded) when bounds_min == bounds_max.
  Aabb bounds() const { return bounds_min == bounds_max ? Aabb{} : Aabb{bounds_min, bounds_max}; }
  /// The distance unknown and outside points read under the policy.
  double unknown_value() const {
    switch (unknown_space) {
      case UnknownPolicy::kOccupied: return -voxel_size;
      case UnknownPolicy::kFree: return std::min(esdf_max_distance - unknown_margin, unknown_max_distance);
      case UnknownPolicy::kFixed: return unknown_distance;
    }
    return -voxel_size;
  }
  /// Throws c3to::Error naming `origin` and the option for any value out of range (the
  /// schema's ranges, config_options()) or inconsistent with another option.
  void validate(const std::string& origin) const;
};

/// The parameters of voxel_esdf_field, bound to the members of Config.
const OptionTable<Config>& config_options();

const char* to_string(UnknownPolicy policy);

}  // namespace c3to::voxel
