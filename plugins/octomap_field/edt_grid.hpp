#pragma once
// The published snapshot of octomap_field: a dense copy of the signed EDT (per cell, cell centres
// on the octree's voxel centres: its distance, a known/unknown flag and its nearest obstacle
// cell). A copy, so that the mapping thread can keep updating the EDT while planners read the
// snapshot.
//
// Outside obstacles a query reads the distance from the point itself to the nearest of the boxes
// of its eight surrounding cells' nearest obstacle cells: exact between the cell centres too.
// Interpolating the centres' distances instead reads half a voxel short in the middle of a
// passage an even number of voxels wide (both middle centres read the distance to their nearer
// side: six free voxels of 0.1 m read 0.25 m where the boxes are 0.30 m away) and over-reads
// diagonally past a corner. Unknown corners blend their margin and ceiling in trilinearly, so the
// field stays continuous at the border of the observed region; a corner with no obstacle within
// the maximum distance offers its saturated value; inside an obstacle voxel the cells' own values
// are interpolated.

#include <c3to/distance_field.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace c3to::octomap_field {

/// What a query returns for unknown cells and for points outside the grid (h = resolution / 2).
enum class UnknownPolicy {
  kOccupied,  ///< unknown cells are obstacles of the signed EDT (<= -h there); outside: -h minus
              ///< the distance to the grid, gradient towards the grid
  kFree,      ///< unknown cells are free in the EDT, less `unknown_margin` (0: their distance to the
              ///< observed obstacles), at most `unknown_max_distance`; outside: the saturated distance
              ///< - unknown_margin (at most unknown_max_distance), zero gradient
  kFixed,     ///< unknown cells and outside points get `unknown_distance`, zero gradient
};

/// The grid's cells are OctoMap voxels: voxel v (on each axis) spans [v, v + 1) * resolution,
/// the lattice of OctoMap's coordToKey(), which floors coordinate / resolution in double.
/// Cells are located with the same double arithmetic (never through OctoMap's float point3d),
/// so that a point on a voxel face gets the status of the voxel OctoMap's search() gives it.
struct EdtGridLayout {
  Eigen::Vector3i first_voxel = Eigen::Vector3i::Zero();  ///< lattice index of cell (0, 0, 0)
  double resolution = 0.1;
  Eigen::Vector3i size = Eigen::Vector3i::Zero();  ///< cells per axis

  /// Centre of cell (0, 0, 0).
  Vec3 first_centre() const { return (first_voxel.cast<double>().array() + 0.5).matrix() * resolution; }

  std::size_t cells() const { return std::size_t(size.x()) * std::size_t(size.y()) * std::size_t(size.z()); }
  std::size_t index(int x, int y, int z) const {
    return std::size_t(x) + std::size_t(size.x()) * (std::size_t(y) + std::size_t(size.y()) * std::size_t(z));
  }
  /// The box the cells cover (from the first cell's lower face to the last cell's upper face).
  Aabb bounds() const;
};

/// The obstacle cell nearest to a cell's centre (DynamicEDT3D's closest obstacle), as an offset in
/// cells from that cell; none where no obstacle lies within the EDT's maximum distance.
struct NearestObstacle {
  static constexpr std::int16_t kNone = std::numeric_limits<std::int16_t>::min();
  std::int16_t dx = kNone, dy = 0, dz = 0;
  bool valid() const { return dx != kNone; }
};

class EdtGrid final : public DistanceField {
 public:
  /// `saturated_distance`: what a free cell far from every obstacle reads (max_distance less the
  /// free cells' offset: half a voxel at the map's resolution). `unknown_max_distance`: under
  /// kFree, the most an unknown cell reads (infinity: no ceiling). `nearest` has one entry per
  /// cell (or none: queries then interpolate the cells' distances everywhere).
  EdtGrid(EdtGridLayout layout, std::vector<float> distance, std::vector<std::uint8_t> known,
          std::vector<NearestObstacle> nearest, UnknownPolicy policy,
          double unknown_distance, double unknown_margin, double unknown_max_distance, double saturated_distance,
          std::uint64_t revision, std::string description);

  Aabb bounds() const override { return bounds_; }
  std::uint64_t revision() const override { return revision_; }
  std::string describe() const override { return description_; }
  std::size_t memory_bytes() const {
    return distance_.size() * sizeof(float) + known_.size() + nearest_.size() * sizeof(NearestObstacle);
  }

 protected:
  void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const override;

 private:
  /// The value (and gradient) of a point outside the grid or not finite, by the policy.
  double outside_distance(const Vec3& p, Vec3* gradient) const;
  /// The distance from p to the nearest of the boxes of the corner cells' nearest obstacles (a
  /// corner without one within the maximum distance offers its saturated value), and its gradient.
  double distance_to_corner_obstacles(const Vec3& p, const std::size_t (&corner)[8], const Eigen::Vector3i (&cell)[8],
                                      Vec3* gradient) const;

  EdtGridLayout layout_;
  Aabb bounds_;
  std::vector<float> distance_;
  std::vector<std::uint8_t> known_;
  std::vector<NearestObstacle> nearest_;
  UnknownPolicy policy_;
  double unknown_distance_;
  double unknown_margin_;
  double unknown_max_distance_;
  double saturated_distance_;
  std::uint64_t revision_;
  std::string description_;
};

}  // namespace c3to::octomap_field
