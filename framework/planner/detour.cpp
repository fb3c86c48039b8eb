#include "planner/detour.hpp"

#include <algorithm>
#include <cmath>

namespace c3to::planner {

namespace {

/// From a via point the path must stay in reach: the local window around it (90 %, a margin for
/// the way there) holds the path's point nearest to it (on its segments: a sparse path's
/// waypoints may all lie far away), else the next plan has no goal.
bool keeps_path_in_window(const std::vector<Vec3>* waypoints, const Vec3& window_size, const Vec3& via) {
  if (waypoints == nullptr || waypoints->empty()) return true;
  const std::vector<Vec3>& path = *waypoints;
  Vec3 nearest = path.front();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec3 ab = path[i + 1] - path[i];
    const double along = ab.squaredNorm() > 0.0 ? std::clamp((via - path[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    const Vec3 point = path[i] + along * ab;
    if ((point - via).squaredNorm() < (nearest - via).squaredNorm()) nearest = point;
  }
  return Aabb::from_centre(via, 0.9 * window_size).contains(nearest);
}

}  // namespace

DetourQuery detour_query(const PipelineConfig& config, const PlannerOptions& options) {
  DetourQuery query;
  query.window_size = config.local_window_size;
  query.robot_radius = config.robot_radius;
  query.unknown_is_free = config.unknown_is_free;
  query.detours = options.detours;
  query.clearance = options.detour_clearance;
  query.max_offset = options.detour_max_offset;
  return query;
}

std::vector<Vec3> detour_vias(const DetourQuery& q, FieldScratch& scratch) {
  std::vector<Vec3> vias;
  Points& points = scratch.points;
  FieldSamples& samples = scratch.samples;
  points.resize(3, 1);
  points.col(0) = q.closest;
  q.field->evaluate(points, samples, true);
  // Level sides first: a LiDAR's rings see beside the vehicle, seldom above or below it (as
  // the goal selector's side search).
  Vec3 side = q.tangent.cross(Vec3::UnitZ());
  if (side.norm() < 1e-6) side = q.tangent.cross(Vec3::UnitX());
  side.normalize();
  Vec3 up = side.cross(q.tangent).normalized();
  const Vec3 gradient = samples.gradient.col(0).allFinite() ? Vec3(samples.gradient.col(0)) : Vec3::Zero();
  if (gradient.dot(side) < 0.0) side = -side;
  if (gradient.dot(up) < 0.0) up = -up;
  const Vec3 directions[] = {side, -side, up, -up};
  const double step = 0.1;
  const int steps = static_cast<int>(std::ceil(q.max_offset / step));
  const Aabb window = Aabb::from_centre(q.start, q.window_size);
  const double wanted = q.robot_radius + q.clearance;
  for (int d = 0; d < std::min(q.detours, 4); ++d) {
    points.resize(3, steps);
    for (int k = 0; k < steps; ++k) points.col(k) = q.closest + (k + 1) * step * directions[d];
    q.field->evaluate(points, samples, false);
    for (int k = 0; k < steps; ++k) {
      const bool known = samples.status[static_cast<std::size_t>(k)] == PointStatus::kObserved || q.unknown_is_free;
      if (!window.contains(points.col(k)) || !known || !keeps_path_in_window(q.path, q.window_size, points.col(k))) {
        break;
      }
      if (samples.distance[k] >= wanted) {
        vias.push_back(points.col(k) - q.start);
        break;
      }
    }
  }
  return vias;
}

std::size_t via_index(const std::vector<double>& taus, double tau) {
  std::size_t i = 0;
  while (i + 1 < taus.size() && taus[i] < tau) ++i;
  return i;
}

std::vector<Vec3> detour_waypoints(const std::vector<Vec3>& waypoints, std::size_t at, const Vec3& via, bool to_via) {
  const auto before = waypoints.begin() + static_cast<std::ptrdiff_t>(at);
  std::vector<Vec3> bent(waypoints.begin(), before);
  bent.push_back(via);
  if (!to_via) bent.insert(bent.end(), before, waypoints.end());
  return bent;
}

}  // namespace c3to::planner
