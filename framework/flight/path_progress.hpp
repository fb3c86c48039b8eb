#pragma once
// Progress along the global path: the path length left from the vehicle's projection onto the
// path to its end. Unlike the straight-line distance to the goal it shrinks along a path that
// turns away from the goal or loops back near its start, so a stall rule built on it does not
// call a vehicle that follows such a path stuck.

#include "c3to/types.hpp"

#include <vector>

namespace c3to::flight {

/// The index of the waypoint of `path` (not empty) nearest `position` (the planner's own rule
/// for the waypoint a local plan starts from).
std::size_t nearest_waypoint(const std::vector<Vec3>& path, const Vec3& position);

class PathProgress {
 public:
  /// Starts on `path` (at least one waypoint) from `position`: the projection is the path's
  /// nearest point to it.
  void reset(const std::vector<Vec3>& path, const Vec3& position);

  /// Moves the projection to the path's point nearest `position` among those no more than
  /// `reach_m` of arc behind or ahead of the current projection, so that a loop's later leg
  /// passing near the vehicle is not mistaken for progress (nor its earlier leg for a step
  /// back). Returns the path length left.
  double update(const Vec3& position, double reach_m);

  /// The part of the path a local plan from the projection may aim at: from the start of the
  /// projection's segment along the path up to and including the first waypoint outside
  /// `window` once the path has been inside it (the rest of the path when it never is: the
  /// vehicle was carried off it and must find its way back). A local goal taken from it lies on the stretch the
  /// vehicle reaches along the path inside the window: never on a leg the path flew already, nor
  /// on a later leg that passes near the vehicle (beyond a wall, on a loop) after leaving it.
  std::vector<Vec3> ahead(const Aabb& window) const;

  double remaining() const { return length_ - arc_; }
  double length() const { return length_; }
  /// Arc length of the projection from the path's start.
  double arc() const { return arc_; }
  /// The projection: the path's point at arc().
  Vec3 point() const;

 private:
  /// The nearest point to `position` of the path's arc [from, to]: its arc length.
  double nearest_arc(const Vec3& position, double from, double to) const;

  std::vector<Vec3> waypoints_;
  std::vector<double> cumulative_;  // arc length at each waypoint
  double length_ = 0.0, arc_ = 0.0;
};

}  // namespace c3to::flight
