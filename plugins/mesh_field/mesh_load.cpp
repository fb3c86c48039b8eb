#include "mesh_load.hpp"

#include <c3to/error.hpp>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

namespace c3to::mesh_field {
namespace {

struct PositionHash {
  std::size_t operator()(const Vec3& v) const {
    std::size_t h = 0;
    for (int k = 0; k < 3; ++k) {
      double d = v[k] == 0.0 ? 0.0 : v[k];  // +0 and -0 weld
      std::uint64_t bits;
      std::memcpy(&bits, &d, sizeof bits);
      h ^= std::hash<std::uint64_t>()(bits) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    }
    return h;
  }
};

// Assimp's PLY loader can spin for minutes, allocating, on a malformed header or on counts the
// file cannot hold, so a PLY's header is checked first: known keywords up to end_header, and no
// element count above the file's size in bytes (every element takes at least one).
void check_ply_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(0, std::ios::end);
  const auto size = static_cast<unsigned long long>(in.tellg());
  in.seekg(0);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword, format, name;
    words >> keyword;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (number == 1) {
      if (keyword != "ply") throw Error(where + "not a PLY file (the first line must be 'ply')");
    } else if (keyword == "end_header") {
      return;
    } else if (keyword == "format") {
      words >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian") {
        throw Error(where + "unknown PLY format (expected ascii, binary_little_endian or binary_big_endian)");
      }
    } else if (keyword == "element") {
      unsigned long long count = 0;
      if (!(words >> name >> count) || count > size) {
        throw Error(where + "expected 'element NAME COUNT' with a count the file's " + std::to_string(size) +
                    " bytes can hold");
      }
    } else if (!keyword.empty() && keyword != "property" && keyword != "comment" && keyword != "obj_info") {
      throw Error(where + "unknown PLY header line (expected format, element, property, comment or end_header)");
    }
    if (number > 100000) break;
  }
  throw Error(path + ": PLY header without 'end_header'");
}

}  // namespace

bool is_closed_and_oriented(const std::vector<Eigen::Vector3i>& triangles) {
  // Each directed edge must appear once, and its reverse once.
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      if (++directed[{t[k], t[(k + 1) % 3]}] > 1) return false;
    }
  }
  for (const auto& [edge, count] : directed) {
    if (directed.count({edge.second, edge.first}) == 0) return false;
  }
  return true;
}

LoadedMesh load_mesh(const std::string& path, const MeshLoadOptions& options) {
  if (!std::ifstream(path).good()) throw Error(path + ": cannot open mesh file");
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".ply") check_ply_header(path);
  Assimp::Importer importer;
  // Keep COLLADA's Z_UP models as authored: robot and building models are Z-up like the world,
  // while Assimp would otherwise turn them to its Y-up convention.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices);
  if (scene == nullptr) throw Error(path + ": cannot read mesh: " + importer.GetErrorString());

  LoadedMesh mesh;
  std::unordered_map<Vec3, int, PositionHash> index_of;
  std::size_t faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    std::vector<int> welded(part->mNumVertices);
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& a = part->mVertices[v];
      const Vec3 p(a.x, a.y, a.z);
      if (!p.allFinite()) throw Error(path + ": vertex " + std::to_string(v) + " of mesh " + std::to_string(m) + " is not finite");
      const auto [it, added] = index_of.emplace(p, static_cast<int>(mesh.vertices.size()));
      if (added) mesh.vertices.push_back(options.rotation * (options.scale * p) + options.translation);
      welded[v] = it->second;
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines bound no volume
      const Eigen::Vector3i t(welded[face.mIndices[0]], welded[face.mIndices[1]], welded[face.mIndices[2]]);
      const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
      const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
      // Zero area (repeated or collinear vertices), up to rounding relative to the edge length.
      const bool degenerate = t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
                              (b - a).cross(c - a).norm() <= 1e-12 * longest * longest;
      if (degenerate) {
        if (!options.drop_degenerate) {
          throw Error(path + ": triangle " + std::to_string(faces) + " (mesh " + std::to_string(m) + ", face " +
                      std::to_string(f) + ") is degenerate (zero area); fix the mesh or set drop_degenerate: true");
        }
        ++mesh.dropped_degenerate;
      } else {
        mesh.triangles.push_back(t);
      }
      ++faces;
    }
  }
  if (mesh.triangles.empty()) {
    throw Error(path + ": the mesh has no triangles (" + std::to_string(scene->mNumMeshes) + " meshes, " +
                std::to_string(mesh.vertices.size()) + " vertices, " + std::to_string(faces) + " triangles before dropping)");
  }
  mesh.closed = is_closed_and_oriented(mesh.triangles);
  return mesh;
}

}  // namespace c3to::mesh_field
