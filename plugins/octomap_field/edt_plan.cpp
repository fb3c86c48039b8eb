#include "edt_plan.hpp"

#include "cell_edt.hpp"
#include "octomap_point.hpp"
#include "octree_level.hpp"

#include <c3to/error.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace c3to::octomap_field {
namespace {

octomap::OcTreeKey key_of(const octomap::OcTree& tree, const Vec3& p, const char* which, const std::string& origin) {
  octomap::OcTreeKey key;
  if (!tree.coordToKeyChecked(to_octomap(p), key)) {
    std::ostringstream s;
    s << origin << ": EDT " << which << " corner [" << p.transpose() << "] lies outside the octree's range";
    throw Error(s.str());
  }
  return key;
}

/// The coarsest level an EDT may use: cells no larger than max_distance (a coarser cell would
/// saturate every free distance) and at most kMaxCellLevel.
int coarsest_level(const octomap::OcTree& tree, double max_distance) {
  int level = 0;
  while (level < kMaxCellLevel && tree.getResolution() * double(2 << level) <= max_distance * (1.0 + 1e-9)) ++level;
  return level;
}

}  // namespace

std::size_t edt_bytes(const EdtGridLayout& layout, int level) {
  const std::size_t cells = layout.cells();
  return edt_library_bytes(layout.size) + cells * sizeof(CellState) + cells * (1 + sizeof(float)) +
         2 * cells * (sizeof(float) + 1) + (level > 0 ? cells * sizeof(std::uint32_t) : 0);
}

double mib(double bytes) { return bytes / (1024.0 * 1024.0); }

std::string mib_text(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof(text), mib(double(bytes)) < 10.0 ? "%.1f" : "%.0f", mib(double(bytes)));
  return text;
}

EdtPlan plan_edt(const octomap::OcTree& tree, const EdtLimits& limits, const Aabb& box, int level, bool around_region) {
  EdtPlan plan;
  plan.level = level;
  const int cell = 1 << level;  // voxels per cell and axis
  const double res = tree.getResolution() * cell;
  Aabb served = box;
  if (around_region) {
    served.min.array() -= limits.rolling_margin + res;
    served.max.array() += limits.rolling_margin + res;
    plan.pad = static_cast<int>(std::ceil(limits.max_distance / res)) + 1;
  }
  // The grid holds every cell that overlaps the box by more than a quarter of its size, so
  // that a box on cell faces (as a map's own bounds are, at level 0) gets no extra layer.
  const Vec3 quarter = Vec3::Constant(0.25 * res);
  const octomap::OcTreeKey lo = key_of(tree, served.min + quarter, "lower", limits.origin);
  const octomap::OcTreeKey hi = key_of(tree, served.max - quarter, "upper", limits.origin);
  const int offset = key_offset(tree);
  plan.layout.resolution = res;
  for (int a = 0; a < 3; ++a) {
    // Floor division of lattice indices (negative below the origin) by the cell size.
    auto cell_of = [&](int key) { return int(std::floor(double(key - offset) / cell)); };
    const int first = cell_of(lo[a]) - plan.pad, last = std::max(cell_of(hi[a]), cell_of(lo[a])) + plan.pad;
    if (first * cell + offset < 0 || (last + 1) * cell - 1 + offset > 0xFFFF) {
      throw Error(limits.origin + ": the EDT box (with its pad) reaches beyond the octree's range");
    }
    plan.layout.first_voxel[a] = first;
    plan.layout.size[a] = last - first + 1;
  }
  plan.bytes = edt_bytes(plan.layout, level);
  return plan;
}

EdtPlan choose_plan(const octomap::OcTree& tree, const EdtLimits& limits, const Aabb& box, bool around_region) {
  const EdtPlan fine = plan_edt(tree, limits, box, 0, around_region);
  if (double(fine.bytes) <= limits.memory_limit) return fine;
  const int coarsest = coarsest_level(tree, limits.max_distance);
  for (int level = 1; level <= coarsest; ++level) {
    EdtPlan plan = plan_edt(tree, limits, box, level, around_region);
    if (double(plan.bytes) <= limits.memory_limit) return plan;
  }
  const EdtPlan last = plan_edt(tree, limits, box, coarsest, around_region);
  std::ostringstream s;
  s << limits.origin << ": map " << limits.source << ": the EDT over [" << box.min.transpose() << "] .. ["
    << box.max.transpose() << "] at " << fine.layout.resolution << " m needs " << fine.layout.size.x() << " x "
    << fine.layout.size.y() << " x " << fine.layout.size.z() << " cells, about " << mib_text(fine.bytes)
    << " MiB, more than max_edt_memory_mb = " << mib(limits.memory_limit);
  if (coarsest > 0) {
    s << ", and so does its coarsest level, " << last.layout.resolution << " m cells (" << (1 << coarsest)
      << " voxels; cells may not exceed max_distance = " << limits.max_distance << " m): " << last.layout.size.x()
      << " x " << last.layout.size.y() << " x " << last.layout.size.z() << " cells, about " << mib_text(last.bytes)
      << " MiB";
  }
  s << "; shrink " << (around_region ? "rolling_margin" : "bounds_min/bounds_max") << " or raise max_edt_memory_mb";
  throw Error(s.str());
}

}  // namespace c3to::octomap_field
