#include "config.hpp"

#include <c3to/error.hpp>

#include <cmath>
#include <string>

namespace c3to::voxel {

const OptionTable<Config>& config_options() {
  static const OptionTable<Config> table = [] {
    OptionTable<Config> t;
    // At most 10 m (a voxel larger than a building is no map) and at least 5 mm (below a
    // depth sensor's noise, and a 5 mm grid already addresses only +-160 m in int16 voxels).
    t.add("voxel_size", &Config::voxel_size, "m", "voxel edge length").range(0.005, 10.0);
    t.add("block_size", &Config::block_size, "voxels", "voxels per hash-block side: 4, 8 or 16").range(4, 16);
    t.add("truncation_voxels", &Config::truncation_voxels, "voxels", "TSDF truncation distance").range(0.5, 100.0);
    t.choice("integration", &Config::non_projective, {{"projective", false}, {"non_projective", true}},
             "TSDF update: projective (distance along the ray) or non_projective (times |cos| to the surface normal of the scan's points, else of the map; Voxfield)");
    // At least 1 degree: a narrower cone keeps no ray of a real scan (a normal estimated from
    // noisy neighbours is never that close to the ray), so it would silently build no map.
    t.add("max_incidence_deg", &Config::max_incidence_deg, "deg",
          "non_projective: updates from rays more grazing than this to the surface normal are rejected")
        .range(1.0, 90.0);
    t.add("min_range", &Config::min_range, "m", "points closer to the sensor are skipped and counted").min(0.0);
    t.add("max_range", &Config::max_range, "m", "points farther from the sensor are skipped and counted; > min_range")
        .range(0.01, 1e4);
    t.add("free_ray_radius_voxels", &Config::free_ray_radius_voxels, "voxels",
          "free-space updates only from rays passing this close to the voxel centre; corner-clipping rays would carve solids at silhouettes")
        .range(0.01, 1.0);
    t.add("free_rays", &Config::free_rays, "",
          "rays that returned nothing (a scan's free rays) carve free space up to min(their length, max_range), no "
          "surface, leave every voxel a return holds as (near) a surface as it is and stop inside one; false: ignored (a LiDAR that reports dark or "
          "specular surfaces as no return)");
    t.add("max_weight", &Config::max_weight, "", "cap of the accumulated TSDF weight per voxel").min(1e-3);
    t.add("weight_dropoff", &Config::weight_dropoff, "",
          "weight drops linearly to 0 from one voxel to the truncation distance behind the surface");
    t.add("esdf_max_distance", &Config::esdf_max_distance, "m",
          "the ESDF is propagated this far from surfaces; farther observed space reads this value; > voxel_size")
        .range(0.01, 1e3);
    t.add("site_update_voxels", &Config::site_update_voxels, "voxels",
          "a surface point moving less than this between scans is not re-propagated")
        .range(0.0, 1.0);
    t.choice("unknown_space", &Config::unknown_space,
             {{"occupied", UnknownPolicy::kOccupied}, {"free", UnknownPolicy::kFree}, {"fixed", UnknownPolicy::kFixed}},
             "value of unobserved space (status unknown): occupied (-voxel_size), free (its distance to the observed surfaces, up to esdf_max_distance, minus unknown_margin) or fixed (unknown_distance)");
    t.add("unknown_distance", &Config::unknown_distance, "m", "distance of unobserved space under unknown_space: fixed");
    t.add("unknown_margin", &Config::unknown_margin, "m",
          "under unknown_space: free, subtracted from unobserved space's distance: observed obstacles are taken to reach this far into unseen space (a pole's top above the LiDAR's rings); < esdf_max_distance")
        .min(0.0);
    t.add_none("unknown_max_distance", &Config::unknown_max_distance, "m",
               "under unknown_space: free, no unobserved point reads more than this, so that unseen space never reads clearer than seen space this close to an obstacle; 0: no ceiling",
               0.0, std::numeric_limits<double>::infinity())
        .min(0.0);
    t.add("bounds_min", &Config::bounds_min, "m", "lower corner of the mapped region; equal to bounds_max: unbounded");
    t.add("bounds_max", &Config::bounds_max, "m", "upper corner of the mapped region");
    t.add("max_memory_mb", &Config::max_memory_mb, "MiB",
          "memory cap of the map; points needing new blocks beyond it are skipped and counted")
        .range(1, 1 << 20);
    t.path("map_file", &Config::map_file,
           "a map written by save() to start from (its voxel size, block size and truncation win)");
    return t;
  }();
  return table;
}

namespace {

void check(bool ok, const std::string& origin, const std::string& field, const std::string& expected, double got) {
  if (!ok) throw Error(origin + ": '" + field + "' must be " + expected + ", got " + std::to_string(got));
}

}  // namespace

void Config::validate(const std::string& origin) const {
  config_options().check(*this, origin);
  // What the schema's ranges cannot say: a set of values, and relations between options.
  check(block_size == 4 || block_size == 8 || block_size == 16, origin, "block_size", "4, 8 or 16", block_size);
  check(max_range > min_range, origin, "max_range", "> min_range (" + std::to_string(min_range) + " m)", max_range);
  check(esdf_max_distance > voxel_size, origin, "esdf_max_distance",
        "larger than voxel_size (" + std::to_string(voxel_size) + " m)", esdf_max_distance);
  check(unknown_margin < esdf_max_distance, origin, "unknown_margin",
        "< esdf_max_distance (" + std::to_string(esdf_max_distance) + " m)", unknown_margin);
  // The parameter writes "no ceiling" as 0; a struct holding 0 would be a ceiling at 0 m.
  check(unknown_max_distance > 0.0, origin, "unknown_max_distance", "> 0 (infinity: no ceiling)", unknown_max_distance);
  if (bounds_min != bounds_max && (bounds_min.array() > bounds_max.array()).any()) {
    throw Error(origin + ": 'bounds_min' must be <= 'bounds_max' on every axis");
  }
  // Voxel coordinates are stored as int16: the map may span at most +-kMaxVoxelCoord voxels.
  const Aabb box = bounds();
  if (!box.empty()) {
    const double extent = std::max(box.min.cwiseAbs().maxCoeff(), box.max.cwiseAbs().maxCoeff());
    check(extent / voxel_size < kMaxVoxelCoordForConfig, origin, "bounds",
          "within +-" + std::to_string(kMaxVoxelCoordForConfig) + " voxels of the origin", extent / voxel_size);
  }
}

const char* to_string(UnknownPolicy policy) {
  switch (policy) {
    case UnknownPolicy::kOccupied: return "occupied";
    case UnknownPolicy::kFree: return "free";
    case UnknownPolicy::kFixed: return "fixed";
  }
  return "?";
}

}  // namespace c3to::voxel
