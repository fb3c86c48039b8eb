#pragma once
// The voxel map file (extension .c3vox by convention), little-endian:
//
//   char[8]  magic "C3TOVOXM"
//   uint32   format version (kMapFileVersion)
//   uint32   block size (voxels per side)
//   float64  voxel size, metres
//   float64  truncation, voxels
//   uint64   number of blocks N
//   N times: int32[3] block key, then block_size^3 x {float32 tsdf, float32 weight}
//
// Only the TSDF is stored; the ESDF is recomputed on load. Every read checks the size, so a
// truncated file, trailing bytes, another version or another kind of file is a clear error.

#include "config.hpp"
#include "voxel_grid.hpp"

#include <string>

namespace c3to::voxel {

constexpr std::uint32_t kMapFileVersion = 1;

/// Throws c3to::Error naming `path` when the file cannot be written.
void write_map_file(const std::string& path, const Config& config, const VoxelGrid& grid);
/// Reads the whole file; sets voxel_size, block_size and truncation_voxels of `config` from it.
VoxelGrid read_map_file(const std::string& path, Config* config);

}  // namespace c3to::voxel
