#pragma once
// Loading a mesh file for mesh_field: Assimp import, exact vertex welding (so that topology can
// be checked across files that repeat vertices per face, as STL does), the YAML scale and
// transform, and the checks that make the distance exact: no degenerate triangles, and for the
// signed distance a closed, consistently oriented surface.

#include <c3to/types.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace c3to::mesh_field {

struct LoadedMesh {
  std::vector<Vec3> vertices;
  std::vector<Eigen::Vector3i> triangles;
  bool closed = false;               ///< every edge shared by exactly two triangles, in opposite directions
  std::size_t dropped_degenerate = 0;
};

struct MeshLoadOptions {
  double scale = 1.0;                          ///< applied first, about the file's origin
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 translation = Vec3::Zero();             ///< applied last
  bool drop_degenerate = false;                ///< false: a degenerate triangle is an error
};

/// Throws c3to::Error naming the file for an unreadable mesh, no triangles, degenerate
/// triangles (unless dropped), or non-finite vertices.
LoadedMesh load_mesh(const std::string& path, const MeshLoadOptions& options);

/// Whether every edge is shared by exactly two triangles that traverse it in opposite directions.
bool is_closed_and_oriented(const std::vector<Eigen::Vector3i>& triangles);

}  // namespace c3to::mesh_field
