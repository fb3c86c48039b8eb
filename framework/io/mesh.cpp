// Triangle meshes through Assimp, and surface sampling for building maps from meshes.

#include "c3to/error.hpp"
#include "c3to/io.hpp"
#include "text_scan.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

namespace c3to::io {
namespace {

/// A vertex line of a text mesh file.
struct VertexLine {
  std::size_t line = 0;
  std::size_t index = 0;  ///< 1-based among the file's vertices, as OBJ's faces count them
  std::string text;
};

/// The first vertex of an OBJ, ASCII STL or OFF file with a coordinate that is not a finite
/// number, so that the message points at the line a user can fix: Assimp's own numbering (OBJ
/// vertices copied per face corner) means nothing in the file. Nothing for other formats.
std::optional<VertexLine> find_non_finite_vertex_line(const std::string& path) {
  const std::string ext = format_extension(path);
  if (ext != ".obj" && ext != ".stl" && ext != ".off") return std::nullopt;
  const std::string bytes = read_file_bytes(path);
  detail::LineReader lines(bytes);
  std::vector<std::string_view> t;
  std::string_view line;
  std::size_t index = 0;
  // OFF: the header keyword, then the counts (on the same line or the next), then the vertices.
  bool off_keyword = false;
  std::uint64_t off_vertices = 0;
  bool off_counts = false;
  while (lines.next(line)) {
    detail::split(line, false, t);
    if (t.empty() || t[0].front() == '#') continue;
    std::size_t first = 1;
    if (ext == ".obj" && t[0] != "v") continue;
    if (ext == ".stl" && t[0] != "vertex") continue;
    if (ext == ".off") {
      if (!off_keyword) {
        off_keyword = true;
        if (t.size() >= 2 && t[0].find("OFF") != std::string_view::npos) {
          off_counts = detail::parse_uint64(t[1], off_vertices);
        }
        continue;
      }
      if (!off_counts) {
        off_counts = detail::parse_uint64(t[0], off_vertices);
        continue;
      }
      if (index == off_vertices) return std::nullopt;
      first = 0;
    }
    ++index;
    for (std::size_t k = first; k < first + 3 && k < t.size(); ++k) {
      const std::string token(t[k]);
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end != token.c_str() && !std::isfinite(v)) {
        return VertexLine{lines.line_number(), index, std::string(detail::trim(line))};
      }
    }
  }
  return std::nullopt;
}

/// A mesh with a NaN or infinite vertex is corrupt: its bounds, areas and samples are
/// meaningless, so it is refused rather than read.
void check_vertices_finite(const std::string& path, const aiScene& scene) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& part = *scene.mMeshes[m];
    for (unsigned v = 0; v < part.mNumVertices; ++v) {
      const aiVector3D& p = part.mVertices[v];
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) continue;
      const std::string why = "; a mesh with a non-finite vertex is corrupt";
      if (const std::optional<VertexLine> at = find_non_finite_vertex_line(path)) {
        throw Error(detail::at_line(path, at->line) + ": vertex " + std::to_string(at->index) +
                    ": expected finite coordinates x y z, got " + detail::quoted(at->text) + why);
      }
      char text[160];
      std::snprintf(text, sizeof(text), "(%g %g %g)", p.x, p.y, p.z);
      throw Error(path + ": vertex " + std::to_string(v + 1) + " of mesh " + std::to_string(m + 1) + " of " +
                  std::to_string(scene.mNumMeshes) + ": expected finite coordinates x y z, got " + text + why);
    }
  }
}

}  // namespace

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
  // Assimp's PLY loader can spin for minutes on a malformed header; the project's own PLY reader
  // checks the whole file (header, vertices and face lists) first and names what is wrong.
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  if (extension == ".ply") read_point_cloud(path);
  Assimp::Importer importer;
  // Keep COLLADA's Z_UP models as authored: robot and building models are Z-up like the world,
  // while Assimp would otherwise turn them to its Y-up convention.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices);
  if (scene == nullptr) throw Error(path + ": cannot read mesh: " + importer.GetErrorString());
  check_vertices_finite(path, *scene);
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
