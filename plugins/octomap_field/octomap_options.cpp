#include "octomap_options.hpp"

#include <c3to/error.hpp>

namespace c3to::octomap_field {

const OptionTable<OctomapOptions>& octomap_options() {
  using O = OctomapOptions;
  static const OptionTable<O> table = [] {
    OptionTable<O> t;
    t.path("map_file", &O::map_file, "OctoMap to load (.bt or .ot); empty starts an empty map at 'resolution'");
    t.add("resolution", &O::resolution, "m", "voxel size of a new map (a loaded map keeps its own)").range(0.005, 10.0);
    t.add("bounds_min", &O::bounds_min, "m",
          "lower corner of the EDT box; with bounds_max = bounds_min the box follows the map, grown by max_distance");
    t.add("bounds_max", &O::bounds_max, "m", "upper corner of the EDT box");
    t.add("max_distance", &O::max_distance, "m",
          "distances saturate at this minus half a voxel, inside and outside obstacles; a box that follows the "
          "map is grown by this on every side; larger costs more update time")
        .range(0.01, 100.0);
    t.choice("unknown_space", &O::unknown_space,
             {{"occupied", UnknownPolicy::kOccupied}, {"free", UnknownPolicy::kFree}, {"fixed", UnknownPolicy::kFixed}},
             "unobserved voxels: occupied (obstacles of the signed EDT; outside the box: minus half a voxel minus the "
             "distance to the box), free (free in the EDT; outside: the saturation value) or fixed (unknown_distance, zero "
             "gradient, also outside); status unknown or outside either way");
    t.add("unknown_distance", &O::unknown_distance, "m",
          "distance reported in unknown space and outside the box when unknown_space is fixed");
    t.add("unknown_margin", &O::unknown_margin, "m",
          "under unknown_space: free, subtracted from unobserved voxels' distance (outside the box too): observed "
          "obstacles are taken to reach this far into unseen space (a pole's top above the LiDAR's rings); < max_distance")
        .min(0.0);
    t.add_none("unknown_max_distance", &O::unknown_max_distance, "m",
               "under unknown_space: free, no unobserved voxel (nor a point outside the box) reads more than this, "
               "so that unseen space never reads clearer than seen space this close to an obstacle; 0: no ceiling",
               0.0, std::numeric_limits<double>::infinity())
        .min(0.0);
    t.add("max_range", &O::max_range, "m",
          "sensor range for integrate(); rays are cut there and their end not marked; < 0: unlimited");
    t.add("min_range", &O::min_range, "m",
          "integrate() drops returns closer than this to the sensor, counted as out of range")
        .range(0.0, 1e6);
    t.add("prob_hit", &O::prob_hit, "", "occupancy probability of a ray end point (OctoMap's default)").range(0.5, 1.0);
    t.add("prob_miss", &O::prob_miss, "", "occupancy probability of a voxel a ray passes (OctoMap's default)")
        .range(0.0, 0.5);
    t.add("clamping_min", &O::clamping_min, "", "lower occupancy clamping probability (OctoMap's default); < clamping_max")
        .range(0.0, 1.0);
    t.add("clamping_max", &O::clamping_max, "", "upper occupancy clamping probability (OctoMap's default)").range(0.0, 1.0);
    t.add("occupancy_threshold", &O::occupancy_threshold, "", "voxels above this probability are occupied")
        .range(0.0, 1.0);
    t.add("discretize", &O::discretize, "",
          "merge rays ending in the same voxel before ray casting (faster for dense clouds)");
    t.add("free_rays", &O::free_rays, "",
          "rays that returned nothing (a scan's free rays) clear the voxels they pass up to min(their length, "
          "max_range), mark no end, and stop at the first voxel this scan or the map holds occupied; with max_range < 0 "
          "they run their whole length (a simulated LiDAR's 100 m: give max_range); false: ignored (a LiDAR that "
          "reports dark or specular surfaces as no return)");
    t.add("rolling_margin", &O::rolling_margin, "m",
          "0: off (the EDT box is bounds_min/bounds_max or the whole map). > 0: the EDT box serves the "
          "region of interest a flight sets (the local window) grown by this on every side, and is rebuilt around "
          "the new region when a region leaves it; until the first region it serves the whole map, brought up to date "
          "when a snapshot is asked for; excludes bounds_min/bounds_max")
        .range(0.0, 1000.0);
    t.add("max_edt_memory_mb", &O::max_edt_memory_mb, "MiB",
          "what an EDT (with its snapshot copies) may use. One needing more at the map's resolution is served at "
          "the finest coarser octree level that fits (cells of 2, 4, 8, ... voxels per side, at most 1024 and no "
          "larger than max_distance; a warning and describe() say which): a cell is an obstacle when any occupied "
          "voxel lies in it, free only when all of it was observed free, unknown otherwise (as unknown_space says); "
          "free cells read their centre distance less half a cell diagonal, never more than the distance to the "
          "occupied voxels. Refused when even the coarsest level needs more")
        .min(1.0);
    return t;
  }();
  return table;
}

OctomapOptions read_octomap_options(const Params& p) {
  const OctomapOptions o = octomap_options().read(p);
  const std::string& origin = p.origin();
  if (o.clamping_min >= o.clamping_max) throw Error(origin + ": 'clamping_min' must be < 'clamping_max'");
  if (!(o.unknown_margin < o.max_distance)) {
    throw Error(origin + ": 'unknown_margin' must be < max_distance (" + std::to_string(o.max_distance) + " m); got " +
                std::to_string(o.unknown_margin));
  }
  const bool box_given = o.bounds_min != o.bounds_max;
  if (o.rolling_margin > 0.0 && box_given) {
    throw Error(origin + ": rolling_margin > 0 makes the EDT box follow the region of interest; remove "
                         "bounds_min/bounds_max or set rolling_margin: 0");
  }
  if (box_given && (o.bounds_min.array() > o.bounds_max.array()).any()) {
    throw Error(origin + ": bounds_min must be <= bounds_max on every axis");
  }
  return o;
}

}  // namespace c3to::octomap_field
