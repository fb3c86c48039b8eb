// Triangle meshes through Assimp, and surface sampling for building maps from meshes.

#include "c3to/error.hpp"
#include "c3to/io.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cmath>

namespace c3to::io {

Aabb TriangleMesh::bounds() const {
  Aabb box;
  for (const Eigen::Vector3i& t : triangles)
    for (int corner = 0; corner < 3; ++corner) box.extend(vertices[static_cast<std::size_t>(t[corner])]);
  return box;
}

std::size_t TriangleMesh::degenerate_triangles() const {
  std::size_t count = 0;
  for (const Eigen::Vector3i& t : triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++count;
      continue;
    }
    const Vec3 &a = vertices[static_cast<std::size_t>(t[0])], &b = vertices[static_cast<std::size_t>(t[1])],
               &c = vertices[static_cast<std::size_t>(t[2])];
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (!((b - a).cross(c - a).norm() > 1e-12 * longest)) ++count;
  }
  return count;
}

std::size_t TriangleMesh::unused_vertices() const {
  std::vector<bool> used(vertices.size(), false);
  for (const Eigen::Vector3i& t : triangles)
    for (int corner = 0; corner < 3; ++corner) used[static_cast<std::size_t>(t[corner])] = true;
  return static_cast<std::size_t>(std::count(used.begin(), used.end(), false));
}

TriangleMesh read_mesh(const std::string& path) {
  read_file_bytes(path);  // a missing file gets the same message as every other reader
  Assimp::Importer importer;
  // Keep COLLADA's Z_UP models as authored: robot and building models are Z-up like the world,
  // while Assimp would otherwise turn them to its Y-up convention.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices);
  if (scene == nullptr) throw Error(path + ": cannot read mesh: " + importer.GetErrorString());
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      mesh.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines of a scene are not surfaces
      mesh.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                  base + static_cast<int>(face.mIndices[2]));
    }
  }
  if (mesh.triangles.empty()) {
    throw Error(path + ": the mesh has no triangles (" + std::to_string(scene->mNumMeshes) + " meshes, " +
                std::to_string(mesh.vertices.size()) + " vertices)");
  }
  return mesh;
}

PointCloud sample_mesh_surface(const TriangleMesh& mesh, double spacing) {
  if (!(spacing > 0.0)) throw Error("sample_mesh_surface: spacing must be > 0");
  constexpr double kMaxPoints = 5e8;
  double estimate = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const double n = std::ceil(std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()}) / spacing);
    estimate += (n + 1) * (n + 2) / 2;
  }
  if (estimate > kMaxPoints) {
    throw Error("sample_mesh_surface: spacing " + std::to_string(spacing) + " m would make " +
                std::to_string(estimate) + " points; use a coarser resolution");
  }
  PointCloud cloud;
  cloud.points.reserve(static_cast<std::size_t>(estimate));
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    // A barycentric grid with n steps per edge: neighbours are at most (longest edge / n) apart.
    const int n = std::max(1, static_cast<int>(std::ceil(std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()}) / spacing)));
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        cloud.points.push_back(a + (double(i) / n) * (b - a) + (double(j) / n) * (c - a));
      }
    }
  }
  return cloud;
}

}  // namespace c3to::io
