// `c3to info FILE`: what a map, model, cloud, mesh or path file holds. Paths, clouds and meshes
// are c3to's own io formats; every other extension goes to the plugins' file inspectors
// (c3to/file_inspector.hpp), so that a map is read by the backend that owns its format.

#include "commands.hpp"

#include "c3to/error.hpp"
#include "c3to/file_inspector.hpp"
#include "c3to/io.hpp"
#include "c3to/builtin.hpp"
#include "c3to/plugin_registry.hpp"

#include <algorithm>
#include <iostream>

namespace c3to::app {
namespace {

void print_box(const Aabb& b) {
  std::cout << "  bounds  [" << b.min.transpose() << "] .. [" << b.max.transpose() << "]  (size " << b.size().transpose()
            << ")\n";
}

void print_mesh(const std::string& path, const io::TriangleMesh& m) {
  std::cout << path << ": mesh\n  vertices " << m.vertices.size() << " (" << m.unused_vertices()
            << " used by no triangle), triangles " << m.triangles.size() << " (" << m.degenerate_triangles()
            << " degenerate)\n";
  print_box(m.bounds());
}

bool is_cloud_extension(const std::string& ext) {
  return ext == ".pcd" || ext == ".xyz" || ext == ".txt" || ext == ".dat" || ext == ".asc" || ext == ".pts" || ext == ".ply";
}

bool is_mesh_extension(const std::string& ext) {
  return ext == ".obj" || ext == ".stl" || ext == ".dae" || ext == ".off" || ext == ".fbx" || ext == ".3ds" ||
         ext == ".gltf" || ext == ".glb";
}

/// The plugins' file inspector for `ext`, or null; `known` collects every inspector's extensions.
std::unique_ptr<FileInspector> find_inspector(const PluginRegistry& registry, const std::string& ext,
                                              std::vector<std::string>& known) {
  for (const std::string& name : registry.names_of_kind(InterfaceKind<FileInspector>::value)) {
    auto inspector = registry.create<FileInspector>(name, Params{});
    const std::vector<std::string> extensions = inspector->extensions();
    if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end()) return inspector;
    known.insert(known.end(), extensions.begin(), extensions.end());
  }
  return nullptr;
}

void info_by_plugin(const std::string& path, const std::string& ext, const GlobalOptions& global) {
  PluginRegistry registry;
  open_plugins(registry, global.plugin_paths);
  std::vector<std::string> known;
  const std::unique_ptr<FileInspector> inspector = find_inspector(registry, ext, known);
  if (!inspector) {
    // Assimp reads many more mesh formats than the common ones listed.
    try {
      print_mesh(path, io::read_mesh(path));
      return;
    } catch (const Error& e) {
      std::string list = ".csv .yaml (paths), .pcd .ply .xyz .txt .dat .asc .pts (clouds), .obj .stl .dae .off .fbx "
                         ".3ds .gltf .glb and Assimp's other meshes;";
      for (const std::string& x : known) list += " " + x;
      throw Error(path + ": no reader for the extension '" + ext + "' (c3to info reads " + list +
                  " from the plugins); as a mesh: " + e.what());
    }
  }
  const FileInfo info = inspector->inspect(path);
  std::cout << path << ": " << info.format << "\n";
  for (const FileFact& fact : info.facts) std::cout << "  " << fact.name << "  " << fact.value << "\n";
  if (!info.bounds.empty()) print_box(info.bounds);
}

int run_info(const std::string& path, const GlobalOptions& global) {
  const std::string ext = io::format_extension(path);
  if (ext == ".csv" || ext == ".yaml" || ext == ".yml") {
    const GlobalPath p = io::read_global_path(path);
    Aabb box;
    double length = 0.0;
    for (std::size_t i = 0; i < p.waypoints.size(); ++i) {
      box.extend(p.waypoints[i]);
      if (i > 0) length += (p.waypoints[i] - p.waypoints[i - 1]).norm();
    }
    std::cout << path << ": global path\n  waypoints " << p.waypoints.size() << ", length " << length << " m\n";
    print_box(box);
  } else if (is_cloud_extension(ext)) {
    // A PLY mesh is read for its vertices. A PLY that the project's reader refuses is not handed
    // to Assimp's PLY loader: on malformed headers it can spin for minutes.
    const PointCloud c = io::read_point_cloud(path);
    Aabb box;
    std::size_t finite = 0;
    for (const Vec3& p : c.points)
      if (p.allFinite()) box.extend(p), ++finite;
    // A cloud without a finite point has no bounds, and c3to map refuses it: it is bad input
    // here too, said the same way for an empty file and for one of NaN only.
    if (finite == 0) {
      const std::string n = std::to_string(c.size());
      throw Error(path + ": the point cloud holds no finite point (" + n + " points read" +
                  (c.empty() ? "" : ", " + n + " non-finite dropped") + "); c3to map refuses it");
    }
    std::cout << path << ": point cloud\n  points " << c.size() << " (" << c.size() - finite << " non-finite), "
              << (c.intensities.empty() ? "no intensity" : "with intensity") << "\n";
    print_box(box);
  } else if (is_mesh_extension(ext)) {
    print_mesh(path, io::read_mesh(path));
  } else {
    info_by_plugin(path, ext, global);
  }
  return kOk;
}

}  // namespace

Command add_info_command(CLI::App& app, const GlobalOptions& options) {
  auto* cmd = app.add_subcommand("info", "Print what a map, model, point cloud, mesh or path file holds");
  auto path = std::make_shared<std::string>();
  cmd->add_option("file", *path,
                  "a map or model read by its plugin (.bt/.ot OctoMap, .c3vox voxel map, .pt SIREN), a point cloud, "
                  "a mesh, or a .csv/.yaml path")
      ->required();
  return [path, &options]() { return run_info(*path, options); };
}

}  // namespace c3to::app
