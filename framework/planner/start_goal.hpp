#pragma once
// The steps of a plan before any solve: the start check, goal selection and the waypoints the
// trajectory should pass on its way to the local goal.

#include "c3to/cost_term.hpp"
#include "planner/plan_call.hpp"

namespace c3to::planner {

/// Reused buffers for one-off field queries.
struct FieldScratch {
  Points points;
  FieldSamples samples;
};

/// The start is finite, in known space (unless the pipeline's unknown_is_free) and at least
/// robot_radius from obstacles, or outside them for an escape (`escape`: PlannerOptions::escape;
/// sets r.escape): otherwise no trajectory from it can pass validation. Sets r.start_clearance.
bool check_start(PlanCall& p, const PipelineConfig& config, bool escape, FieldScratch& scratch);

/// Goal selection in the local window around the start; sets p.nearest (the path waypoint
/// nearest the start, shared with collect_waypoints), r.goal and r.goal_selection_ms. Ends the
/// plan for a goal not found or not finite, and with kAtGoal when the start is the goal.
bool select_goal(PlanCall& p, const PipelineConfig& config, GoalSelector& selector);

/// context.waypoints: the in-window path waypoints from the nearest one (when still ahead of the
/// start) up to the goal's, local frame, ending with the goal; their chord taus, chord_length
/// and goal_is_final (the goal is the path's last waypoint).
void collect_waypoints(const PlanCall& p, PlanningContext& context);

/// Chord-length taus of context.waypoints (from the origin, the last exactly 1) and
/// context.chord_length.
void set_waypoint_taus(PlanningContext& context);

}  // namespace c3to::planner
