#pragma once
// The distance field interface: a Euclidean signed distance (metres, negative inside obstacles)
// that the planner queries in batches. What each field means by inside, how exact it is and what
// it returns in unobserved space and outside its bounds: docs/fields.md. A field plugin checks
// itself against this contract with c3to/testing/field_conformance.hpp.

#include "c3to/error.hpp"
#include "c3to/interface_kind.hpp"
#include "c3to/types.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace c3to {

/// What a field knows about one queried point.
enum class PointStatus : std::uint8_t {
  kObserved = 0,  ///< the distance comes from observed data (or exact geometry)
  kUnknown = 1,   ///< inside the bounds but never observed; the distance follows the field's
                  ///< `unknown_space` parameter (occupied | free | fixed, docs/fields.md),
                  ///< never a silent 0 m
  kOutside = 2,   ///< outside bounds() or not finite; the distance is finite and documented per
                  ///< field (docs/fields.md): exact for exact geometry, else as unknown space
};

const char* to_string(PointStatus status);

/// Output of one batched query. `evaluate` sizes every member; gradients are left empty when
/// they were not asked for.
struct FieldSamples {
  Eigen::VectorXd distance;          ///< N signed distances in metres
  Eigen::Matrix3Xd gradient;         ///< 3 x N, d(distance)/d(point); empty when not requested
  std::vector<PointStatus> status;   ///< N statuses

  std::size_t size() const { return static_cast<std::size_t>(distance.size()); }
};

/// A distance field snapshot. Immutable once published: every method is const and safe to call
/// from several threads at once. Online backends publish a new snapshot instead of mutating one.
class DistanceField {
 public:
  virtual ~DistanceField() = default;

  /// Evaluates every column of `points`. Writes N distances and statuses and, when
  /// `with_gradients`, N gradients (unit length where the field is Euclidean, zero where it is
  /// undefined). Never leaves an entry unwritten; non-finite points get status kOutside.
  void evaluate(const Points& points, FieldSamples& out, bool with_gradients) const {
    const auto n = points.cols();
    out.distance.resize(n);
    out.status.resize(static_cast<std::size_t>(n));
    if (with_gradients) {
      out.gradient.resize(3, n);
    } else {
      out.gradient.resize(3, 0);
    }
    evaluate_batch(points, out, with_gradients);
  }

  /// Convenience for one point (slow path: prefer batches).
  double distance(const Vec3& p) const {
    FieldSamples s;
    evaluate(Points(p), s, false);
    return s.distance[0];
  }

  /// Region the field describes; queries outside get status kOutside.
  virtual Aabb bounds() const = 0;
  /// Increases whenever the content changes (a new snapshot has a larger revision).
  virtual std::uint64_t revision() const = 0;
  /// One line for logs and `c3to info`: backend, resolution, size.
  virtual std::string describe() const = 0;

 protected:
  /// Implementations fill the already-sized `out`.
  virtual void evaluate_batch(const Points& points, FieldSamples& out, bool with_gradients) const = 0;
};

using FieldPtr = std::shared_ptr<const DistanceField>;

/// What one `integrate` call did with its input, for counters and logs.
struct IntegrationReport {
  std::size_t points_used = 0;
  std::size_t points_rejected_non_finite = 0;
  std::size_t points_rejected_too_close = 0;       ///< closer to the sensor than the field's minimum range
  std::size_t points_rejected_too_far = 0;         ///< farther than the field's maximum range
  std::size_t points_rejected_outside_bounds = 0;  ///< outside the field's mapped region (bounds)
  std::size_t points_rejected_capacity = 0;  ///< skipped because the map reached its memory cap
  std::size_t free_rays_used = 0;     ///< free rays (integrate_with_free_rays) that cleared space
  std::size_t free_rays_ignored = 0;  ///< free rays not used: the field takes none (or they are
                                      ///< turned off), or the ray is non-finite, at the sensor, or
                                      ///< outside the field's bounds
  double time_ms = 0.0;
};

/// What a MapUpdater tells its snapshot listener each time it publishes a snapshot.
struct SnapshotNotice {
  FieldPtr field;               ///< the snapshot just published (what snapshot() now returns)
  std::uint64_t revision = 0;   ///< field->revision()
  std::string file;             ///< the file written for it, complete and renamed into place;
                                ///< empty when the backend writes no file
};

/// Called by a MapUpdater after each published snapshot, on the thread that published it.
using SnapshotListener = std::function<void(const SnapshotNotice&)>;

/// The optional mapping facet of a field backend: takes sensor data and publishes snapshots.
class MapUpdater {
 public:
  virtual ~MapUpdater() = default;
  /// Integrates a cloud in the world frame, observed from `sensor`. Throws c3to::Error for a
  /// pose with a non-unit quaternion; skips and counts non-finite or out-of-range points.
  virtual IntegrationReport integrate(const PointCloud& cloud, const Pose& sensor) = 0;
  /// Integrates one scan: the returns `cloud` as integrate() does, and the rays that returned
  /// nothing, each given by its end point in `free_ray_ends` (a simulated sensor's
  /// SensorScan::free_ray_ends: the point at its max_range). A free ray is evidence of free space
  /// from the sensor to min(its length, the field's own max_range) and marks no surface at its
  /// end (Voxblox's allow_clear, OctoMap's rays beyond maxrange). A field using them
  /// (voxel_esdf_field, octomap_field with `free_rays: true`, their default; siren_field hands
  /// them to its teacher) lets them turn unobserved space into observed free space, never clear
  /// what a return marked: a voxel a return of the same scan or the map holds as (near) a surface
  /// stays as it is. Without that evidence an open world (no floor, no walls: most rays return
  /// nothing) stays unobserved between its obstacles. The default ignores the free rays (counted
  /// in free_rays_ignored) and integrates `cloud` alone.
  virtual IntegrationReport integrate_with_free_rays(const PointCloud& cloud, const PointCloud& free_ray_ends,
                                                     const Pose& sensor) {
    IntegrationReport report = integrate(cloud, sensor);
    report.free_rays_ignored += free_ray_ends.size();
    return report;
  }
  /// Blocks until every integrated cloud is reflected in snapshot() (lock-step simulation).
  /// Backends that update synchronously return at once.
  virtual void wait_until_current() {}
  /// Registers `listener` (replacing any earlier one; an empty function removes it). It must
  /// return quickly and must not call integrate() or wait_until_current(). Backends that
  /// publish no notifications ignore it (default).
  virtual void set_snapshot_listener(SnapshotListener /*listener*/) {}
  /// Turns snapshot publishing off or on (default: on). While off, integrate() only updates the
  /// map and publishes nothing, so that a map built only to be saved (`c3to map`) does not pay
  /// for a distance transform nobody queries; turning it back on publishes the current map.
  /// Backends whose snapshots come cheaply with the map ignore it (default).
  virtual void set_publishing(bool /*on*/) {}
};

/// What FieldSource::export_changes returns: bytes that bring a source of the same class from
/// revision `base` to revision `revision`. The revisions count the exporting source's map
/// changes (one per integrate() that changed it, or per training round); they are its own and
/// need not equal its snapshots' DistanceField::revision() (a mapping node that publishes no
/// snapshots still counts them).
struct FieldChanges {
  /// The envelope (c3to/field_changes.hpp: magic, class name, the class's format version, base
  /// and new revision, payload length and checksum) and the class's payload.
  std::vector<std::uint8_t> bytes;
  std::uint64_t base = 0;      ///< what the receiver must hold; 0: a full export, which any source of the class applies
  std::uint64_t revision = 0;  ///< what the receiver holds after applying them (> base; == base when `bytes` is empty)
};

/// What a `field` plugin class creates: the source of the newest field snapshot.
class FieldSource {
 public:
  virtual ~FieldSource() = default;
  /// The newest published snapshot, without blocking; null only before the first one exists.
  virtual FieldPtr snapshot() const = 0;
  /// The mapping facet, or null for a static field (analytic, mesh, loaded file).
  virtual MapUpdater* map_updater() { return nullptr; }
  /// Hands over a second field source that this one learns from (the pipeline's
  /// `field.teacher`): the neural field forwards every cloud to its teacher and draws training
  /// samples from the teacher's snapshots. Sources that take no teacher throw c3to::Error.
  virtual void set_teacher(std::shared_ptr<FieldSource> /*teacher*/) {
    throw Error("this field takes no teacher");
  }
  /// Writes the current map to `path` in the backend's own format (e.g. .bt for OctoMap).
  /// Throws c3to::Error naming the file when it cannot, or when the backend has no file format.
  virtual void save(const std::string& path) const { throw Error(path + ": this field cannot be saved"); }
  /// Memory the backend holds for its map, in bytes (0 when negligible).
  virtual std::size_t memory_bytes() const { return 0; }
  /// Tells the source where the next queries will be: the region the planner works in (a
  /// flight passes the local window around the vehicle before each scan and each plan). A
  /// source whose distances cover a box smaller than its map (octomap_field with
  /// `rolling_margin` > 0) moves that box so that the next snapshot serves `region`; this may
  /// take the time of rebuilding the box, on the calling thread, and is free while `region`
  /// stays inside the served box. Throws c3to::Error for a non-finite or empty box. Default:
  /// ignored (sources that serve their whole map).
  virtual void set_region_of_interest(const Aabb& /*region*/) {}

  /// The change stream between two processes (a ROS mapping node and its planners, docs/ros.md):
  /// the map's changes since revision `since` of this source, which a source of the same class
  /// applies to itself (apply_changes) to hold the same distances and the same observed/unknown
  /// status. `since` 0 (or a revision older than the source still knows the changes of) gives
  /// a full export (base 0), so a receiver that joined late or missed some changes catches up
  /// from one; `since` equal to the current revision gives empty `bytes` (base and revision both
  /// `since`: nothing changed, nothing to send). A class may answer with a full export whenever
  /// it no longer knows the changes since `since` (siren_field always does: its network is
  /// small). What a class sends: voxel_esdf_field the snapshot copies (distance, observed) of
  /// the blocks republished since, which the receiver serves as they are; octomap_field the
  /// leaves that appeared or whose occupancy changed since (a full export is the whole octree);
  /// siren_field the network's weights and boxes. The bytes grow with what changed, not with
  /// the map. Thread safety: may be called while another thread integrates (it takes the map's
  /// lock for the copy). Throws c3to::Error when `since` is newer than this source's revision,
  /// or (default) when the class cannot export its changes.
  virtual FieldChanges export_changes(std::uint64_t since) const {
    (void)since;
    throw Error("this field cannot export its changes");
  }
  /// Applies bytes from export_changes of a source of the same class (and parameters: the same
  /// resolution) to this source, updates its distances (incrementally for changes, from scratch
  /// for a full export, which replaces the whole map) and publishes a new snapshot; a
  /// voxel_esdf_field that applied changes is a mirror, which serves snapshots and refuses to
  /// integrate, save or export. Returns the exporter's revision this source now holds. The bytes are checked
  /// before anything changes: another class, another format version, a base revision other
  /// than the one this source holds (unless a full export), truncated or corrupted bytes, or
  /// another resolution throw c3to::Error saying which, and leave the source as it was. Thread
  /// safety: as integrate(); snapshots already handed out stay valid. Default: throws
  /// c3to::Error (the class cannot apply changes).
  virtual std::uint64_t apply_changes(const std::uint8_t* data, std::size_t size) {
    (void)data;
    (void)size;
    throw Error("this field cannot apply changes");
  }
};

template <> struct InterfaceKind<FieldSource> { static constexpr const char* value = "field"; };

}  // namespace c3to
