#pragma once
// The options of the octomap_field class, each bound once to its parameter in
// octomap_options() (octomap_options.cpp): the schema, the copy from parameters and the range
// check come from that table.

#include "edt_grid.hpp"

#include <c3to/option_table.hpp>

#include <limits>
#include <string>

namespace c3to::octomap_field {

struct OctomapOptions {
  std::string map_file;             ///< OctoMap to load (.bt or .ot); empty: a new map at `resolution`
  double resolution = 0.1;          ///< metres, voxel size of a new map, in [0.005, 10]
  /// The EDT box; bounds_min == bounds_max: the whole map grown by max_distance.
  Vec3 bounds_min = Vec3::Zero();
  Vec3 bounds_max = Vec3::Zero();
  double max_distance = 2.0;        ///< metres, distances saturate at this minus half a voxel, in [0.01, 100]
  UnknownPolicy unknown_space = UnknownPolicy::kOccupied;  ///< what unobserved voxels read
  double unknown_distance = 0.0;    ///< metres, unknown space under kFixed
  double unknown_margin = 0.0;      ///< metres, in [0, max_distance): taken off unobserved voxels under kFree
  /// metres, > 0: the most an unobserved voxel reads under kFree (infinity: no ceiling; the
  /// parameter writes that as 0).
  double unknown_max_distance = std::numeric_limits<double>::infinity();
  double max_range = -1.0;          ///< metres, rays are cut there in integrate(); < 0: unlimited
  double min_range = 0.0;           ///< metres, closer returns are dropped, in [0, 1e6]
  double prob_hit = 0.7;            ///< occupancy probability of a ray's end, in [0.5, 1] (OctoMap's default)
  double prob_miss = 0.4;           ///< occupancy probability of a voxel a ray passes, in [0, 0.5]
  double clamping_min = 0.1192;     ///< lower clamping probability, in [0, 1], < clamping_max
  double clamping_max = 0.971;      ///< upper clamping probability, in [0, 1]
  double occupancy_threshold = 0.5; ///< voxels above this probability are occupied, in [0, 1]
  bool discretize = false;          ///< merge rays ending in the same voxel before ray casting
  bool free_rays = true;            ///< rays without a return clear the voxels they pass
  double rolling_margin = 0.0;      ///< metres, in [0, 1000]; > 0: the EDT box follows the region of interest
  double max_edt_memory_mb = 2048.0;  ///< MiB an EDT may use, >= 1; beyond it a coarser level is served
};

/// The parameters of octomap_field, bound to the members of OctomapOptions.
const OptionTable<OctomapOptions>& octomap_options();

/// octomap_options().read(p) and the checks between options; throws c3to::Error naming
/// p.origin() and the option.
OctomapOptions read_octomap_options(const Params& p);

}  // namespace c3to::octomap_field
