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
// Until the first region arrives a rolling source serves the whole map, brought up to date with
// the octree when a snapshot is asked for (not at every scan), so that a user that never sets a
// region (a ROS mapping or planner node, c3to probe) still gets a field for the cost of one EDT
// update per snapshot, and a flight's survey before take-off computes no EDT at all.
//
// An EDT that would need more than max_edt_memory_mb at the map's resolution is served at the
// finest coarser octree level that fits (cells of 2^level voxels per side, octree_level.hpp):
// a cell is an obstacle when any occupied voxel lies in it, free only when all of it was
// observed free, unknown otherwise; its free distances are lower bounds (see publish()).

#include "edt_grid.hpp"
#include <c3to/timing.hpp>
#include "free_rays.hpp"
#include "inside_distance.hpp"
#include "octomap_options.hpp"
#include "octree_io/octree_file.hpp"
#include "octree_inspector.hpp"
#include "octree_level.hpp"

#include <c3to/error.hpp>
#include <c3to/plugin.hpp>

#include <dynamicEDT3D/dynamicEDT3D.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <sstream>

namespace c3to::octomap_field {
namespace {

using Clock = std::chrono::steady_clock;

octomap::point3d to_octomap(const Vec3& v) { return octomap::point3d(float(v.x()), float(v.y()), float(v.z())); }

/// Bytes DynamicEDT3D allocates for a grid: one cell record (distance, closest obstacle,
/// squared distance, queue state) and one occupancy flag per cell, plus its row pointers.
std::size_t edt_library_bytes(const Eigen::Vector3i& n) {
  constexpr std::size_t kCellRecord = sizeof(float) + 4 * sizeof(int) + sizeof(char) + sizeof(bool);
  const std::size_t cells = std::size_t(n.x()) * n.y() * n.z();
  const std::size_t rows = std::size_t(n.x()) * n.y();
  return cells * (((kCellRecord + 3) / 4) * 4 + sizeof(bool)) + rows * 2 * sizeof(void*) + n.x() * 2 * sizeof(void*);
}

/// DynamicEDT3D over a grid whose obstacle cells the plugin sets: the octree's voxels, or the
/// cells of a coarser level (octree_level.hpp). Distances are in cells, between cell centres.
class CellEdt : private DynamicEDT3D {
 public:
  /// `obstacle(i)` says whether cell i (x fastest) is an obstacle; distances saturate near
  /// `max_distance_cells` (DynamicEDTOctomap's rounding of its maximum distance).
  template <class IsObstacle>
  CellEdt(double max_distance_cells, const EdtGridLayout& layout, IsObstacle obstacle)
      : DynamicEDT3D(int(max_distance_cells + 1) * int(max_distance_cells + 1)) {
    const Eigen::Vector3i& n = layout.size;
    initializeEmpty(n.x(), n.y(), n.z(), false);
    for (int z = 0; z < n.z(); ++z)
      for (int y = 0; y < n.y(); ++y)
        for (int x = 0; x < n.x(); ++x) {
          if (!obstacle(layout.index(x, y, z))) continue;
          // As DynamicEDTOctomap initialises: an obstacle whose 26 neighbours are all obstacles
          // is its own nearest obstacle and needs no queueing (most of an unknown-as-occupied
          // margin). A cell on the grid's faces is always queued.
          bool surrounded = x > 0 && y > 0 && z > 0 && x < n.x() - 1 && y < n.y() - 1 && z < n.z() - 1;
          for (int dz = -1; surrounded && dz <= 1; ++dz)
            for (int dy = -1; surrounded && dy <= 1; ++dy)
              for (int dx = -1; surrounded && dx <= 1; ++dx)
                if (!obstacle(layout.index(x + dx, y + dy, z + dz))) surrounded = false;
          if (surrounded) {
            dataCell& c = data[x][y][z];
            c.obstX = x;
            c.obstY = y;
            c.obstZ = z;
            c.sqdist = 0;
            c.dist = 0.0f;
            c.queueing = fwProcessed;
            c.needsRaise = false;
          } else {
            setObstacle(x, y, z);
          }
        }
  }

  /// Makes the cell an obstacle or free (it must be the other now).
  void set(int x, int y, int z, bool obstacle) {
    if (obstacle) setObstacle(x, y, z);
    else removeObstacle(x, y, z);
  }
  void update() { DynamicEDT3D::update(true); }
  /// Distance in cells from cell (x, y, z)'s centre to the nearest obstacle cell's centre.
  float distance(int x, int y, int z) const { return data[x][y][z].dist; }
};

class OctomapFieldSource final : public FieldSource, public MapUpdater {
 public:
  static void declare(ParamSchema& s) { octomap_options().declare(s); }

  explicit OctomapFieldSource(const Params& p) : OctomapFieldSource(read_octomap_options(p), p.origin()) {}

  OctomapFieldSource(const OctomapOptions& o, std::string origin)
      : origin_(std::move(origin)),
        policy_(o.unknown_space),
        unknown_distance_(o.unknown_distance),
        unknown_margin_(o.unknown_margin),
        unknown_max_distance_(o.unknown_max_distance),
        max_distance_(o.max_distance),
        max_range_(o.max_range),
        min_range_(o.min_range),
        discretize_(o.discretize),
        free_rays_(o.free_rays),
        memory_limit_(o.max_edt_memory_mb * 1024.0 * 1024.0),
        rolling_margin_(o.rolling_margin) {
    const auto start = Clock::now();
    if (!o.map_file.empty()) {
      tree_ = octree_io::load_octree(o.map_file);
      source_ = o.map_file;
    } else {
      tree_ = std::make_unique<octomap::OcTree>(o.resolution);
      source_ = "new map";
    }
    load_ms_ = ms_since(start);
    tree_->setProbHit(o.prob_hit);
    tree_->setProbMiss(o.prob_miss);
    tree_->setClampingThresMin(o.clamping_min);
    tree_->setClampingThresMax(o.clamping_max);
    tree_->setOccupancyThres(o.occupancy_threshold);
    if (rolling()) return;  // no EDT until the first region of interest or the first snapshot asked for
    if (o.bounds_min == o.bounds_max) {
      fixed_bounds_ = Aabb{};  // follow the map
      if (tree_->size() == 0) return;  // no EDT until the first cloud arrives
      // The same margin as a map built from clouds: obstacles at the map's edge are seen from
      // max_distance away, and a point beyond the margin is truly farther than max_distance.
      rebuild_edt(map_bounds(max_distance_), false);
    } else {
      fixed_bounds_ = Aabb{o.bounds_min, o.bounds_max};
      rebuild_edt(fixed_bounds_, false);
    }
  }

  FieldPtr snapshot() const override {
    if (rolling()) {
      // Before any region of interest a rolling source serves the whole map, updated here (see
      // the file comment). The map mutex first, as integrate() takes them.
      std::lock_guard<std::mutex> map_lock(map_mutex_);
      if (!following_region_ && whole_map_stale_ && tree_->size() > 0) {
        // The source is not const, only this call: the EDT it updates is no value a caller sees.
        const_cast<OctomapFieldSource*>(this)->refresh_whole_map();
      }
    }
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    return snapshot_;
  }
  MapUpdater* map_updater() override { return this; }

  IntegrationReport integrate(const PointCloud& cloud, const Pose& sensor) override {
    return integrate_with_free_rays(cloud, PointCloud{}, sensor);
  }

  IntegrationReport integrate_with_free_rays(const PointCloud& cloud, const PointCloud& free_ray_ends,
                                             const Pose& sensor) override {
    if (std::abs(sensor.orientation.norm() - 1.0) > 1e-6) {
      throw Error("octomap_field: sensor pose orientation is not a unit quaternion (norm " +
                  std::to_string(sensor.orientation.norm()) + ")");
    }
    if (!sensor.position.allFinite()) throw Error("octomap_field: sensor position is not finite");
    const auto start = Clock::now();
    IntegrationReport report;
    octomap::Pointcloud scan;
    scan.reserve(cloud.size());
    const bool sensor_in_range = in_key_range(sensor.position);
    for (const Vec3& point : cloud.points) {
      if (!point.allFinite()) {
        ++report.points_rejected_non_finite;
        continue;
      }
      const double range = (point - sensor.position).norm();
      if (range < min_range_) {
        ++report.points_rejected_too_close;
        continue;
      }
      const bool too_far = max_range_ >= 0.0 && range > max_range_;
      // OctoMap skips a ray whose sensor or end (cut at max_range) has no key, saying only
      // "out of bounds" on stderr: such points are counted as outside the map's bounds instead.
      if (!sensor_in_range ||
          !in_key_range(too_far ? Vec3(sensor.position + (point - sensor.position) * (max_range_ / range)) : point)) {
        ++report.points_rejected_outside_bounds;
        continue;
      }
      if (too_far) ++report.points_rejected_too_far;
      else ++report.points_used;
      scan.push_back(to_octomap(point));
    }
    if (report.points_rejected_outside_bounds > 0) {
      const double half = key_range();
      spdlog::warn("octomap_field: {} of {} points dropped: {} beyond the octree's key range at its {} m resolution, [{}, {}) m "
                   "on each axis", report.points_rejected_outside_bounds, cloud.size(),
                   sensor_in_range ? "their rays end" : "the sensor position lies", tree_->getResolution(), -half, half);
    }
    std::lock_guard<std::mutex> lock(map_mutex_);
    if (free_ray_ends.empty()) {
      tree_->insertPointCloud(scan, to_octomap(sensor.position), max_range_, false, discretize_);
    } else {
      // insertPointCloud's own steps, with the free rays' keys joining the free cells.
      octomap::KeySet free_cells, occupied_cells;
      if (discretize_) {
        tree_->computeDiscreteUpdate(scan, to_octomap(sensor.position), free_cells, occupied_cells, max_range_);
      } else {
        tree_->computeUpdate(scan, to_octomap(sensor.position), free_cells, occupied_cells, max_range_);
      }
      if (!free_rays_ || !sensor_in_range) {
        report.free_rays_ignored += free_ray_ends.size();
      } else {
        const FreeRayCells rays = free_ray_cells(*tree_, free_ray_ends, sensor.position, max_range_, discretize_,
                                                 free_cells, occupied_cells);
        report.free_rays_used += rays.rays_used;
        report.free_rays_ignored += rays.rays_ignored;
        for (const octomap::OcTreeKey& key : rays.cells) tree_->updateNode(key, false, false);
      }
      for (const octomap::OcTreeKey& key : free_cells) tree_->updateNode(key, false, false);
      for (const octomap::OcTreeKey& key : occupied_cells) tree_->updateNode(key, true, false);
    }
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
    if (edt_ && following_region_) {
      // The published grid has one cell beyond the served box: there the interpolation is held
      // constant towards the grid's faces, inside it interpolates between exact cells.
      Aabb served = served_.bounds();
      served.min.array() += layout_.resolution;
      served.max.array() -= layout_.resolution;
      if (served.contains(region.min) && served.contains(region.max)) return;
    }
    following_region_ = true;  // from now on the box follows the regions (a whole-map EDT is dropped)
    rebuild_edt(region, true);
  }

  std::size_t memory_bytes() const override {
    std::lock_guard<std::mutex> lock(map_mutex_);
    return tree_->memoryUsage() + (edt_ ? edt_bytes(layout_, level_) : 0);
  }

 private:
  /// The cells an EDT would compute: `layout` (served cells and pad), at `level` of the octree.
  struct EdtPlan {
    int level = 0;
    EdtGridLayout layout;
    int pad = 0;            ///< cells computed beyond the served box on every side
    std::size_t bytes = 0;  ///< edt_bytes(layout, level)
  };

  /// The box of the map's known voxels, grown by `pad` on every side.
  Aabb map_bounds(double pad = 0.0) const {
    double x0, y0, z0, x1, y1, z1;
    tree_->getMetricMin(x0, y0, z0);
    tree_->getMetricMax(x1, y1, z1);
    return Aabb{Vec3(x0, y0, z0) - Vec3::Constant(pad), Vec3(x1, y1, z1) + Vec3::Constant(pad)};
  }

  /// The library's grid, the cell states, the inside transform's obstacle flags and squared
  /// distances while a snapshot is built, two snapshot copies (the published one, and the next)
  /// and, above level 0, the observed volume per cell while the cells are classified.
  static std::size_t edt_bytes(const EdtGridLayout& layout, int level) {
    const std::size_t cells = layout.cells();
    return edt_library_bytes(layout.size) + cells * sizeof(CellState) + cells * (1 + sizeof(float)) +
           2 * cells * (sizeof(float) + 1) + (level > 0 ? cells * sizeof(std::uint32_t) : 0);
  }

  static double mib(double bytes) { return bytes / (1024.0 * 1024.0); }
  /// Bytes in MiB for messages: whole MiB, one decimal below 10 (every message rounds alike).
  static std::string mib_text(std::size_t bytes) {
    char text[32];
    std::snprintf(text, sizeof(text), mib(double(bytes)) < 10.0 ? "%.1f" : "%.0f", mib(double(bytes)));
    return text;
  }

  /// Brings the EDT up to date with the tree (map_mutex_ held, tree not empty) and publishes.
  void refresh_edt() {
    if (following_region_) {
      update_edt();  // changes outside the box wait in the octree for the box's next move
    } else if (rolling()) {
      // No region yet: the octree keeps the scans (and their changed keys), the next snapshot
      // asked for or the first region brings the EDT up to date.
      whole_map_stale_ = true;
    } else {
      refresh_whole_map();
    }
  }

  /// The EDT over bounds_min/bounds_max or over the map's box, brought up to date with the tree.
  void refresh_whole_map() {
    whole_map_stale_ = false;
    if (edt_ && (!fixed_bounds_.empty() || grid_covers(map_bounds()))) {
      update_edt();
    } else {
      // The map grew past the box that follows it (or there was none yet): a new EDT, with room
      // to grow by max_distance before the next rebuild.
      rebuild_edt(fixed_bounds_.empty() ? map_bounds(max_distance_) : fixed_bounds_, false);
    }
  }

  /// Whether the grid holds `box` (up to a quarter cell, as plan_edt() rounds).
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

  /// Half the edge of the cube, centred on the origin, that the octree's 16-bit keys address
  /// (3276.8 m at 0.1 m): [-half, half) on each axis.
  double key_range() const { return tree_->getResolution() * double(1u << (tree_->getTreeDepth() - 1)); }

  bool in_key_range(const Vec3& p) const {
    // Far beyond, OctoMap's own check would overflow the int it converts the coordinate to.
    if (!(p.cwiseAbs().maxCoeff() <= 2.0 * key_range())) return false;
    octomap::OcTreeKey key;
    return tree_->coordToKeyChecked(to_octomap(p), key);
  }

  bool rolling() const { return rolling_margin_ > 0.0; }

  /// The coarsest level an EDT may use: cells no larger than max_distance (a coarser cell would
  /// saturate every free distance) and at most kMaxCellLevel.
  int coarsest_level() const {
    int level = 0;
    while (level < kMaxCellLevel && tree_->getResolution() * double(2 << level) <= max_distance_ * (1.0 + 1e-9)) ++level;
    return level;
  }

  /// The cells of an EDT at `level`. A fixed box (bounds or the map's box) is served as given;
  /// around a region of interest the served box is the region grown by rolling_margin plus a
  /// cell, computed with a pad of max_distance plus a cell (a served cell's nearest obstacle, or
  /// free cell inside, closer than the saturation distance lies in the computed box).
  EdtPlan plan_edt(const Aabb& box, int level, bool around_region) const {
    EdtPlan plan;
    plan.level = level;
    const int cell = 1 << level;  // voxels per cell and axis
    const double res = tree_->getResolution() * cell;
    Aabb served = box;
    if (around_region) {
      served.min.array() -= rolling_margin_ + res;
      served.max.array() += rolling_margin_ + res;
      plan.pad = static_cast<int>(std::ceil(max_distance_ / res)) + 1;
    }
    // The grid holds every cell that overlaps the box by more than a quarter of its size, so
    // that a box on cell faces (as a map's own bounds are, at level 0) gets no extra layer.
    const Vec3 quarter = Vec3::Constant(0.25 * res);
    const octomap::OcTreeKey lo = key_of(served.min + quarter, "lower"), hi = key_of(served.max - quarter, "upper");
    const int offset = key_offset(*tree_);
    plan.layout.resolution = res;
    for (int a = 0; a < 3; ++a) {
      // Floor division of lattice indices (negative below the origin) by the cell size.
      auto cell_of = [&](int key) { return int(std::floor(double(key - offset) / cell)); };
      const int first = cell_of(lo[a]) - plan.pad, last = std::max(cell_of(hi[a]), cell_of(lo[a])) + plan.pad;
      if (first * cell + offset < 0 || (last + 1) * cell - 1 + offset > 0xFFFF) {
        throw Error(origin_ + ": the EDT box (with its pad) reaches beyond the octree's range");
      }
      plan.layout.first_voxel[a] = first;
      plan.layout.size[a] = last - first + 1;
    }
    plan.bytes = edt_bytes(plan.layout, level);
    return plan;
  }

  /// The finest level whose EDT fits max_edt_memory_mb; a clear error when even the coarsest
  /// does not.
  EdtPlan choose_plan(const Aabb& box, bool around_region) const {
    const EdtPlan fine = plan_edt(box, 0, around_region);
    if (double(fine.bytes) <= memory_limit_) return fine;
    const int coarsest = coarsest_level();
    for (int level = 1; level <= coarsest; ++level) {
      EdtPlan plan = plan_edt(box, level, around_region);
      if (double(plan.bytes) <= memory_limit_) return plan;
    }
    const EdtPlan last = plan_edt(box, coarsest, around_region);
    std::ostringstream s;
    s << origin_ << ": map " << source_ << ": the EDT over [" << box.min.transpose() << "] .. [" << box.max.transpose()
      << "] at " << fine.layout.resolution << " m needs " << fine.layout.size.x() << " x " << fine.layout.size.y()
      << " x " << fine.layout.size.z() << " cells, about " << mib_text(fine.bytes)
      << " MiB, more than max_edt_memory_mb = " << mib(memory_limit_);
    if (coarsest > 0) {
      s << ", and so does its coarsest level, " << last.layout.resolution << " m cells (" << (1 << coarsest)
        << " voxels; cells may not exceed max_distance = " << max_distance_ << " m): " << last.layout.size.x() << " x "
        << last.layout.size.y() << " x " << last.layout.size.z() << " cells, about "
        << mib_text(last.bytes) << " MiB";
    }
    s << "; shrink " << (around_region ? "rolling_margin" : "bounds_min/bounds_max") << " or raise max_edt_memory_mb";
    throw Error(s.str());
  }

  /// Computes the EDT over `box` (around_region: the rolling box around a region of interest,
  /// see plan_edt) at the finest level that fits the memory limit, and publishes it.
  void rebuild_edt(const Aabb& box, bool around_region) {
    const auto start = Clock::now();
    const EdtPlan plan = choose_plan(box, around_region);
    fine_bytes_ = plan_edt(box, 0, around_region).bytes;
    if (plan.level > 0 && (plan.level != level_ || edt_builds_ == 0)) {
      spdlog::warn("{}: map {}: the EDT at the map's {} m would need {} MiB, more than max_edt_memory_mb = {}; "
                   "serving it at {} m ({} voxels per cell side, {} MiB): a cell holding any occupied voxel "
                   "is an obstacle, one not observed entirely free is unknown",
                   origin_, source_, tree_->getResolution(), mib_text(fine_bytes_), mib(memory_limit_),
                   plan.layout.resolution, 1 << plan.level, mib_text(plan.bytes));
    } else if (plan.level == 0 && level_ > 0) {
      spdlog::info("{}: map {}: the EDT is back at the map's {} m", origin_, source_, tree_->getResolution());
    }
    edt_.reset();  // free the old grid before allocating the new one
    state_.clear();
    state_.shrink_to_fit();
    level_ = plan.level;
    layout_ = plan.layout;
    pad_ = plan.pad;
    served_ = layout_;
    served_.first_voxel.array() += pad_;
    served_.size.array() -= 2 * pad_;
    state_ = classify_cells(*tree_, level_, layout_.first_voxel, layout_.size);
    edt_ = std::make_unique<CellEdt>(max_distance_ / layout_.resolution, layout_,
                                     [&](std::size_t i) { return is_obstacle(state_[i]); });
    // The grid was read from the whole tree: from now on only changes matter.
    tree_->enableChangeDetection(true);
    tree_->resetChangeDetection();
    edt_->update();
    edt_build_ms_ = ms_since(start);
    ++edt_builds_;
    publish();
  }

  /// A cell the EDT measures distances to: occupied, or unknown treated as occupied.
  bool is_obstacle(CellState s) const {
    return s == CellState::kOccupied || (s == CellState::kUnknown && policy_ == UnknownPolicy::kOccupied);
  }

  void update_edt() {
    const auto start = Clock::now();
    // The changed keys (new or flipped voxels, at the finest level) name the cells to classify
    // again; voxels never become unknown again.
    const int cell = 1 << level_, offset = key_offset(*tree_);
    std::vector<std::size_t> changed;
    for (auto it = tree_->changedKeysBegin(), end = tree_->changedKeysEnd(); it != end; ++it) {
      int c[3];
      bool inside = true;
      for (int a = 0; a < 3; ++a) {
        c[a] = int(std::floor(double(int(it->first[a]) - offset) / cell)) - layout_.first_voxel[a];
        inside = inside && c[a] >= 0 && c[a] < layout_.size[a];
      }
      if (inside) changed.push_back(layout_.index(c[0], c[1], c[2]));
    }
    tree_->resetChangeDetection();
    std::sort(changed.begin(), changed.end());
    changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
    const Eigen::Vector3i& n = layout_.size;
    for (const std::size_t i : changed) {
      const Eigen::Vector3i c(int(i % std::size_t(n.x())), int(i / std::size_t(n.x()) % std::size_t(n.y())),
                              int(i / (std::size_t(n.x()) * std::size_t(n.y()))));
      const CellState now = classify_cells(*tree_, level_, layout_.first_voxel + c, Eigen::Vector3i::Ones())[0];
      if (is_obstacle(now) != is_obstacle(state_[i])) edt_->set(c.x(), c.y(), c.z(), is_obstacle(now));
      state_[i] = now;
    }
    edt_->update();
    edt_update_ms_ = ms_since(start);
    publish();
  }

  void publish() {
    const Eigen::Vector3i& n = layout_.size;
    const float res = float(layout_.resolution), half = 0.5f * res, cap = float(max_distance_);
    // What a free cell reads: its centre's distance to the nearest obstacle cell centre less
    // free_offset. A voxel of the map is all obstacle, so half a voxel gives the distance to its
    // faces. A coarser cell may hold a single occupied voxel in its corner nearest to the query,
    // so half its diagonal: the distance to the cell's circumscribed sphere, a lower bound of the
    // distance to the occupied voxels in it (half a cell would overstate it by up to 0.37 cell
    // diagonally).
    const float free_offset = level_ == 0 ? half : half * std::sqrt(3.0f);
    std::vector<float> distance(layout_.cells());
    std::vector<std::uint8_t> blocked(layout_.cells());
    for (int z = 0; z < n.z(); ++z)
      for (int y = 0; y < n.y(); ++y)
        for (int x = 0; x < n.x(); ++x) {
          const std::size_t i = layout_.index(x, y, z);
          // The library saturates near, not at, its maximum distance.
          const float d = std::min(edt_->distance(x, y, z) * res, cap);
          distance[i] = d - free_offset;
          blocked[i] = d <= 0.0f ? 1 : 0;  // an obstacle cell of the EDT (occupied, or unknown as occupied)
        }
    const auto inside_start = Clock::now();
    const float cap_cells = cap / float(layout_.resolution);
    const std::vector<float> inside = squared_distance_to_free(blocked, n, cap_cells * cap_cells);
    for (std::size_t i = 0; i < distance.size(); ++i) {
      if (blocked[i]) distance[i] = half - std::min(std::sqrt(inside[i]) * float(layout_.resolution), cap);
    }
    inside_ms_ = ms_since(inside_start);
    std::vector<std::uint8_t> known(state_.size());
    for (std::size_t i = 0; i < known.size(); ++i) known[i] = state_[i] != CellState::kUnknown ? 1 : 0;
    if (pad_ > 0) crop_to_served(distance, known);
    ++revision_;
    std::ostringstream s;
    s << "octomap_field: " << source_ << ", OcTree " << tree_->getResolution() << " m, " << tree_->getNumLeafNodes()
      << " leaves; EDT " << n.x() << " x " << n.y() << " x " << n.z() << " cells";
    if (level_ > 0) {
      s << " of " << layout_.resolution << " m, coarser than the map (" << (1 << level_)
        << " voxels per cell side: the EDT at " << tree_->getResolution() << " m would need about "
        << mib_text(fine_bytes_) << " MiB, more than max_edt_memory_mb = " << mib(memory_limit_)
        << "; free distances less half a cell diagonal)";
    }
    if (following_region_) {
      s << " (rolling, margin " << rolling_margin_ << " m) serving " << served_.size.x() << " x " << served_.size.y()
        << " x " << served_.size.z();
    } else if (rolling()) {
      s << " (rolling, margin " << rolling_margin_ << " m, no region of interest yet: the whole map)";
    }
    s << " over [" << served_.bounds().min.transpose() << "] .. [" << served_.bounds().max.transpose()
      << "], max distance " << max_distance_ << " m, unknown space "
      << (policy_ == UnknownPolicy::kOccupied ? "occupied" : policy_ == UnknownPolicy::kFree ? "free" : "fixed");
    if (policy_ == UnknownPolicy::kFree && unknown_margin_ > 0.0) s << " less a " << unknown_margin_ << " m margin";
    if (policy_ == UnknownPolicy::kFree && std::isfinite(unknown_max_distance_))
      s << ", at most " << unknown_max_distance_ << " m";
    s << "; load " << load_ms_ << " ms, EDT build " << edt_build_ms_ << " ms (" << edt_builds_ << " builds), last update "
      << edt_update_ms_ << " ms, inside distances " << inside_ms_ << " ms";
    auto grid = std::make_shared<const EdtGrid>(served_, std::move(distance), std::move(known), policy_, unknown_distance_,
                                                unknown_margin_, unknown_max_distance_, cap - free_offset, revision_,
                                                s.str());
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
  double unknown_max_distance_;
  double max_distance_;
  double max_range_;
  double min_range_;
  bool discretize_;
  bool free_rays_;
  double memory_limit_;
  double rolling_margin_;  ///< > 0: the EDT box follows the region of interest
  bool following_region_ = false;  ///< a region of interest was set: the EDT box is built around it
  bool whole_map_stale_ = true;    ///< rolling, before any region: the tree changed since the last EDT update
  Aabb fixed_bounds_;  ///< empty: the EDT box follows the map (or the region of interest)

  mutable std::mutex map_mutex_;  ///< guards the tree, the EDT and publishing_
  bool publishing_ = true;  ///< off: integrate() updates the tree only (MapUpdater::set_publishing)
  std::unique_ptr<octomap::OcTree> tree_;
  std::unique_ptr<CellEdt> edt_;  ///< distance of every cell to the nearest obstacle cell
  EdtGridLayout layout_;
  int level_ = 0;  ///< the EDT's cells are 2^level_ voxels per side (0: the map's voxels)
  std::size_t fine_bytes_ = 0;  ///< what the EDT would need at level 0, when level_ > 0
  int pad_ = 0;             ///< cells computed beyond the served box on every side
  EdtGridLayout served_;    ///< the published cells: layout_ without pad_ cells on each side
  std::vector<CellState> state_;  ///< per cell of layout_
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
