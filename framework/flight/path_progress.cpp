#include "path_progress.hpp"

#include "c3to/error.hpp"

#include <algorithm>
#include <limits>

namespace c3to::flight {

std::size_t nearest_waypoint(const std::vector<Vec3>& path, const Vec3& position) {
  std::size_t nearest = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if ((path[i] - position).squaredNorm() < (path[nearest] - position).squaredNorm()) nearest = i;
  }
  return nearest;
}

void PathProgress::reset(const std::vector<Vec3>& path, const Vec3& position) {
  if (path.empty()) throw Error("path progress: the path has no waypoints");
  waypoints_ = path;
  cumulative_.assign(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) cumulative_[i] = cumulative_[i - 1] + (path[i] - path[i - 1]).norm();
  length_ = cumulative_.back();
  arc_ = nearest_arc(position, 0.0, length_);
}

double PathProgress::update(const Vec3& position, double reach_m) {
  arc_ = nearest_arc(position, std::max(0.0, arc_ - reach_m), std::min(length_, arc_ + reach_m));
  return remaining();
}

Vec3 PathProgress::point() const {
  std::size_t i = 0;
  while (i + 2 < cumulative_.size() && cumulative_[i + 1] <= arc_) ++i;
  if (i + 1 == waypoints_.size()) return waypoints_[i];
  const double span = cumulative_[i + 1] - cumulative_[i];
  return span > 0.0 ? Vec3(waypoints_[i] + (arc_ - cumulative_[i]) / span * (waypoints_[i + 1] - waypoints_[i]))
                    : waypoints_[i];
}

std::vector<Vec3> PathProgress::ahead(const Aabb& window) const {
  // The segment the projection lies on begins at the last waypoint at or before it.
  std::size_t first = 0;
  while (first + 1 < cumulative_.size() && cumulative_[first + 1] <= arc_) ++first;
  // The stretch ends at the first waypoint outside the window once the path has been in it; a
  // vehicle carried off the path, with none of it in its window, keeps the rest of the path to
  // find its way back to.
  std::size_t last = first;
  bool entered = window.contains(waypoints_[first]);
  while (last + 1 < waypoints_.size()) {
    ++last;
    if (window.contains(waypoints_[last])) {
      entered = true;
    } else if (entered) {
      break;
    }
  }
  return std::vector<Vec3>(waypoints_.begin() + static_cast<std::ptrdiff_t>(first),
                           waypoints_.begin() + static_cast<std::ptrdiff_t>(last) + 1);
}

double PathProgress::nearest_arc(const Vec3& position, double from, double to) const {
  if (waypoints_.size() == 1) return 0.0;
  double best_arc = from, best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < waypoints_.size(); ++i) {
    const double s0 = cumulative_[i], s1 = cumulative_[i + 1];
    if (s1 < from || s0 > to) continue;
    const Vec3 a = waypoints_[i], ab = waypoints_[i + 1] - a;
    const double span = s1 - s0;
    // The segment's part inside [from, to], as fractions of it.
    const double lo = span > 0.0 ? std::clamp((from - s0) / span, 0.0, 1.0) : 0.0;
    const double hi = span > 0.0 ? std::clamp((to - s0) / span, 0.0, 1.0) : 0.0;
    const double along = ab.squaredNorm() > 0.0 ? std::clamp((position - a).dot(ab) / ab.squaredNorm(), lo, hi) : lo;
    const double d = (a + along * ab - position).squaredNorm();
    if (d < best) {
      best = d;
      best_arc = s0 + along * span;
    }
  }
  return best_arc;
}

}  // namespace c3to::flight
