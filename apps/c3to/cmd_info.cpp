// `c3to info FILE`: what a map, cloud, mesh or path file holds.

#include "commands.hpp"

#include "c3to/error.hpp"
#include "c3to/io.hpp"

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include <fstream>
#include <iostream>

namespace c3to::app {
namespace {

void print_box(const Aabb& b) {
  std::cout << "  bounds  [" << b.min.transpose() << "] .. [" << b.max.transpose() << "]  (size " << b.size().transpose()
            << ")\n";
}

void info_octree(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open");
  std::unique_ptr<octomap::AbstractOcTree> tree;
  if (io::format_extension(path) == ".bt") {
    auto t = std::make_unique<octomap::OcTree>(0.1);
    if (!t->readBinary(in)) throw Error(path + ": not a readable OctoMap binary file");
    tree = std::move(t);
  } else {
    tree.reset(octomap::AbstractOcTree::read(in));
    if (!tree) throw Error(path + ": not a readable OctoMap file (unknown tree type or corrupt header)");
  }
  double x0, y0, z0, x1, y1, z1;
  tree->getMetricMin(x0, y0, z0);
  tree->getMetricMax(x1, y1, z1);
  std::cout << path << ": OctoMap " << tree->getTreeType() << "\n  resolution " << tree->getResolution() << " m\n  nodes "
            << tree->size() << ", memory " << tree->memoryUsage() / (1024.0 * 1024.0) << " MiB\n";
  if (auto* occ = dynamic_cast<octomap::OcTree*>(tree.get())) {
    std::size_t occupied = 0, free = 0;
    for (auto it = occ->begin_leafs(), end = occ->end_leafs(); it != end; ++it) (occ->isNodeOccupied(*it) ? occupied : free)++;
    std::cout << "  leaves " << occupied + free << " (" << occupied << " occupied, " << free << " free)\n";
  }
  print_box(Aabb{Vec3(x0, y0, z0), Vec3(x1, y1, z1)});
}

}  // namespace

Command add_info_command(CLI::App& app, const GlobalOptions&) {
  auto* cmd = app.add_subcommand("info", "Print what a map, point cloud, mesh or path file holds");
  auto path = std::make_shared<std::string>();
  cmd->add_option("file", *path, ".bt/.ot map, point cloud, mesh, or .csv/.yaml path")->required();
  return [path]() {
    const std::string ext = io::format_extension(*path);
    if (ext == ".bt" || ext == ".ot") {
      info_octree(*path);
    } else if (ext == ".csv" || ext == ".yaml" || ext == ".yml") {
      const GlobalPath p = io::read_global_path(*path);
      Aabb box;
      double length = 0.0;
      for (std::size_t i = 0; i < p.waypoints.size(); ++i) {
        box.extend(p.waypoints[i]);
        if (i > 0) length += (p.waypoints[i] - p.waypoints[i - 1]).norm();
      }
      std::cout << *path << ": global path\n  waypoints " << p.waypoints.size() << ", length " << length << " m\n";
      print_box(box);
    } else if (ext == ".pcd" || ext == ".xyz" || ext == ".txt" || ext == ".dat" || ext == ".asc" || ext == ".pts" ||
               ext == ".ply") {
      PointCloud c;
      try {
        c = io::read_point_cloud(*path);
      } catch (const Error&) {
        if (ext != ".ply") throw;
        c.points.clear();  // a PLY without a point layout may still be a mesh
      }
      if (ext == ".ply" && c.empty()) {
        const io::TriangleMesh m = io::read_mesh(*path);
        std::cout << *path << ": mesh\n  vertices " << m.vertices.size() << ", triangles " << m.triangles.size() << "\n";
        print_box(m.bounds());
        return kOk;
      }
      Aabb box;
      std::size_t finite = 0;
      for (const Vec3& p : c.points)
        if (p.allFinite()) box.extend(p), ++finite;
      std::cout << *path << ": point cloud\n  points " << c.size() << " (" << c.size() - finite << " non-finite), "
                << (c.intensities.empty() ? "no intensity" : "with intensity") << "\n";
      print_box(box);
    } else {
      const io::TriangleMesh m = io::read_mesh(*path);
      std::cout << *path << ": mesh\n  vertices " << m.vertices.size() << ", triangles " << m.triangles.size() << "\n";
      print_box(m.bounds());
    }
    return kOk;
  };
}

}  // namespace c3to::app
