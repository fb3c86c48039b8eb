#pragma once
// The published, immutable ESDF: a hash map from block key to shared, immutable per-block arrays
// of signed distance and observed flags. Publishing copies only the blocks that changed since
// the previous snapshot (copy-on-write at block granularity); unchanged blocks are shared by
// pointer between consecutive snapshots, so a publish costs O(changed voxels + number of blocks).

#include "config.hpp"
#include "voxel_grid.hpp"

#include <c3to/distance_field.hpp>

#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

namespace c3to::voxel {

struct SnapshotBlock {
  std::vector<float> distance;        ///< signed, metres; meaningful where observed
  std::vector<std::uint8_t> observed; ///< 1 where the TSDF has weight
};

using SnapshotBlocks = std::unordered_map<std::uint64_t, std::shared_ptr<const SnapshotBlock>, KeyHash>;

/// What unobserved voxel centres read: unallocated ones (and points outside the bounds) read
/// `value`; unobserved voxels of allocated blocks read their ESDF distance minus `margin` when
/// `from_esdf` (unknown_space: free), at most `ceiling`, else `value` too.
struct UnknownReading {
  double value = 0.0;
  bool from_esdf = false;
  double margin = 0.0;
  double ceiling = std::numeric_limits<double>::infinity();
};

/// Trilinear interpolation of the voxel-centre ESDF values. A query reads its 8 surrounding
/// voxel centres; corners that are unknown (unobserved or unallocated) read as `UnknownReading`
/// says and make the status kUnknown. The gradient is the exact gradient of this interpolant.
class EsdfSnapshot final : public DistanceField {
 public:
  EsdfSnapshot(SnapshotBlocks blocks, double voxel_size, int block_size, Aabb bounds, UnknownReading unknown,
               std::uint64_t revision, std::string description);

  Aabb bounds() const override { return bounds_; }
  std::uint64_t revision() const override { return revision_; }
  std::string describe() const override { return description_; }
  std::size_t num_blocks() const { return blocks_.size(); }
  /// The voxel-centre value of voxel v (no interpolation); false when unknown.
  bool voxel_value(const Index3& v, float* distance) const;

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override;

 private:
  SnapshotBlocks blocks_;
  double voxel_size_;
  double inv_voxel_;
  int shift_;
  int mask_;
  Aabb bounds_;
  UnknownReading unknown_;
  std::uint64_t revision_;
  std::string description_;
};

/// Builds the published copy of one block from the map state: sign from the TSDF, magnitude
/// from the ESDF (unreached: +-esdf_max_distance).
std::shared_ptr<const SnapshotBlock> make_snapshot_block(const Block& block, double esdf_max_distance);

}  // namespace c3to::voxel
