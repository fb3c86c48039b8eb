#include "octree_inspector.hpp"

#include <c3to/file_inspector.hpp>

#include "octree_io/octree_file.hpp"

#include <cstdio>

namespace c3to::octomap_field {
namespace {

std::string number(double value, const char* unit = "") {
  char text[64];
  std::snprintf(text, sizeof(text), "%.6g%s", value, unit);
  return text;
}

class OctreeInspector final : public FileInspector {
 public:
  static void declare(ParamSchema&) {}
  explicit OctreeInspector(const Params&) {}

  std::vector<std::string> extensions() const override { return {".bt", ".ot"}; }

  FileInfo inspect(const std::string& path) const override {
    const std::unique_ptr<octomap::OcTree> tree = octree_io::load_octree(path);
    std::size_t occupied = 0, free = 0;
    for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
      (tree->isNodeOccupied(*it) ? occupied : free)++;
    }
    FileInfo info;
    const bool binary = path.size() >= 3 && (path.compare(path.size() - 3, 3, ".bt") == 0 ||
                                             path.compare(path.size() - 3, 3, ".BT") == 0);
    info.format = std::string("OctoMap OcTree (") + (binary ? "binary .bt, occupancy only" : ".ot, with probabilities") + ")";
    info.facts = {{"resolution", number(tree->getResolution(), " m")},
                  {"nodes", std::to_string(tree->size())},
                  {"leaves", std::to_string(occupied + free) + " (" + std::to_string(occupied) + " occupied, " +
                                 std::to_string(free) + " free)"},
                  {"memory", number(tree->memoryUsage() / (1024.0 * 1024.0), " MiB")}};
    double x0, y0, z0, x1, y1, z1;
    tree->getMetricMin(x0, y0, z0);
    tree->getMetricMax(x1, y1, z1);
    info.bounds = Aabb{Vec3(x0, y0, z0), Vec3(x1, y1, z1)};
    return info;
  }
};

}  // namespace

ClassInfo octree_inspector_class() {
  return make_class<FileInspector, OctreeInspector>(
      "octomap_file", "Reads OctoMap .bt/.ot files for `c3to info`: resolution, nodes, leaves, bounds");
}

}  // namespace c3to::octomap_field
