// octomap_field: the classic discrete baseline. An OctoMap OcTree (loaded from .bt / .ot or
// built from clouds) with DynamicEDT3D's incrementally updated Euclidean distance transform;
// queries interpolate the EDT trilinearly, with the exact gradient of the interpolant.
//
// Distances are signed, zero on the faces of obstacle voxels: a free voxel centre reads its EDT
// distance to the nearest obstacle voxel centre minus half a voxel, an obstacle voxel centre
// minus (its distance to the nearest free voxel centre minus half a voxel). The inside distance
// is an exact separable transform of the obstacle cells recomputed at each publish
// (inside_distance.hpp). Both saturate at max_distance - resolution / 2. Unknown space and
// points outside the EDT box follow `unknown_space` (docs/fields.md).
//
// The EDT box is bounds_min/bounds_max, the whole map grown by max_distance, or, with
// rolling_margin > 0, a box that follows the region of interest (set_region_of_interest: a
// flight's local window around the vehicle). The rolling box is computed over the served region
// grown by max_distance plus a cell, and only the served region is published, so its values
// equal those of an EDT over the whole map; its cost grows with the window, not with the map.

#include "edt_grid.hpp"
#include "inside_distance.hpp"
#include "octree_io/octree_file.hpp"
#include "octree_inspector.hpp"

#include <c3to/error.hpp>
#include <c3to/plugin.hpp>

#include <dynamicEDT3D/dynamicEDTOctomap.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>

namespace c3to::octomap_field {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

octomap::point3d to_octomap(const Vec3& v) { return octomap::point3d(float(v.x()), float(v.y()), float(v.z())); }

UnknownPolicy parse_policy(const std::string& s) {
  if (s == "free") return UnknownPolicy::kFree;
  if (s == "fixed") return UnknownPolicy::kFixed;
  return UnknownPolicy::kOccupied;
}

/// Bytes DynamicEDT3D allocates for a grid: one cell record (distance, closest obstacle,
/// squared distance, queue state) and one occupancy flag per cell, plus its row pointers.
std::size_t edt_library_bytes(const Eigen::Vector3i& n) {
  constexpr std::size_t kCellRecord = sizeof(float) + 4 * sizeof(int) + sizeof(char) + sizeof(bool);
  const std::size_t cells = std::size_t(n.x()) * n.y() * n.z();
  const std::size_t rows = std::size_t(n.x()) * n.y();
  return cells * (((kCellRecord + 3) / 4) * 4 + sizeof(bool)) + rows * 2 * sizeof(void*) + n.x() * 2 * sizeof(void*);
}

class OctomapFieldSource final : public FieldSource, public MapUpdater {
 public:
  static void declare(ParamSchema& s) {
    s.path("map_file", "", "OctoMap to load (.bt or .ot); empty starts an empty map at 'resolution'");
    s.real("resolution", 0.1, "voxel size in metres of a new map (a loaded map keeps its own)").range(0.005, 10.0);
    s.vec3("bounds_min", Vec3::Zero(),
           "lower corner of the EDT box; with bounds_max = bounds_min the box follows the map, grown by max_distance");
    s.vec3("bounds_max", Vec3::Zero(), "upper corner of the EDT box");
    s.real("max_distance", 2.0,
           "distances saturate at this minus half a voxel (metres), inside and outside obstacles; a box that follows the "
           "map is grown by this on every side; larger costs more update time")
        .range(0.01, 100.0);
    s.text("unknown_space", "occupied",
           "unobserved voxels: occupied (obstacles of the signed EDT; outside the box: minus half a voxel minus the "
           "distance to the box), free (free in the EDT; outside: the saturation value) or fixed (unknown_distance, zero "
           "gradient, also outside); status unknown or outside either way")
        .one_of({"occupied", "free", "fixed"});
    s.real("unknown_distance", 0.0, "distance reported in unknown space and outside the box when unknown_space is fixed");
    s.real("unknown_margin", 0.0,
           "under unknown_space: free, metres subtracted from unobserved voxels' distance (outside the box too): observed "
           "obstacles are taken to reach this far into unseen space (a pole's top above the LiDAR's rings)")
        .min(0.0);
    s.real("max_range", -1.0, "sensor range in metres for integrate(); rays are cut there and their end not marked; < 0: unlimited");
    s.real("min_range", 0.0, "integrate() drops returns closer than this to the sensor (metres), counted as out of range")
        .range(0.0, 1e6);
    s.real("prob_hit", 0.7, "occupancy probability of a ray end point (OctoMap's default)").range(0.5, 1.0);
    s.real("prob_miss", 0.4, "occupancy probability of a voxel a ray passes (OctoMap's default)").range(0.0, 0.5);
    s.real("clamping_min", 0.1192, "lower occupancy clamping probability (OctoMap's default)").range(0.0, 1.0);
    s.real("clamping_max", 0.971, "upper occupancy clamping probability (OctoMap's default)").range(0.0, 1.0);
    s.real("occupancy_threshold", 0.5, "voxels above this probability are occupied").range(0.0, 1.0);
    s.flag("discretize", false, "merge rays ending in the same voxel before ray casting (faster for dense clouds)");
    s.real("rolling_margin", 0.0,
           "metres; 0: off (the EDT box is bounds_min/bounds_max or the whole map). > 0: the EDT box serves the "
           "region of interest a flight sets (the local window) grown by this on every side, and is rebuilt around "
           "the new region when a region leaves it; no snapshot before the first region; excludes bounds_min/bounds_max")
        .range(0.0, 1000.0);
    s.real("max_edt_memory_mb", 2048.0, "refuse an EDT (and its snapshot copy) needing more memory than this, in MiB").min(1.0);
  }

  explicit OctomapFieldSource(const Params& p)
      : origin_(p.origin()),
        policy_(parse_policy(p.text("unknown_space"))),
        unknown_distance_(p.real("unknown_distance")),
        unknown_margin_(p.real("unknown_margin")),
        max_distance_(p.real("max_distance")),
        max_range_(p.real("max_range")),
        min_range_(p.real("min_range")),
        discretize_(p.flag("discretize")),
        memory_limit_(p.real("max_edt_memory_mb") * 1024.0 * 1024.0),
        rolling_margin_(p.real("rolling_margin")) {
    const auto start = Clock::now();
    if (!p.text("map_file").empty()) {
      tree_ = octree_io::load_octree(p.text("map_file"));
      source_ = p.text("map_file");
    } else {
      tree_ = std::make_unique<octomap::OcTree>(p.real("resolution"));
      source_ = "new map";
    }
    load_ms_ = ms_since(start);
    if (p.real("clamping_min") >= p.real("clamping_max")) throw Error(origin_ + ": clamping_min must be < clamping_max");
    if (!(unknown_margin_ < max_distance_)) {
      throw Error(origin_ + ": 'unknown_margin' must be < max_distance (" + std::to_string(max_distance_) + " m); got " +
                  std::to_string(unknown_margin_));
    }
    tree_->setProbHit(p.real("prob_hit"));
    tree_->setProbMiss(p.real("prob_miss"));
    tree_->setClampingThresMin(p.real("clamping_min"));
    tree_->setClampingThresMax(p.real("clamping_max"));
    tree_->setOccupancyThres(p.real("occupancy_threshold"));
    fixed_bounds_ = Aabb{p.vec3("bounds_min"), p.vec3("bounds_max")};
    if (rolling()) {
      if (fixed_bounds_.min != fixed_bounds_.max) {
        throw Error(origin_ + ": rolling_margin > 0 makes the EDT box follow the region of interest; remove "
                              "bounds_min/bounds_max or set rolling_margin: 0");
      }
      fixed_bounds_ = Aabb{};
      return;  // no EDT until the first region of interest
    }
    if (fixed_bounds_.min == fixed_bounds_.max) {
      fixed_bounds_ = Aabb{};  // follow the map
      if (tree_->size() == 0) return;  // no EDT until the first cloud arrives
      // The same margin as a map built from clouds: obstacles at the map's edge are seen from
      // max_distance away, and a point beyond the margin is truly farther than max_distance.
      rebuild_edt(map_bounds(max_distance_));
    } else {
      if (fixed_bounds_.empty()) throw Error(origin_ + ": bounds_min must be <= bounds_max on every axis");
      rebuild_edt(fixed_bounds_);
    }
  }

  FieldPtr snapshot() const override {
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    return snapshot_;
  }
  MapUpdater* map_updater() override { return this; }

  IntegrationReport integrate(const PointCloud& cloud, const Pose& sensor) override {
    if (std::abs(sensor.orientation.norm() - 1.0) > 1e-6) {
      throw Error("octomap_field: sensor pose orientation is not a unit quaternion (norm " +
                  std::to_string(sensor.orientation.norm()) + ")");
    }
    if (!sensor.position.allFinite()) throw Error("octomap_field: sensor position is not finite");
    const auto start = Clock::now();
    IntegrationReport report;
    octomap::Pointcloud scan;
    scan.reserve(cloud.size());
    for (const Vec3& point : cloud.points) {
      if (!point.allFinite()) {
        ++report.points_rejected_non_finite;
        continue;
      }
      if ((point - sensor.position).norm() < min_range_) {
        ++report.points_rejected_too_close;
        continue;
      }
      if (max_range_ >= 0.0 && (point - sensor.position).norm() > max_range_) ++report.points_rejected_too_far;
      else ++report.points_used;
      scan.push_back(to_octomap(point));
    }
    std::lock_guard<std::mutex> lock(map_mutex_);
    tree_->insertPointCloud(scan, to_octomap(sensor.position), max_range_, false, discretize_);
    if (publishing_ && tree_->size() > 0) refresh_edt();  // an empty map has no box to follow
    report.time_ms = ms_since(start);
    return report;
  }

  void set_publishing(bool on) override {
    std::lock_guard<std::mutex> lock(map_mutex_);
    if (on && !publishing_ && tree_->size() > 0) refresh_edt();
    publishing_ = on;
  }

  void save(const std::string& path) const override {
    std::lock_guard<std::mutex> lock(map_mutex_);
    octree_io::save_octree(*tree_, path);
  }

  void set_region_of_interest(const Aabb& region) override {
    if (!region.min.allFinite() || !region.max.allFinite() || region.empty()) {
      std::ostringstream s;
      s << origin_ << ": region of interest [" << region.min.transpose() << "] .. [" << region.max.transpose()
        << "] must be a finite box with min <= max";
      throw Error(s.str());
    }
    if (!rolling()) return;
    std::lock_guard<std::mutex> lock(map_mutex_);
    const double res = tree_->getResolution();
    if (edt_) {
      // The published grid has one cell beyond the served box: there the interpolation is held
      // constant towards the grid's faces, inside it interpolates between exact cells.
      Aabb served = served_.bounds();
      served.min.array() += res;
      served.max.array() -= res;
      if (served.contains(region.min) && served.contains(region.max)) return;
    }
    const Vec3 margin = Vec3::Constant(rolling_margin_ + res);
    // One cell beyond max_distance: a published cell's nearest obstacle (or free cell, inside)
    // closer than the saturation distance lies in the computed box.
    const int pad = static_cast<int>(std::ceil(max_distance_ / res)) + 1;
    rebuild_edt(Aabb{region.min - margin, region.max + margin}, pad);
  }

  std::size_t memory_bytes() const override {
    std::lock_guard<std::mutex> lock(map_mutex_);
    return tree_->memoryUsage() + edt_bytes(layout_);
  }

 private:
  /// The box of the map's known voxels, grown by `pad` on every side.
  Aabb map_bounds(double pad = 0.0) const {
    double x0, y0, z0, x1, y1, z1;
    tree_->getMetricMin(x0, y0, z0);
    tree_->getMetricMax(x1, y1, z1);
    return Aabb{Vec3(x0, y0, z0) - Vec3::Constant(pad), Vec3(x1, y1, z1) + Vec3::Constant(pad)};
  }

  /// The library's grid, the inside transform's obstacle flags and squared distances while a
  /// snapshot is built, and two snapshot copies (the published one, and the next).
  static std::size_t edt_bytes(const EdtGridLayout& layout) {
    return edt_library_bytes(layout.size) + layout.cells() * (1 + sizeof(float)) + 2 * layout.cells() * (sizeof(float) + 1);
  }

  /// Whether the grid holds `box` (up to a quarter cell, as rebuild_edt() rounds).
  /// Brings the EDT up to date with the tree (map_mutex_ held, tree not empty) and publishes.
  void refresh_edt() {
    if (rolling()) {
      if (edt_) update_edt();  // changes outside the box wait in the octree for the box's next move
    } else if (edt_ && (!fixed_bounds_.empty() || grid_covers(map_bounds()))) {
      update_edt();
    } else {
      // The map grew past the box that follows it (or there was none yet): a new EDT, with room
      // to grow by max_distance before the next rebuild.
      rebuild_edt(fixed_bounds_.empty() ? map_bounds(max_distance_) : fixed_bounds_);
    }
  }

  bool grid_covers(const Aabb& box) const {
    Aabb grid = layout_.bounds();
    grid.min.array() -= 0.25 * layout_.resolution;
    grid.max.array() += 0.25 * layout_.resolution;
    return grid.contains(box.min) && grid.contains(box.max);
  }

  octomap::OcTreeKey key_of(const Vec3& p, const char* which) const {
    octomap::OcTreeKey key;
    if (!tree_->coordToKeyChecked(to_octomap(p), key)) {
      std::ostringstream s;
      s << origin_ << ": EDT " << which << " corner [" << p.transpose() << "] lies outside the octree's range";
      throw Error(s.str());
    }
    return key;
  }

  bool rolling() const { return rolling_margin_ > 0.0; }

  /// `key` moved by `cells` on every axis; throws when that leaves the octree's key range.
  octomap::OcTreeKey padded(const octomap::OcTreeKey& key, int cells) const {
    octomap::OcTreeKey out;
    for (int a = 0; a < 3; ++a) {
      const int k = int(key[a]) + cells;
      if (k < 0 || k > 0xFFFF) throw Error(origin_ + ": the rolling EDT box reaches beyond the octree's range");
      out[a] = static_cast<octomap::key_type>(k);
    }
    return out;
  }

  /// Computes the EDT over `box` grown by `pad` cells on every side and serves `box` (the served
  /// cells' values do not depend on anything beyond the pad when pad > max_distance).
  void rebuild_edt(const Aabb& box, int pad = 0) {
    const auto start = Clock::now();
    // The grid holds every voxel that overlaps the box by more than a quarter of its size, so
    // that a box on voxel faces (as a map's own bounds are) gets no extra layer.
    const Vec3 quarter = Vec3::Constant(0.25 * tree_->getResolution());
    const octomap::OcTreeKey served_lo = key_of(box.min + quarter, "lower"), served_hi = key_of(box.max - quarter, "upper");
    const octomap::OcTreeKey lo = padded(served_lo, -pad), hi = padded(served_hi, pad);
    EdtGridLayout layout;
    layout.resolution = tree_->getResolution();
    layout.size = Eigen::Vector3i(hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1);
    // Not through keyToCoord(lo), whose point3d holds floats: the cell faces would sit a float
    // rounding off OctoMap's voxel faces, and which way a point on a face went would depend on
    // the compiler (GCC 12 at -O3 drops that rounding on two of the three axes).
    for (int a = 0; a < 3; ++a) layout.first_voxel[a] = int(lo[a]) - int(tree_->coordToKey(0.0));
    const std::size_t bytes = edt_bytes(layout);
    if (double(bytes) > memory_limit_) {
      std::ostringstream s;
      s << origin_ << ": the EDT over [" << box.min.transpose() << "] .. [" << box.max.transpose() << "] at "
        << layout.resolution << " m needs " << layout.size.x() << " x " << layout.size.y() << " x " << layout.size.z()
        << " cells, about " << bytes / (1024 * 1024) << " MiB, more than max_edt_memory_mb = "
        << memory_limit_ / (1024.0 * 1024.0) << "; shrink bounds_min/bounds_max or raise the limit";
      throw Error(s.str());
    }
    edt_.reset();  // free the old grid before allocating the new one
    layout_ = layout;
    lo_ = lo;
    pad_ = pad;
    served_ = layout;
    served_.first_voxel.array() += pad;
    served_.size.array() -= 2 * pad;
    edt_ = std::make_unique<DynamicEDTOctomap>(float(max_distance_), tree_.get(), tree_->keyToCoord(lo),
                                               tree_->keyToCoord(hi), policy_ == UnknownPolicy::kOccupied);
    known_.assign(layout_.cells(), 0);
    for (auto it = tree_->begin_leafs_bbx(lo, hi), end = tree_->end_leafs_bbx(); it != end; ++it) {
      const int span = 1 << (tree_->getTreeDepth() - it.getDepth());
      const octomap::OcTreeKey first = it.getIndexKey();
      mark_known(first, span);
    }
    edt_->update();
    edt_build_ms_ = ms_since(start);
    ++edt_builds_;
    publish();
  }

  /// Marks the cube of `span` cells from `first` (clipped to the grid) as observed.
  void mark_known(const octomap::OcTreeKey& first, int span) {
    const Eigen::Vector3i& n = layout_.size;
    int from[3], to[3];
    for (int a = 0; a < 3; ++a) {
      from[a] = std::max(0, int(first[a]) - int(lo_[a]));
      to[a] = std::min(n[a], int(first[a]) - int(lo_[a]) + span);
      if (from[a] >= to[a]) return;
    }
    for (int z = from[2]; z < to[2]; ++z)
      for (int y = from[1]; y < to[1]; ++y)
        for (int x = from[0]; x < to[0]; ++x) known_[layout_.index(x, y, z)] = 1;
  }

  void update_edt() {
    const auto start = Clock::now();
    // The changed keys (new or flipped voxels, at the finest level) are consumed by the EDT's
    // update: read them first for the known flags. Voxels never become unknown again.
    for (auto it = tree_->changedKeysBegin(), end = tree_->changedKeysEnd(); it != end; ++it) mark_known(it->first, 1);
    edt_->update();
    edt_update_ms_ = ms_since(start);
    publish();
  }

  void publish() {
    const Eigen::Vector3i& n = layout_.size;
    const float half = float(0.5 * layout_.resolution), cap = float(max_distance_);
    std::vector<float> distance(layout_.cells());
    std::vector<std::uint8_t> blocked(layout_.cells());
    octomap::OcTreeKey key;
    for (int z = 0; z < n.z(); ++z) {
      key[2] = static_cast<octomap::key_type>(lo_[2] + z);
      for (int y = 0; y < n.y(); ++y) {
        key[1] = static_cast<octomap::key_type>(lo_[1] + y);
        for (int x = 0; x < n.x(); ++x) {
          key[0] = static_cast<octomap::key_type>(lo_[0] + x);
          const std::size_t i = layout_.index(x, y, z);
          // The library saturates near, not at, its maximum distance.
          const float d = std::min(edt_->getDistance_unsafe(key), cap);
          distance[i] = d - half;
          blocked[i] = d <= 0.0f ? 1 : 0;  // an obstacle cell of the EDT (occupied, or unknown as occupied)
        }
      }
    }
    const auto inside_start = Clock::now();
    const float cap_cells = cap / float(layout_.resolution);
    const std::vector<float> inside = squared_distance_to_free(blocked, n, cap_cells * cap_cells);
    for (std::size_t i = 0; i < distance.size(); ++i) {
      if (blocked[i]) distance[i] = half - std::min(std::sqrt(inside[i]) * float(layout_.resolution), cap);
    }
    inside_ms_ = ms_since(inside_start);
    std::vector<std::uint8_t> known = known_;
    if (pad_ > 0) crop_to_served(distance, known);
    ++revision_;
    std::ostringstream s;
    s << "octomap_field: " << source_ << ", OcTree " << tree_->getResolution() << " m, " << tree_->getNumLeafNodes()
      << " leaves; EDT " << n.x() << " x " << n.y() << " x " << n.z() << " cells";
    if (rolling()) {
      s << " (rolling, margin " << rolling_margin_ << " m) serving " << served_.size.x() << " x " << served_.size.y()
        << " x " << served_.size.z();
    }
    s << " over [" << served_.bounds().min.transpose() << "] .. [" << served_.bounds().max.transpose()
      << "], max distance " << max_distance_ << " m, unknown space "
      << (policy_ == UnknownPolicy::kOccupied ? "occupied" : policy_ == UnknownPolicy::kFree ? "free" : "fixed");
    if (policy_ == UnknownPolicy::kFree && unknown_margin_ > 0.0) s << " less a " << unknown_margin_ << " m margin";
    s << "; load " << load_ms_ << " ms, EDT build " << edt_build_ms_ << " ms (" << edt_builds_ << " builds), last update "
      << edt_update_ms_ << " ms, inside distances " << inside_ms_ << " ms";
    auto grid = std::make_shared<const EdtGrid>(served_, std::move(distance), std::move(known), policy_, unknown_distance_,
                                                unknown_margin_, max_distance_, revision_, s.str());
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    snapshot_ = std::move(grid);
  }

  /// Keeps the served cells of full-grid arrays (x fastest, then y, then z).
  void crop_to_served(std::vector<float>& distance, std::vector<std::uint8_t>& known) const {
    std::vector<float> d(served_.cells());
    std::vector<std::uint8_t> k(served_.cells());
    const Eigen::Vector3i& m = served_.size;
    for (int z = 0; z < m.z(); ++z)
      for (int y = 0; y < m.y(); ++y) {
        const std::size_t from = layout_.index(pad_, y + pad_, z + pad_), to = served_.index(0, y, z);
        std::copy_n(distance.begin() + std::ptrdiff_t(from), m.x(), d.begin() + std::ptrdiff_t(to));
        std::copy_n(known.begin() + std::ptrdiff_t(from), m.x(), k.begin() + std::ptrdiff_t(to));
      }
    distance = std::move(d);
    known = std::move(k);
  }

  std::string origin_;
  std::string source_;
  UnknownPolicy policy_;
  double unknown_distance_;
  double unknown_margin_;
  double max_distance_;
  double max_range_;
  double min_range_;
  bool discretize_;
  double memory_limit_;
  double rolling_margin_;  ///< > 0: the EDT box follows the region of interest
  Aabb fixed_bounds_;  ///< empty: the EDT box follows the map (or the region of interest)

  mutable std::mutex map_mutex_;  ///< guards the tree, the EDT and publishing_
  bool publishing_ = true;  ///< off: integrate() updates the tree only (MapUpdater::set_publishing)
  std::unique_ptr<octomap::OcTree> tree_;
  std::unique_ptr<DynamicEDTOctomap> edt_;  ///< distance of every cell to the nearest obstacle cell
  EdtGridLayout layout_;
  octomap::OcTreeKey lo_;
  int pad_ = 0;             ///< cells computed beyond the served box on every side
  EdtGridLayout served_;    ///< the published cells: layout_ without pad_ cells on each side
  std::vector<std::uint8_t> known_;
  std::uint64_t revision_ = 0;
  double load_ms_ = 0.0, edt_build_ms_ = 0.0, edt_update_ms_ = 0.0, inside_ms_ = 0.0;
  int edt_builds_ = 0;

  mutable std::mutex snapshot_mutex_;
  FieldPtr snapshot_;
};

}  // namespace
}  // namespace c3to::octomap_field

C3TO_PLUGIN("octomap_field",
            c3to::make_class<c3to::FieldSource, c3to::octomap_field::OctomapFieldSource>(
                "octomap_field", "OctoMap OcTree with signed DynamicEDT3D distances, trilinearly interpolated (.bt/.ot, integrates clouds)"),
            c3to::octomap_field::octree_inspector_class())
