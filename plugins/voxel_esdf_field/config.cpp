#include "config.hpp"

#include <c3to/error.hpp>

#include <cmath>
#include <string>

namespace c3to::voxel {

namespace {

void check(bool ok, const std::string& origin, const std::string& field, const std::string& expected, double got) {
  if (!ok) throw Error(origin + ": '" + field + "' must be " + expected + ", got " + std::to_string(got));
}

}  // namespace

void Config::validate(const std::string& origin) const {
  check(voxel_size > 0.0 && std::isfinite(voxel_size), origin, "voxel_size", "> 0 metres", voxel_size);
  check(block_size == 4 || block_size == 8 || block_size == 16, origin, "block_size", "4, 8 or 16", block_size);
  check(truncation_voxels >= 0.5 && std::isfinite(truncation_voxels), origin, "truncation_voxels", ">= 0.5",
        truncation_voxels);
  check(max_incidence_deg > 0.0 && max_incidence_deg <= 90.0, origin, "max_incidence_deg", "in (0, 90]",
        max_incidence_deg);
  check(min_range >= 0.0, origin, "min_range", ">= 0", min_range);
  check(max_range > min_range && std::isfinite(max_range), origin, "max_range", "finite and > min_range", max_range);
  check(free_ray_radius_voxels > 0.0 && free_ray_radius_voxels <= 1.0, origin, "free_ray_radius_voxels", "in (0, 1]",
        free_ray_radius_voxels);
  check(max_weight > 0.0, origin, "max_weight", "> 0", max_weight);
  check(esdf_max_distance > voxel_size && std::isfinite(esdf_max_distance), origin, "esdf_max_distance",
        "finite and larger than voxel_size", esdf_max_distance);
  check(site_update_voxels >= 0.0 && site_update_voxels <= 1.0, origin, "site_update_voxels", "in [0, 1]",
        site_update_voxels);
  check(std::isfinite(unknown_distance), origin, "unknown_distance", "finite", unknown_distance);
  check(unknown_margin >= 0.0 && unknown_margin < esdf_max_distance, origin, "unknown_margin",
        "in [0, esdf_max_distance)", unknown_margin);
  check(unknown_max_distance > 0.0, origin, "unknown_max_distance", "> 0", unknown_max_distance);
  check(max_memory_mb >= 1, origin, "max_memory_mb", ">= 1", static_cast<double>(max_memory_mb));
  // Voxel coordinates are stored as int16: the map may span at most +-kMaxVoxelCoord voxels.
  if (!bounds.empty()) {
    const double extent = std::max(bounds.min.cwiseAbs().maxCoeff(), bounds.max.cwiseAbs().maxCoeff());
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

UnknownPolicy parse_unknown_space(const std::string& text, const std::string& origin) {
  if (text == "occupied") return UnknownPolicy::kOccupied;
  if (text == "free") return UnknownPolicy::kFree;
  if (text == "fixed") return UnknownPolicy::kFixed;
  throw Error(origin + ": 'unknown_space' must be one of: occupied, free, fixed; got '" + text + "'");
}

}  // namespace c3to::voxel
