#pragma once
// c3to's points as OctoMap's (single precision), for the octree's key lookups and rays.

#include <c3to/types.hpp>

#include <octomap/octomap_types.h>

namespace c3to::octomap_field {

inline octomap::point3d to_octomap(const Vec3& v) { return octomap::point3d(float(v.x()), float(v.y()), float(v.z())); }

}  // namespace c3to::octomap_field
