// The changes of a voxel ESDF map for a mirror of it (VoxelEsdfMap::export_changes and
// apply_changes). The payload, inside the envelope of c3to/field_changes.hpp (little-endian):
//
//   uint32   block size B (voxels per side)
//   float64  voxel size, metres
//   float64  truncation, voxels
//   uint64   number of blocks N
//   N times: int32[3] block key, B^3 x {float32 tsdf, float32 weight}, B^3 x int8[3] surface site
//            (the voxel's own surface point offset, EsdfVoxel::own; own[0] -128: no site)
//
// The blocks sent are those created, or whose observed or inside voxels (what a snapshot reads of
// the TSDF) or surface sites changed since the base revision: a scan that only adds weight to
// what the map holds sends nothing. The receiver recomputes the ESDF from the sites with the
// insert and delete waves integrate() runs (incrementally: only where a site changed), so its
// snapshots read what the exporter's read without the ESDF itself (16 bytes a voxel) being
// sent; its TSDF values lag where only their magnitude or weight changed (they are exact in
// every block it received, and its sign and observed voxels are exact everywhere).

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

// One block of a payload, pointing into it.
struct IncomingBlock {
  Index3 key;
  const std::uint8_t* tsdf;
  const std::uint8_t* sites;
};

}  // namespace

FieldChanges VoxelEsdfMap::export_changes(std::uint64_t since) const {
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
    if (since == 0 || b->changed_revision > since) blocks.push_back(b);
  });
  const std::size_t voxels = static_cast<std::size_t>(grid_.voxels_per_block());
  ByteWriter w;
  w.reserve(32 + blocks.size() * (12 + voxels * (sizeof(TsdfVoxel) + 3)));
  w.put(static_cast<std::uint32_t>(grid_.block_size()));
  w.put(grid_.voxel_size());
  w.put(config_.truncation_voxels);
  w.put(static_cast<std::uint64_t>(blocks.size()));
  std::vector<std::int8_t> sites(3 * voxels);
  for (const Block* b : blocks) {
    for (int a = 0; a < 3; ++a) w.put(static_cast<std::int32_t>(b->key[a]));
    w.put_bytes(b->tsdf.data(), voxels * sizeof(TsdfVoxel));
    for (std::size_t i = 0; i < voxels; ++i) {
      const EsdfVoxel& e = b->esdf[i];
      for (int a = 0; a < 3; ++a) sites[3 * i + a] = e.is_site() ? e.own[a] : (a == 0 ? kNotSite : 0);
    }
    w.put_bytes(sites.data(), sites.size());
  }
  out.bytes = wrap_changes(ChangeHeader{kClass, kFormatVersion, since, revision_}, w.bytes());
  return out;
}

std::uint64_t VoxelEsdfMap::apply_changes(const std::uint8_t* data, std::size_t size) {
  UnwrappedChanges in = unwrap_changes(data, size, kClass, kFormatVersion);
  check_change_base(in.header, held_revision_);
  ByteReader& r = in.payload;
  const auto block_size = r.get<std::uint32_t>("the block size");
  const auto voxel_size = r.get<double>("the voxel size");
  const auto truncation = r.get<double>("the truncation");
  if (static_cast<int>(block_size) != grid_.block_size() || voxel_size != grid_.voxel_size() ||
      truncation != config_.truncation_voxels) {
    throw Error(r.what() + ": they come from a map of " + std::to_string(voxel_size) + " m voxels, blocks of " +
                std::to_string(block_size) + "^3 and a truncation of " + std::to_string(truncation) +
                " voxels; this map has " + std::to_string(grid_.voxel_size()) + " m, " +
                std::to_string(grid_.block_size()) + "^3, " + std::to_string(config_.truncation_voxels) +
                " (both ends need the same voxel_size, block_size and truncation_voxels)");
  }
  const auto count = r.get<std::uint64_t>("the number of blocks");
  const std::size_t voxels = static_cast<std::size_t>(grid_.voxels_per_block());
  const std::size_t block_bytes = 3 * sizeof(std::int32_t) + voxels * (sizeof(TsdfVoxel) + 3);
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
    if (b.key.cwiseAbs().maxCoeff() > kMaxVoxelCoord / grid_.block_size()) {
      throw Error(r.what() + ": corrupt: block " + std::to_string(k) + " lies outside the map's range");
    }
    if (!keys.insert(pack_key(b.key)).second) {
      throw Error(r.what() + ": corrupt: block " + std::to_string(k) + " appears twice");
    }
    b.tsdf = r.take(voxels * sizeof(TsdfVoxel), "a block's TSDF");
    for (std::size_t i = 0; i < voxels; ++i) {
      TsdfVoxel t;
      std::memcpy(&t, b.tsdf + i * sizeof(TsdfVoxel), sizeof(t));
      if (!std::isfinite(t.distance) || !std::isfinite(t.weight) || t.weight < 0.0f) {
        throw Error(r.what() + ": corrupt: non-finite or negative TSDF values in block " + std::to_string(k));
      }
    }
    b.sites = r.take(3 * voxels, "a block's surface sites");
  }
  r.expect_end();

  if (in.header.base == 0) {
    // A full export replaces the map.
    grid_ = VoxelGrid(grid_.voxel_size(), grid_.block_size());
    tsdf_ = std::make_unique<TsdfIntegrator>(config_, grid_);
    esdf_ = std::make_unique<EsdfUpdater>(config_, grid_);
    published_.clear();
  }
  std::vector<Block*> created;
  for (const IncomingBlock& in_block : incoming) {
    bool is_new = false;
    Block* b = grid_.get_or_create(in_block.key, &is_new);
    if (is_new) created.push_back(b);
    std::memcpy(b->tsdf.data(), in_block.tsdf, voxels * sizeof(TsdfVoxel));
    b->dirty = true;
    b->map_changed = true;
  }
  for (std::size_t k = 0; k < incoming.size(); ++k) {
    Block* b = grid_.find(incoming[k].key);
    const auto* sites = reinterpret_cast<const std::int8_t*>(incoming[k].sites);
    for (std::size_t i = 0; i < voxels; ++i) esdf_->set_own(b, static_cast<int>(i), sites + 3 * i);
  }
  esdf_->update_mirrored(created);
  publish();
  held_revision_ = in.header.revision;
  return held_revision_;
}

}  // namespace c3to::voxel
