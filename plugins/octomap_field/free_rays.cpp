#include "free_rays.hpp"

#include "octomap_point.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

namespace c3to::octomap_field {
namespace {

/// Per-voxel state of one scan's free rays over the key box they span: a dense array when the
/// box is small enough (a flight's scan at 10 m range: a few million voxels), else a hash map.
/// Hash sets of keys per visit were most of the time of a scan (allocation and rehashing).
class KeyStates {
 public:
  static constexpr std::uint8_t kChecked = 1;  ///< the voxel's state below is known
  static constexpr std::uint8_t kBlocked = 2;  ///< occupied: a ray stops here
  static constexpr std::uint8_t kRayEnd = 4;   ///< a ray ending here was cast (discretize)

  KeyStates(const octomap::OcTreeKey& lo, const octomap::OcTreeKey& hi) {
    for (int a = 0; a < 3; ++a) {
      lo_[a] = lo[a];
      n_[a] = std::uint64_t(hi[a]) - lo[a] + 1;
    }
    const std::uint64_t cells = n_[0] * n_[1] * n_[2];
    if (cells <= kMaxDenseCells) dense_.assign(cells, 0);
  }

  std::uint8_t& at(const octomap::OcTreeKey& k) {
    if (!dense_.empty()) return dense_[(k[0] - lo_[0]) + n_[0] * ((k[1] - lo_[1]) + n_[1] * (k[2] - lo_[2]))];
    return sparse_[(std::uint64_t(k[0]) << 32) | (std::uint64_t(k[1]) << 16) | k[2]];
  }
  bool contains(const octomap::OcTreeKey& k) const {
    for (int a = 0; a < 3; ++a)
      if (k[a] < lo_[a] || std::uint64_t(k[a]) - lo_[a] >= n_[a]) return false;
    return true;
  }

 private:
  static constexpr std::uint64_t kMaxDenseCells = std::uint64_t(1) << 26;  // 64 MiB
  std::uint64_t lo_[3];
  std::uint64_t n_[3];
  std::vector<std::uint8_t> dense_;
  std::unordered_map<std::uint64_t, std::uint8_t> sparse_;
};

}  // namespace

FreeRayCells free_ray_cells(const octomap::OcTree& tree, const PointCloud& ends, const Vec3& origin, double max_range,
                            bool discretize, const octomap::KeySet& scan_free, const octomap::KeySet& scan_occupied) {
  FreeRayCells out;
  octomap::OcTreeKey origin_key;
  if (!tree.coordToKeyChecked(to_octomap(origin), origin_key)) {
    out.rays_ignored = ends.size();
    return out;
  }
  // The rays' ends (cut at max_range) and the key box of the rays.
  const double key_limit = tree.getResolution() * double(1u << tree.getTreeDepth());
  std::vector<Vec3> cut;
  std::vector<octomap::OcTreeKey> end_keys;
  cut.reserve(ends.size());
  end_keys.reserve(ends.size());
  octomap::OcTreeKey lo = origin_key, hi = origin_key;
  for (const Vec3& point : ends.points) {
    const double length = (point - origin).norm();
    if (!point.allFinite() || !(length > 0.0)) {
      ++out.rays_ignored;
      continue;
    }
    const Vec3 end = max_range >= 0.0 && length > max_range ? Vec3(origin + (point - origin) * (max_range / length)) : point;
    octomap::OcTreeKey key;
    // Far beyond, OctoMap's own check would overflow the int it converts the coordinate to.
    if (!(end.cwiseAbs().maxCoeff() <= key_limit) || !tree.coordToKeyChecked(to_octomap(end), key)) {
      ++out.rays_ignored;
      continue;
    }
    cut.push_back(end);
    end_keys.push_back(key);
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], key[a]);
      hi[a] = std::max(hi[a], key[a]);
    }
  }
  out.rays_used = cut.size();
  if (cut.empty()) return out;

  KeyStates states(lo, hi);
  for (const octomap::OcTreeKey& key : scan_occupied)
    if (states.contains(key)) states.at(key) |= KeyStates::kChecked | KeyStates::kBlocked;
  for (const octomap::OcTreeKey& key : scan_free)
    if (states.contains(key)) states.at(key) |= KeyStates::kChecked;  // updated by the returns already
  const float clamped_free = tree.getClampingThresMinLog();
  octomap::KeyRay ray;
  for (std::size_t r = 0; r < cut.size(); ++r) {
    if (discretize) {
      std::uint8_t& end_state = states.at(end_keys[r]);
      if (end_state & KeyStates::kRayEnd) continue;
      end_state |= KeyStates::kRayEnd;
    }
    if (!tree.computeRayKeys(to_octomap(origin), to_octomap(cut[r]), ray)) continue;
    for (const octomap::OcTreeKey& key : ray) {
      std::uint8_t& state = states.at(key);
      if (!(state & KeyStates::kChecked)) {
        state |= KeyStates::kChecked;
        const octomap::OcTreeNode* node = tree.search(key);
        if (node != nullptr && tree.isNodeOccupied(node)) {
          state |= KeyStates::kBlocked;
        } else if (node == nullptr || node->getLogOdds() > clamped_free) {
          out.cells.push_back(key);
        }
      }
      if (state & KeyStates::kBlocked) break;
    }
  }
  return out;
}

}  // namespace c3to::octomap_field
