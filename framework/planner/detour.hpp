#pragma once
// The detours of a plan (PlannerOptions::detours): via points beside the closest sample of a
// trajectory that did not keep the clearance, and the waypoints bent through one of them.

#include "planner/start_goal.hpp"

#include <vector>

namespace c3to::planner {

/// Where a failed trajectory came closest to an obstacle, and the rules for a via point there.
struct DetourQuery {
  Vec3 start = Vec3::Zero();       ///< the plan's start, world frame (the local origin)
  Vec3 closest = Vec3::Zero();     ///< the failed trajectory's closest sample, world frame
  Vec3 tangent = Vec3::UnitX();    ///< the trajectory's unit direction there
  const DistanceField* field = nullptr;
  const std::vector<Vec3>* path = nullptr;  ///< the global path's waypoints (null or empty: no check)
  Vec3 window_size = Vec3::Ones();          ///< the pipeline's local_window_size
  double robot_radius = 0.0;
  bool unknown_is_free = false;
  int detours = 0;                 ///< how many directions to try (PlannerOptions::detours, at most 4)
  double clearance = 0.0;          ///< PlannerOptions::detour_clearance, beyond robot_radius
  double max_offset = 0.1;         ///< PlannerOptions::detour_max_offset
};

/// A query with the pipeline's and the options' rules (start, closest, tangent, field and path unset).
DetourQuery detour_query(const PipelineConfig& config, const PlannerOptions& options);

/// Via points, local frame, in order of preference: level across the trajectory on the side the
/// field's gradient points to (away from the obstacle), on the far side, then above or below
/// (away first); at most one per direction. Each is the first point, marching out from the
/// closest sample in 0.1 m steps up to max_offset, whose distance is at least robot_radius +
/// clearance; the march stops at the local window's border around the start, at unknown space
/// (unless unknown is free) and where the window around the point (90 %) would no longer hold
/// the path's point nearest to it.
std::vector<Vec3> detour_vias(const DetourQuery& query, FieldScratch& scratch);

/// Where a via point for the failed trajectory's `tau` goes among waypoints with chord taus
/// `taus`: the index of the first waypoint at or beyond it (the last one at most).
std::size_t via_index(const std::vector<double>& taus, double tau);

/// The waypoints of a detour: waypoints[0, at), the via point, then (unless `to_via`, a detour
/// that ends at its via point) waypoints[at, end).
std::vector<Vec3> detour_waypoints(const std::vector<Vec3>& waypoints, std::size_t at, const Vec3& via, bool to_via);

}  // namespace c3to::planner
