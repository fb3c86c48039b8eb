#pragma once
// Clearance along a straight segment, checked on the distance field itself.
//
// A Euclidean distance field is 1-Lipschitz: it changes by at most the distance moved. So for
// two points p, q a distance l apart, every point of the segment between them keeps at least
//   (d(p) + d(q) - l) / 2,
// and a piece whose bound reaches `required` is proven safe without another query. Where the
// bound is inconclusive, SegmentChecker bisects: it queries the midpoints of all inconclusive
// pieces of a segment in one batched DistanceField::evaluate per level and recurses on the
// halves, until every piece is proven, a queried point is closer than `required` (a real
// violation), or a piece of length <= `spacing` is still inconclusive. Hence, on a 1-Lipschitz
// field:
//  - an accepted segment keeps `required` at every point, not only at the queried ones;
//  - a rejected segment has a queried point closer than required + spacing / 2 (both ends of
//    the last piece at least required + l/2 would have proven it): a segment that keeps
//    required + spacing / 2 everywhere is never rejected.
// The field is queried only near obstacles, where the bounds from the points already known are
// not enough; in open space the grid's own samples prove a segment.

#include <c3to/distance_field.hpp>

#include <cstddef>
#include <limits>
#include <vector>

namespace c3to::global_planners {

/// Whether a point of this status may be flown through: observed space, or, when unknown_is_free,
/// space the field knows nothing of — unknown, or outside its bounds (a rolling EDT box serves
/// only the space round the vehicle; beyond it the map is as unknown as unseen space).
inline bool status_passable(PointStatus status, bool unknown_is_free) {
  return status == PointStatus::kObserved || (unknown_is_free && status != PointStatus::kObserved);
}

/// The tightest place a rejected check saw: its clearance and where it is. A place blocked by its
/// status (unknown space without unknown_is_free, outside the field) has clearance -infinity.
struct Narrowest {
  double clearance = std::numeric_limits<double>::infinity();
  Vec3 where = Vec3::Zero();
  PointStatus status = PointStatus::kObserved;

  void take(double d, const Vec3& p, PointStatus s) {
    if (d < clearance) {
      clearance = d;
      where = p;
      status = s;
    }
  }
};

/// A part [t0, t1] of the segment a + t (b - a) still to be proven, with the field's distance at
/// its ends when known (a cell centre's grid value, or a point already queried).
struct Piece {
  double t0 = 0.0, t1 = 1.0;
  double d0 = 0.0, d1 = 0.0;
  bool known0 = false, known1 = false;
};

class SegmentChecker {
 public:
  /// `field` may be null for a checker that is never asked (has_field() says so).
  SegmentChecker(const DistanceField* field, double required, double spacing, bool unknown_is_free)
      : field_(field), required_(required), spacing_(spacing), unknown_is_free_(unknown_is_free) {}

  /// Proves the pieces of the segment a -> b (see the file comment). Returns true when every
  /// piece keeps `required`; else false, with the tightest place seen merged into *narrowest.
  /// Needs a field. `pieces` is used as scratch space (its content is undefined afterwards).
  bool check(const Vec3& a, const Vec3& b, std::vector<Piece>& pieces, Narrowest* narrowest) const;
  /// The field at one point; true when it is passable and keeps `required`. Needs a field.
  bool sample(const Vec3& p, double* distance, PointStatus* status) const;

  bool has_field() const { return field_ != nullptr; }
  double required() const { return required_; }
  double spacing() const { return spacing_; }
  /// Points queried from the field so far (for the plan's message and measurements).
  std::size_t field_points() const { return field_points_; }

 private:
  /// Evaluates the field at a + t (b - a) for every t; distances and statuses into dist_/status_.
  void query(const Vec3& a, const Vec3& b, const std::vector<double>& ts) const;

  const DistanceField* field_;
  double required_, spacing_;
  bool unknown_is_free_;
  // Per-plan scratch (a checker belongs to one plan() call, so no locking).
  mutable Points points_;
  mutable std::vector<double> ts_;
  mutable std::vector<Piece> split_;
  mutable FieldSamples samples_;
  mutable std::size_t field_points_ = 0;
};

}  // namespace c3to::global_planners
