// The changes of a voxel ESDF map for a mirror of it (VoxelEsdfMap::export_changes and
// apply_changes). The payload, inside the envelope of c3to/field_changes.hpp (little-endian):
//
//   uint32   block size B (voxels per side)
//   float64  voxel size, metres
//   float64  ESDF cap (esdf_max_distance), metres
//   uint64   number of blocks N
//   N times: int32[3] block key, B^3 x float32 signed distance, B^3 x uint8 observed (0 or 1)
//
// The blocks sent are the snapshot copies of those republished since the base revision: what a
// snapshot of the exporter reads, so the mirror serves them as they are. Applying is a copy; the
// ESDF's waves ran once, in the exporter. Five bytes a voxel, against the TSDF's and ESDF's 24.

#include "voxel_esdf_map.hpp"

#include <c3to/error.hpp>
#include <c3to/field_changes.hpp>

#include <cmath>
#include <cstring>
#include <unordered_set>

namespace c3to::voxel {

namespace {

constexpr const char* kClass = "voxel_esdf_field";
constexpr std::uint32_t kFormatVersion = 1;

struct IncomingBlock {
  Index3 key;
  std::shared_ptr<SnapshotBlock> block;
};

}  // namespace

FieldChanges VoxelEsdfMap::export_changes(std::uint64_t since) const {
  refuse_on_mirror("exporting changes");
  if (since > revision_) {
    throw Error(std::string(kClass) + ": changes since revision " + std::to_string(since) +
                " asked for, the map is at revision " + std::to_string(revision_));
  }
  FieldChanges out;
  out.base = since;
  out.revision = revision_;
  if (since == revision_) return out;  // nothing changed
  std::vector<const Block*> blocks;
  grid_.for_each_block([&](const Block* b) {
    if (since == 0 || b->published_revision > since) blocks.push_back(b);
  });
  const std::size_t voxels = static_cast<std::size_t>(grid_.voxels_per_block());
  ByteWriter w;
  w.reserve(32 + blocks.size() * (12 + voxels * (sizeof(float) + 1)));
  w.put(static_cast<std::uint32_t>(grid_.block_size()));
  w.put(grid_.voxel_size());
  w.put(config_.esdf_max_distance);
  w.put(static_cast<std::uint64_t>(blocks.size()));
  for (const Block* b : blocks) {
    for (int a = 0; a < 3; ++a) w.put(static_cast<std::int32_t>(b->key[a]));
    w.put_bytes(b->published->distance.data(), voxels * sizeof(float));
    w.put_bytes(b->published->observed.data(), voxels);
  }
  out.bytes = wrap_changes(ChangeHeader{kClass, kFormatVersion, since, revision_}, w.bytes());
  return out;
}

std::uint64_t VoxelEsdfMap::apply_changes(const std::uint8_t* data, std::size_t size) {
  UnwrappedChanges in = unwrap_changes(data, size, kClass, kFormatVersion);
  check_change_base(in.header, mirror_ ? held_revision_ : 0);
  ByteReader& r = in.payload;
  const auto block_size = r.get<std::uint32_t>("the block size");
  const auto voxel_size = r.get<double>("the voxel size");
  const auto cap = r.get<double>("the ESDF cap");
  if (static_cast<int>(block_size) != grid_.block_size() || voxel_size != grid_.voxel_size() ||
      cap != config_.esdf_max_distance) {
    throw Error(r.what() + ": they come from a map of " + std::to_string(voxel_size) + " m voxels, blocks of " +
                std::to_string(block_size) + "^3 and an ESDF cap of " + std::to_string(cap) + " m; this map has " +
                std::to_string(grid_.voxel_size()) + " m, " + std::to_string(grid_.block_size()) + "^3, " +
                std::to_string(config_.esdf_max_distance) +
                " m (both ends need the same voxel_size, block_size and esdf_max_distance)");
  }
  const auto count = r.get<std::uint64_t>("the number of blocks");
  const std::size_t voxels = static_cast<std::size_t>(grid_.voxels_per_block());
  const std::size_t block_bytes = 3 * sizeof(std::int32_t) + voxels * (sizeof(float) + 1);
  if (count > r.remaining() / block_bytes || count * block_bytes != r.remaining()) {
    throw Error(r.what() + ": " + (count * block_bytes > r.remaining() ? "truncated" : "trailing bytes") +
                ": the payload announces " + std::to_string(count) + " blocks (" + std::to_string(count * block_bytes) +
                " bytes), " + std::to_string(r.remaining()) + " bytes follow");
  }
  // Everything is read and checked before the map changes.
  std::vector<IncomingBlock> incoming(static_cast<std::size_t>(count));
  std::unordered_set<std::uint64_t> keys;
  for (std::uint64_t k = 0; k < count; ++k) {
    IncomingBlock& b = incoming[static_cast<std::size_t>(k)];
    for (int a = 0; a < 3; ++a) b.key[a] = r.get<std::int32_t>("a block key");
    const std::string which = "block " + std::to_string(k);
    if (b.key.cwiseAbs().maxCoeff() > kMaxVoxelCoord / grid_.block_size()) {
      throw Error(r.what() + ": corrupt: " + which + " lies outside the map's range");
    }
    if (!keys.insert(pack_key(b.key)).second) throw Error(r.what() + ": corrupt: " + which + " appears twice");
    b.block = std::make_shared<SnapshotBlock>();
    b.block->distance.resize(voxels);
    b.block->observed.resize(voxels);
    std::memcpy(b.block->distance.data(), r.take(voxels * sizeof(float), "a block's distances"), voxels * sizeof(float));
    std::memcpy(b.block->observed.data(), r.take(voxels, "a block's observed flags"), voxels);
    for (std::size_t i = 0; i < voxels; ++i) {
      if (!std::isfinite(b.block->distance[i]) || b.block->observed[i] > 1) {
        throw Error(r.what() + ": corrupt: a non-finite distance or an observed flag other than 0 or 1 in " + which);
      }
    }
  }
  r.expect_end();

  if (in.header.base == 0) {
    // A full export replaces the map; the map becomes a mirror.
    replace_grid(VoxelGrid(grid_.voxel_size(), grid_.block_size()));
    mirror_ = true;
  }
  for (IncomingBlock& b : incoming) {
    published_[pack_key(b.key)] = std::move(b.block);
    extend(b.key);
  }
  held_revision_ = in.header.revision;
  make_snapshot(revision_ + 1);
  return held_revision_;
}

}  // namespace c3to::voxel
