// octomap_field: the classic discrete baseline. An OctoMap OcTree (loaded from .bt / .ot or
// built from clouds) with DynamicEDT3D's incrementally updated Euclidean distance transform;
// a query outside obstacles reads its distance to the box of the nearest of its eight surrounding
// cells' nearest obstacle cells (edt_grid.hpp), with its gradient.
//
// Distances are signed, zero on the faces of obstacle voxels: a free voxel centre reads its EDT
// distance to the nearest obstacle voxel centre minus half a voxel (what a query reads inside an
// obstacle voxel and beyond max_distance is interpolated from these), an obstacle voxel centre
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
//
// Every change of the tree (leaves that appeared or flipped, OctoMap's change detection) is
// taken once after the update that made it: into the keys the EDT classifies again, and into a
// change log per map revision, for another process's copy of the map (export_changes and
// apply_changes, octree_changes.hpp for the payload).

#include "cell_edt.hpp"
#include "change_log.hpp"
#include "edt_grid.hpp"
#include "edt_plan.hpp"
#include "free_rays.hpp"
#include "inside_distance.hpp"
#include "octomap_options.hpp"
#include "octree_io/octree_file.hpp"
#include "octree_inspector.hpp"
#include "octomap_point.hpp"
#include "octree_level.hpp"
#include "octree_changes.hpp"

#include <c3to/distance_field.hpp>
#include <c3to/error.hpp>
#include <c3to/plugin.hpp>
#include <c3to/timing.hpp>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>

namespace c3to::octomap_field {
namespace {

using Clock = std::chrono::steady_clock;

class OctomapFieldSource final : public FieldSource, public MapUpdater {
 public:
  static void declare(ParamSchema& s) { octomap_options().declare(s); }

  explicit OctomapFieldSource(const Params& p) : OctomapFieldSource(read_octomap_options(p), p.origin()) {}

  OctomapFieldSource(const OctomapOptions& o, std::string origin)
      : limits_{o.max_distance, o.rolling_margin, o.max_edt_memory_mb * 1024.0 * 1024.0, std::move(origin), ""},
        policy_(o.unknown_space),
        unknown_distance_(o.unknown_distance),
        unknown_margin_(o.unknown_margin),
        unknown_max_distance_(o.unknown_max_distance),
        max_range_(o.max_range),
        min_range_(o.min_range),
        discretize_(o.discretize),
        free_rays_(o.free_rays) {
    const auto start = Clock::now();
    if (!o.map_file.empty()) {
      tree_ = octree_io::load_octree(o.map_file);
      limits_.source = o.map_file;
    } else {
      tree_ = std::make_unique<octomap::OcTree>(o.resolution);
      limits_.source = "new map";
    }
    load_ms_ = ms_since(start);
    tree_->setProbHit(o.prob_hit);
    tree_->setProbMiss(o.prob_miss);
    tree_->setClampingThresMin(o.clamping_min);
    tree_->setClampingThresMax(o.clamping_max);
    tree_->setOccupancyThres(o.occupancy_threshold);
    tree_->enableChangeDetection(true);
    change_log_.reset(map_revision_);
    if (rolling()) return;  // no EDT until the first region of interest or the first snapshot asked for
    if (o.bounds_min == o.bounds_max) {
      fixed_bounds_ = Aabb{};  // follow the map
      if (tree_->size() == 0) return;  // no EDT until the first cloud arrives
      // The same margin as a map built from clouds: obstacles at the map's edge are seen from
      // max_distance away, and a point beyond the margin is truly farther than max_distance.
      rebuild_edt(map_bounds(limits_.max_distance), false);
    } else {
      fixed_bounds_ = Aabb{o.bounds_min, o.bounds_max};
      rebuild_edt(fixed_bounds_, false);
    }
  }

  FieldPtr snapshot() const override {
    // Following a region, the snapshot is up to date: no wait behind an update holding the map
    // (a planner's copy applies changes on another thread, docs/ros.md).
    if (rolling() && !following_region_) {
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
    note_changes();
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
      s << limits_.origin << ": region of interest [" << region.min.transpose() << "] .. [" << region.max.transpose()
        << "] must be a finite box with min <= max";
      throw Error(s.str());
    }
    if (!rolling()) return;
    {
      // The served box is also kept beside the snapshot: a region inside it costs no wait behind
      // an update holding the map.
      std::lock_guard<std::mutex> lock(snapshot_mutex_);
      if (serves_region_ && served_inner_.contains(region.min) && served_inner_.contains(region.max)) return;
    }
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
    last_region_ = region;
    rebuild_edt(region, true);
  }

  FieldChanges export_changes(std::uint64_t since) const override {
    std::lock_guard<std::mutex> lock(map_mutex_);
    if (since > map_revision_) {
      throw Error(limits_.origin + ": changes since revision " + std::to_string(since) + " asked for, the map is at revision " +
                  std::to_string(map_revision_));
    }
    FieldChanges out;
    out.revision = map_revision_;
    out.base = since;
    if (since == map_revision_) return out;  // nothing changed
    // A receiver further behind than the log reaches gets the whole tree.
    if (!change_log_.covers(since)) out.base = 0;
    const std::vector<std::uint8_t> payload =
        out.base == 0 ? full_payload(*tree_) : leaves_payload(*tree_, change_log_.keys_since(since));
    out.bytes = wrap_changes(ChangeHeader{kChangesClass, kChangesFormatVersion, out.base, out.revision}, payload);
    return out;
  }

  std::uint64_t apply_changes(const std::uint8_t* data, std::size_t size) override {
    std::lock_guard<std::mutex> lock(map_mutex_);
    UnwrappedChanges in = unwrap_changes(data, size, kChangesClass, kChangesFormatVersion);
    check_change_base(in.header, held_revision_);
    IncomingOctree incoming = read_payload(in.payload, in.header.base == 0, tree_->getResolution());
    if (incoming.tree) {
      replace_tree(std::move(incoming.tree));
    } else {
      for (const LeafValue& leaf : incoming.leaves) tree_->setNodeValue(leaf.key, leaf.log_odds, false);
      note_changes();
      if (publishing_ && tree_->size() > 0) refresh_edt();  // as integrate() does
    }
    held_revision_ = in.header.revision;
    return held_revision_;
  }

  std::size_t memory_bytes() const override {
    std::lock_guard<std::mutex> lock(map_mutex_);
    return tree_->memoryUsage() + (edt_ ? edt_bytes(layout_, level_) : 0);
  }

 private:
  /// The box of the map's known voxels, grown by `pad` on every side.
  Aabb map_bounds(double pad = 0.0) const {
    double x0, y0, z0, x1, y1, z1;
    tree_->getMetricMin(x0, y0, z0);
    tree_->getMetricMax(x1, y1, z1);
    return Aabb{Vec3(x0, y0, z0) - Vec3::Constant(pad), Vec3(x1, y1, z1) + Vec3::Constant(pad)};
  }

  /// Takes the tree's changes since the last call (map_mutex_ held): the EDT's cells to
  /// classify again (when there is an EDT: a new one reads the whole tree) and a new map
  /// revision in the change log.
  void note_changes() {
    std::vector<octomap::OcTreeKey> keys;
    keys.reserve(tree_->numChangesDetected());
    for (auto it = tree_->changedKeysBegin(), end = tree_->changedKeysEnd(); it != end; ++it) {
      keys.push_back(it->first);
      if (edt_) edt_pending_.insert(it->first);
    }
    tree_->resetChangeDetection();
    if (keys.empty()) return;
    ++map_revision_;
    change_log_.record(map_revision_, std::move(keys));
  }

  /// A full export applied (map_mutex_ held): `tree` replaces the map, with this source's
  /// occupancy settings, and the EDT is computed from it again.
  void replace_tree(std::unique_ptr<octomap::OcTree> tree) {
    tree->setProbHit(tree_->getProbHit());
    tree->setProbMiss(tree_->getProbMiss());
    tree->setClampingThresMin(tree_->getClampingThresMin());
    tree->setClampingThresMax(tree_->getClampingThresMax());
    tree->setOccupancyThres(tree_->getOccupancyThres());
    tree->enableChangeDetection(true);
    tree_ = std::move(tree);
    limits_.source = "a full export";
    ++map_revision_;
    change_log_.reset(map_revision_);  // this source's own changes start again from here
    edt_.reset();
    edt_pending_.clear();
    whole_map_stale_ = true;
    if (following_region_) {
      rebuild_edt(last_region_, true);
    } else if (publishing_ && tree_->size() > 0) {
      refresh_edt();
    }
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
      rebuild_edt(fixed_bounds_.empty() ? map_bounds(limits_.max_distance) : fixed_bounds_, false);
    }
  }

  /// Whether the grid holds `box` (up to a quarter cell, as plan_edt() in edt_plan.hpp rounds).
  bool grid_covers(const Aabb& box) const {
    Aabb grid = layout_.bounds();
    grid.min.array() -= 0.25 * layout_.resolution;
    grid.max.array() += 0.25 * layout_.resolution;
    return grid.contains(box.min) && grid.contains(box.max);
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

  bool rolling() const { return limits_.rolling_margin > 0.0; }

  /// Computes the EDT over `box` (around_region: the rolling box around a region of interest,
  /// see plan_edt in edt_plan.hpp) at the finest level that fits the memory limit, and publishes it.
  void rebuild_edt(const Aabb& box, bool around_region) {
    const auto start = Clock::now();
    const EdtPlan plan = choose_plan(*tree_, limits_, box, around_region);
    fine_bytes_ = plan_edt(*tree_, limits_, box, 0, around_region).bytes;
    if (plan.level > 0 && (plan.level != level_ || edt_builds_ == 0)) {
      spdlog::warn("{}: map {}: the EDT at the map's {} m would need {} MiB, more than max_edt_memory_mb = {}; "
                   "serving it at {} m ({} voxels per cell side, {} MiB): a cell holding any occupied voxel "
                   "is an obstacle, one not observed entirely free is unknown",
                   limits_.origin, limits_.source, tree_->getResolution(), mib_text(fine_bytes_), mib(limits_.memory_limit),
                   plan.layout.resolution, 1 << plan.level, mib_text(plan.bytes));
    } else if (plan.level == 0 && level_ > 0) {
      spdlog::info("{}: map {}: the EDT is back at the map's {} m", limits_.origin, limits_.source, tree_->getResolution());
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
    edt_ = std::make_unique<CellEdt>(limits_.max_distance / layout_.resolution, layout_,
                                     [&](std::size_t i) { return is_obstacle(state_[i]); });
    // The grid was read from the whole tree: from now on only changes matter.
    edt_pending_.clear();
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
    for (const octomap::OcTreeKey& key : edt_pending_) {
      int c[3];
      bool inside = true;
      for (int a = 0; a < 3; ++a) {
        c[a] = int(std::floor(double(int(key[a]) - offset) / cell)) - layout_.first_voxel[a];
        inside = inside && c[a] >= 0 && c[a] < layout_.size[a];
      }
      if (inside) changed.push_back(layout_.index(c[0], c[1], c[2]));
    }
    edt_pending_.clear();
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
    const float res = float(layout_.resolution), half = 0.5f * res, cap = float(limits_.max_distance);
    // What a free cell reads: its centre's distance to the nearest obstacle cell centre less
    // free_offset. A voxel of the map is all obstacle, so half a voxel gives the distance to its
    // faces. A coarser cell may hold a single occupied voxel in its corner nearest to the query,
    // so half its diagonal: the distance to the cell's circumscribed sphere, a lower bound of the
    // distance to the occupied voxels in it (half a cell would overstate it by up to 0.37 cell
    // diagonally).
    const float free_offset = level_ == 0 ? half : half * std::sqrt(3.0f);
    std::vector<float> distance(layout_.cells());
    std::vector<std::uint8_t> blocked(layout_.cells());
    // Nearest obstacles as 16-bit cell offsets (a finer map than their range queries its
    // interpolated distances everywhere).
    const bool with_nearest = cap / res < float(std::numeric_limits<std::int16_t>::max());
    std::vector<NearestObstacle> nearest(with_nearest ? layout_.cells() : 0);
    for (int z = 0; z < n.z(); ++z)
      for (int y = 0; y < n.y(); ++y)
        for (int x = 0; x < n.x(); ++x) {
          const std::size_t i = layout_.index(x, y, z);
          // The library saturates near, not at, its maximum distance.
          const float d = std::min(edt_->distance(x, y, z) * res, cap);
          distance[i] = d - free_offset;
          if (with_nearest && d < cap) nearest[i] = edt_->nearest(x, y, z);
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
    if (pad_ > 0) {
      distance = crop_to_served(distance);
      known = crop_to_served(known);
      if (with_nearest) nearest = crop_to_served(nearest);
    }
    ++revision_;
    std::ostringstream s;
    s << "octomap_field: " << limits_.source << ", OcTree " << tree_->getResolution() << " m, " << tree_->getNumLeafNodes()
      << " leaves; EDT " << n.x() << " x " << n.y() << " x " << n.z() << " cells";
    if (level_ > 0) {
      s << " of " << layout_.resolution << " m, coarser than the map (" << (1 << level_)
        << " voxels per cell side: the EDT at " << tree_->getResolution() << " m would need about "
        << mib_text(fine_bytes_) << " MiB, more than max_edt_memory_mb = " << mib(limits_.memory_limit)
        << "; free distances less half a cell diagonal)";
    }
    if (following_region_) {
      s << " (rolling, margin " << limits_.rolling_margin << " m) serving " << served_.size.x() << " x " << served_.size.y()
        << " x " << served_.size.z();
    } else if (rolling()) {
      s << " (rolling, margin " << limits_.rolling_margin << " m, no region of interest yet: the whole map)";
    }
    s << " over [" << served_.bounds().min.transpose() << "] .. [" << served_.bounds().max.transpose()
      << "], max distance " << limits_.max_distance << " m, unknown space "
      << (policy_ == UnknownPolicy::kOccupied ? "occupied" : policy_ == UnknownPolicy::kFree ? "free" : "fixed");
    if (policy_ == UnknownPolicy::kFree && unknown_margin_ > 0.0) s << " less a " << unknown_margin_ << " m margin";
    if (policy_ == UnknownPolicy::kFree && std::isfinite(unknown_max_distance_))
      s << ", at most " << unknown_max_distance_ << " m";
    s << "; load " << load_ms_ << " ms, EDT build " << edt_build_ms_ << " ms (" << edt_builds_ << " builds), last update "
      << edt_update_ms_ << " ms, inside distances " << inside_ms_ << " ms";
    auto grid = std::make_shared<const EdtGrid>(served_, std::move(distance), std::move(known), std::move(nearest), policy_,
                                                unknown_distance_, unknown_margin_, unknown_max_distance_,
                                                cap - free_offset, revision_, s.str());
    std::lock_guard<std::mutex> lock(snapshot_mutex_);
    snapshot_ = std::move(grid);
    serves_region_ = following_region_;
    served_inner_ = served_.bounds();
    served_inner_.min.array() += layout_.resolution;
    served_inner_.max.array() -= layout_.resolution;
  }

  /// The served cells of a per-cell array over the EDT grid (x fastest, then y, then z; the EDT
  /// grid has pad_ cells more on each side).
  template <class T>
  std::vector<T> crop_to_served(const std::vector<T>& cells) const {
    std::vector<T> out(served_.cells());
    const Eigen::Vector3i& m = served_.size;
    for (int z = 0; z < m.z(); ++z)
      for (int y = 0; y < m.y(); ++y) {
        const std::size_t from = layout_.index(pad_, y + pad_, z + pad_), to = served_.index(0, y, z);
        std::copy_n(cells.begin() + std::ptrdiff_t(from), m.x(), out.begin() + std::ptrdiff_t(to));
      }
    return out;
  }

  EdtLimits limits_;  ///< the EDT's settings, its parameters' origin and the map's source
  UnknownPolicy policy_;
  double unknown_distance_;
  double unknown_margin_;
  double unknown_max_distance_;
  double max_range_;
  double min_range_;
  bool discretize_;
  bool free_rays_;
  std::atomic<bool> following_region_{false};  ///< a region of interest was set: the EDT box is built around it
  bool whole_map_stale_ = true;    ///< rolling, before any region: the tree changed since the last EDT update
  Aabb last_region_;               ///< the region of interest the rolling box was last built around
  Aabb fixed_bounds_;  ///< empty: the EDT box follows the map (or the region of interest)

  mutable std::mutex map_mutex_;  ///< guards the tree, the EDT and publishing_
  bool publishing_ = true;  ///< off: integrate() updates the tree only (MapUpdater::set_publishing)
  std::unique_ptr<octomap::OcTree> tree_;
  std::unique_ptr<CellEdt> edt_;  ///< distance of every cell to the nearest obstacle cell
  octomap::KeySet edt_pending_;   ///< leaves changed since the EDT's last update (note_changes)
  std::uint64_t map_revision_ = 1;   ///< counts the tree's changes (1: as created or loaded)
  std::uint64_t held_revision_ = 0;  ///< the exporter's revision the applied changes brought it to
  ChangeLog change_log_;             ///< the keys each revision changed, for export_changes
  EdtGridLayout layout_;
  int level_ = 0;  ///< the EDT's cells are 2^level_ voxels per side (0: the map's voxels)
  std::size_t fine_bytes_ = 0;  ///< what the EDT would need at level 0, when level_ > 0
  int pad_ = 0;             ///< cells computed beyond the served box on every side
  EdtGridLayout served_;    ///< the published cells: layout_ without pad_ cells on each side
  std::vector<CellState> state_;  ///< per cell of layout_
  std::uint64_t revision_ = 0;
  double load_ms_ = 0.0, edt_build_ms_ = 0.0, edt_update_ms_ = 0.0, inside_ms_ = 0.0;
  int edt_builds_ = 0;

  mutable std::mutex snapshot_mutex_;  ///< guards snapshot_, serves_region_ and served_inner_
  FieldPtr snapshot_;
  bool serves_region_ = false;  ///< snapshot_ serves the box around a region of interest
  Aabb served_inner_;           ///< then: the served box less a cell, where it interpolates exactly
};

}  // namespace
}  // namespace c3to::octomap_field

C3TO_PLUGIN("octomap_field",
            c3to::make_class<c3to::FieldSource, c3to::octomap_field::OctomapFieldSource>(
                "octomap_field", "OctoMap OcTree with signed DynamicEDT3D distances to its voxel boxes (.bt/.ot, integrates clouds)"),
            c3to::octomap_field::octree_inspector_class())
