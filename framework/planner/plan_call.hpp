#pragma once
// What one Planner::plan() call works on, shared by the steps of a plan (start check, goal
// selection, fit, validation, verdict). Each step either lets the plan go on (returns true) or
// ends it with a status (returns fail()).

#include "c3to/planner.hpp"

#include <string>
#include <utility>

namespace c3to::planner {

struct PlanCall {
  const Vec3& start;                      // = state.position, world frame
  const GlobalPath& path;
  const DistanceField& field;             // the planning field (Planner: counting every query)
  PlanResult& r;
  const VehicleState& state;
  bool fixed_start;                       // honour the state's velocity and acceleration (else the paper's free start)
  const WarmStart& warm;
  const DistanceField* validation_field;  // decides where it observed (null: the planning field alone)
  bool detour_to_via;                     // detours may end at their via point (PlanRequest)
  int nearest = -1;                       // the path waypoint nearest the start (select_goal)
};

/// Ends a plan with `status`; returns false for the step's `return fail(...)`.
inline bool fail(PlanResult& r, PlanStatus status, std::string message) {
  r.status = status;
  r.message = std::move(message);
  return false;
}

/// "0.300 m" and "[x, y, z]" (three decimals) for the plan's messages.
std::string metres(double value);
std::string position(const Vec3& p);

}  // namespace c3to::planner
