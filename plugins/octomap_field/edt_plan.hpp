#pragma once
// Which cells octomap_field's EDT computes: the box (a fixed one, or the rolling box around a
// region of interest), and the finest octree level whose EDT fits the memory limit.

#include "edt_grid.hpp"

#include <c3to/types.hpp>

#include <octomap/OcTree.h>

#include <cstddef>
#include <string>

namespace c3to::octomap_field {

/// The cells an EDT would compute: `layout` (served cells and pad), at `level` of the octree.
struct EdtPlan {
  int level = 0;
  EdtGridLayout layout;
  int pad = 0;            ///< cells computed beyond the served box on every side
  std::size_t bytes = 0;  ///< edt_bytes(layout, level)
};

/// The source's settings a plan follows.
struct EdtLimits {
  double max_distance = 0.0;    ///< m: the saturation distance; no cell may be larger
  double rolling_margin = 0.0;  ///< m the served box extends around a region of interest (> 0: the box follows it)
  double memory_limit = 0.0;    ///< bytes (max_edt_memory_mb)
  std::string origin;           ///< the source's parameters' origin, for messages
  std::string source;           ///< the map's file or "new map", for messages
};

/// The library's grid, the cell states, the inside transform's obstacle flags and squared
/// distances while a snapshot is built, two snapshot copies (the published one, and the next)
/// and, above level 0, the observed volume per cell while the cells are classified.
std::size_t edt_bytes(const EdtGridLayout& layout, int level);

/// Bytes in MiB, and as text for messages: whole MiB, one decimal below 10 (every message
/// rounds alike).
double mib(double bytes);
std::string mib_text(std::size_t bytes);

/// The cells of an EDT at `level`. A fixed box (bounds or the map's box) is served as given;
/// around a region of interest the served box is the region grown by rolling_margin plus a
/// cell, computed with a pad of max_distance plus a cell (a served cell's nearest obstacle, or
/// free cell inside, closer than the saturation distance lies in the computed box). Throws
/// c3to::Error when the box leaves the octree's key range.
EdtPlan plan_edt(const octomap::OcTree& tree, const EdtLimits& limits, const Aabb& box, int level, bool around_region);

/// The finest level whose EDT fits the memory limit; a clear error when even the coarsest does
/// not.
EdtPlan choose_plan(const octomap::OcTree& tree, const EdtLimits& limits, const Aabb& box, bool around_region);

}  // namespace c3to::octomap_field
