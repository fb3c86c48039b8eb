// Loading ground truths from files: world YAML, meshes (through io::read_mesh) and OctoMaps.

#include "c3to/error.hpp"
#include "c3to/ground_truth.hpp"
#include "c3to/io.hpp"

#include "octree_io/octree_file.hpp"

#include <cmath>
#include <fstream>
#include <memory>

namespace c3to {
namespace {

void require_readable(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the ground-truth file");
}

}  // namespace

GroundTruthPtr load_mesh_ground_truth(const std::string& path, const MeshPlacement& placement) {
  if (!(placement.scale > 0.0) || !std::isfinite(placement.scale)) {
    throw Error(path + ": mesh scale must be a finite number > 0, got " + std::to_string(placement.scale));
  }
  if (!placement.transform.matrix().allFinite()) throw Error(path + ": the mesh transform is not finite");
  io::TriangleMesh mesh = io::read_mesh(path);
  for (Vec3& v : mesh.vertices) v = placement.transform * (placement.scale * v);
  return std::make_shared<MeshGroundTruth>(mesh, path);
}

GroundTruthPtr load_octomap_ground_truth(const std::string& path) {
  require_readable(path);
  const std::unique_ptr<octomap::OcTree> tree = octree_io::load_octree(path);
  std::vector<Aabb> boxes;
  for (auto it = tree->begin_leafs(); it != tree->end_leafs(); ++it) {
    if (!tree->isNodeOccupied(*it)) continue;
    const octomap::point3d c = it.getCoordinate();
    const double s = it.getSize();
    boxes.push_back(Aabb::from_centre(Vec3(c.x(), c.y(), c.z()), Vec3::Constant(s)));
  }
  if (boxes.empty()) throw Error(path + ": the OctoMap has no occupied leaf, so there is no ground truth to fly in");
  return std::make_shared<BoxesGroundTruth>(boxes, path);
}

GroundTruthPtr load_ground_truth(const std::string& path, const MeshPlacement& placement) {
  const std::string ext = io::format_extension(path);
  if (ext == ".yaml" || ext == ".yml") {
    World world = load_world_file(path);
    if (world.primitives().empty()) throw Error(path + ": the world has no primitive");
    return std::make_shared<AnalyticGroundTruth>(std::move(world));
  }
  if (ext == ".bt" || ext == ".ot") return load_octomap_ground_truth(path);
  return load_mesh_ground_truth(path, placement);
}

}  // namespace c3to
