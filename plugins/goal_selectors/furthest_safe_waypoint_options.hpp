#pragma once
// The options of the furthest_safe_waypoint goal selector, each bound once to its parameter in
// furthest_safe_waypoint_options(): the schema, the copy from parameters and the range check
// come from that table.

#include <c3to/option_table.hpp>

namespace c3to_goal_selectors {

struct FurthestSafeWaypointOptions {
  double min_clearance = 0.2;   ///< metres beyond the robot radius a safe goal keeps, >= 0
  double min_distance = 0.3;    ///< metres: closer waypoints are never chosen, >= 0
  double sample_spacing = 0.1;  ///< metres between path samples, >= 1e-3
  double side_search = 0.0;     ///< metres looked beside an unsafe furthest candidate, >= 0; 0: step back (the paper)
  bool back_to_path = false;    ///< off the window: aim at the window point nearest the path (not the paper)
  bool window_exit = true;      ///< the path's exit from the window is a candidate (not the paper)
  bool relax_path_end = true;   ///< the path's last waypoint needs robot_radius only, no min_clearance (not the paper)
};

inline const c3to::OptionTable<FurthestSafeWaypointOptions>& furthest_safe_waypoint_options() {
  using O = FurthestSafeWaypointOptions;
  static const c3to::OptionTable<O> table = [] {
    c3to::OptionTable<O> t;
    t.add("min_clearance", &O::min_clearance, "m",
          "margin beyond the robot radius: a waypoint is a safe goal when its field distance is at least "
          "robot_radius + min_clearance")
        .min(0.0);
    t.add("min_distance", &O::min_distance, "m", "waypoints closer than this to the vehicle are never chosen").min(0.0);
    t.add("sample_spacing", &O::sample_spacing, "m",
          "spacing of the path samples of the largest-clearance fallback and, with window_exit, of stepping back "
          "along the path's segments")
        .min(1e-3);
    t.add("side_search", &O::side_search, "m",
          "an unsafe furthest in-window waypoint is first replaced by the nearest safe point beside it "
          "(across the path, at most this far; left or right before up or down); with window_exit the furthest "
          "candidate may be the window exit point, which is looked beside the same way; 0 (default, the paper): "
          "step back along the path")
        .min(0.0);
    t.add("back_to_path", &O::back_to_path, "",
          "when the waypoint nearest the vehicle lies outside the local window, the goal is the point of the window "
          "(0.2 m inside its faces) nearest that waypoint, or the next along the path, if safe (status back_to_path); "
          "false (default, the paper): no_waypoint_in_window");
    t.add("window_exit", &O::window_exit, "",
          "true (default): where the path leaves the local window after its last in-window waypoint, the furthest "
          "candidate is the point where it crosses the window shrunk by 0.2 m (waypoint_index: the next waypoint), "
          "and stepping back tries the path's points every sample_spacing, not only its waypoints; when the waypoint "
          "nearest the vehicle is outside the window, the path starts at the point of a segment next to it nearest "
          "the vehicle, if in the window; so a sparse path has goals; false: the paper's furthest in-window "
          "waypoint, stepping back by waypoints");
    t.add("relax_path_end", &O::relax_path_end, "",
          "true (default): the path's last waypoint (the mission's goal; for a flight's nearer-goal attempt, the "
          "waypoint the attempt plans to) is a safe goal with robot_radius of field distance, without min_clearance: "
          "a goal placed beside it or behind it can never end the flight there "
          "(a goal 0.5 m above a floor, for a 0.4 m planning radius and 0.2 m min_clearance, would be circled "
          "until the flight stalls); false: the paper's rule for it too");
    return t;
  }();
  return table;
}

}  // namespace c3to_goal_selectors
