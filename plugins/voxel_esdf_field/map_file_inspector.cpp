#include "map_file_inspector.hpp"

#include <c3to/file_inspector.hpp>

#include "map_file.hpp"

#include <cmath>
#include <cstdio>

namespace c3to::voxel {
namespace {

std::string number(double value, const char* unit = "") {
  char text[64];
  std::snprintf(text, sizeof(text), "%.6g%s", value, unit);
  return text;
}

class MapFileInspector final : public FileInspector {
 public:
  static void declare(ParamSchema&) {}
  explicit MapFileInspector(const Params&) {}

  std::vector<std::string> extensions() const override { return {".c3vox"}; }

  FileInfo inspect(const std::string& path) const override {
    Config config;
    const VoxelGrid grid = read_map_file(path, &config);
    // Observed: weight > 0. Near the surface: observed within half a voxel of the zero crossing.
    std::size_t observed = 0, near_surface = 0, behind = 0;
    Aabb box;
    const double half = 0.5 * grid.voxel_size();
    grid.for_each_block([&](const Block* b) {
      for (int i = 0; i < grid.voxels_per_block(); ++i) {
        const TsdfVoxel& v = b->tsdf[static_cast<std::size_t>(i)];
        if (!(v.weight > 0.0f)) continue;
        ++observed;
        if (std::abs(v.distance) <= half) ++near_surface;
        if (v.distance < 0.0f) ++behind;
        const Vec3 c = grid.centre(grid.voxel_coords(*b, i));
        box.extend(c - Vec3::Constant(half));
        box.extend(c + Vec3::Constant(half));
      }
    });
    const double voxel_bytes = static_cast<double>(sizeof(TsdfVoxel) + sizeof(EsdfVoxel));
    FileInfo info;
    info.format = "c3to voxel map (voxel_esdf_field, format version " + std::to_string(kMapFileVersion) +
                  "; TSDF only, the ESDF is rebuilt on load)";
    info.facts = {{"voxel size", number(config.voxel_size, " m")},
                  {"block size", std::to_string(config.block_size) + " voxels per side"},
                  {"truncation", number(config.truncation_voxels, " voxels") + " (" + number(config.truncation(), " m") + ")"},
                  {"blocks", std::to_string(grid.num_blocks())},
                  {"observed voxels", std::to_string(observed) + " (" + std::to_string(near_surface) +
                                          " within half a voxel of the surface, " + std::to_string(behind) +
                                          " behind it)"},
                  {"memory when loaded",
                   number(grid.num_blocks() * grid.voxels_per_block() * voxel_bytes / (1024.0 * 1024.0), " MiB") +
                       " (TSDF + ESDF voxels)"}};
    info.bounds = box;
    return info;
  }
};

}  // namespace

ClassInfo map_file_inspector_class() {
  return make_class<FileInspector, MapFileInspector>(
      "voxel_esdf_file", "Reads voxel maps (.c3vox) for `c3to info`: voxel size, blocks, observed voxels, bounds");
}

}  // namespace c3to::voxel
