#include "map_file.hpp"

#include <c3to/error.hpp>

#include <cmath>
#include <cstring>
#include <fstream>

namespace c3to::voxel {

namespace {

constexpr char kMagic[8] = {'C', '3', 'T', 'O', 'V', 'O', 'X', 'M'};
constexpr std::size_t kHeaderBytes = 8 + 4 + 4 + 8 + 8 + 8;

template <class T>
void put(std::ofstream& out, const T& value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

template <class T>
T get(const char*& p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  p += sizeof(T);
  return value;
}

}  // namespace

void write_map_file(const std::string& path, const Config& config, const VoxelGrid& grid) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(path + ": cannot open the voxel map file for writing");
  out.write(kMagic, sizeof(kMagic));
  put(out, kMapFileVersion);
  put(out, static_cast<std::uint32_t>(grid.block_size()));
  put(out, grid.voxel_size());
  put(out, config.truncation_voxels);
  put(out, static_cast<std::uint64_t>(grid.num_blocks()));
  grid.for_each_block([&](const Block* b) {
    for (int a = 0; a < 3; ++a) put(out, static_cast<std::int32_t>(b->key[a]));
    out.write(reinterpret_cast<const char*>(b->tsdf.data()),
              static_cast<std::streamsize>(b->tsdf.size() * sizeof(TsdfVoxel)));
  });
  out.flush();
  if (!out) throw Error(path + ": writing the voxel map file failed");
}

VoxelGrid read_map_file(const std::string& path, Config* config) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error(path + ": cannot open the voxel map file");
  const auto size = static_cast<std::size_t>(in.tellg());
  in.seekg(0);
  if (size < kHeaderBytes) {
    throw Error(path + ": truncated voxel map file: " + std::to_string(size) + " bytes, the header alone is " +
                std::to_string(kHeaderBytes));
  }
  std::vector<char> data(size);
  in.read(data.data(), static_cast<std::streamsize>(size));
  if (!in) throw Error(path + ": reading the voxel map file failed");
  const char* p = data.data();
  if (std::memcmp(p, kMagic, sizeof(kMagic)) != 0) {
    throw Error(path + ": not a c3to voxel map file (expected the magic bytes 'C3TOVOXM')");
  }
  p += sizeof(kMagic);
  const auto version = get<std::uint32_t>(p);
  if (version != kMapFileVersion) {
    throw Error(path + ": voxel map file version " + std::to_string(version) + ", this build reads version " +
                std::to_string(kMapFileVersion));
  }
  const auto block_size = get<std::uint32_t>(p);
  const auto voxel_size = get<double>(p);
  const auto truncation = get<double>(p);
  const auto count = get<std::uint64_t>(p);
  if (!(block_size == 4 || block_size == 8 || block_size == 16) || !(voxel_size > 0.0) || !std::isfinite(voxel_size) ||
      !(truncation > 0.0) || !std::isfinite(truncation)) {
    throw Error(path + ": corrupt voxel map header (block size " + std::to_string(block_size) + ", voxel size " +
                std::to_string(voxel_size) + ", truncation " + std::to_string(truncation) + ")");
  }
  const std::size_t voxels = static_cast<std::size_t>(block_size) * block_size * block_size;
  const std::size_t block_bytes = 3 * sizeof(std::int32_t) + voxels * sizeof(TsdfVoxel);
  const std::size_t payload = size - kHeaderBytes;
  if (count > payload / block_bytes || payload != count * block_bytes) {
    if (payload < count * block_bytes || count > payload / block_bytes) {
      throw Error(path + ": truncated voxel map file: the header announces " + std::to_string(count) +
                  " blocks, the file holds " + std::to_string(payload / block_bytes));
    }
    throw Error(path + ": voxel map file has " + std::to_string(payload - count * block_bytes) +
                " unexpected bytes after its " + std::to_string(count) + " blocks");
  }
  config->voxel_size = voxel_size;
  config->block_size = static_cast<int>(block_size);
  config->truncation_voxels = truncation;
  VoxelGrid grid(voxel_size, static_cast<int>(block_size));
  for (std::uint64_t k = 0; k < count; ++k) {
    Index3 key;
    for (int a = 0; a < 3; ++a) key[a] = get<std::int32_t>(p);
    if (key.cwiseAbs().maxCoeff() * static_cast<int>(block_size) > kMaxVoxelCoord) {
      throw Error(path + ": corrupt voxel map file: block " + std::to_string(k) + " lies outside the map's range");
    }
    bool created = false;
    Block* b = grid.get_or_create(key, &created);
    if (!created) throw Error(path + ": corrupt voxel map file: block " + std::to_string(k) + " appears twice");
    std::memcpy(b->tsdf.data(), p, voxels * sizeof(TsdfVoxel));
    p += voxels * sizeof(TsdfVoxel);
    for (const TsdfVoxel& t : b->tsdf) {
      if (!std::isfinite(t.distance) || !std::isfinite(t.weight) || t.weight < 0.0f) {
        throw Error(path + ": corrupt voxel map file: non-finite or negative values in block " + std::to_string(k));
      }
    }
  }
  return grid;
}

}  // namespace c3to::voxel
