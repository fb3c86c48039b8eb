// FlightOptions' table and its validation (c3to/flight.hpp): the ranges fly(), a bench file's
// `flight:` block and their documentation share.

#include "c3to/flight.hpp"

#include "c3to/error.hpp"

#include <cmath>

namespace c3to {

const OptionTable<FlightOptions>& flight_option_table() {
  static const OptionTable<FlightOptions> table = [] {
    using O = FlightOptions;
    OptionTable<O> t;
    t.add("step_s", &O::step_s, "s", "simulated seconds per follower step").above(0.0).max(1.0);
    t.add("replanning_period_s", &O::replanning_period_s, "s", "seconds between plans, at least step_s")
        .above(0.0)
        .max(kMaxReplanningPeriod);
    t.add("max_time_s", &O::max_time_s, "s", "simulated time limit").above(0.0).max(kMaxFlightTime);
    t.add("nominal_speed", &O::nominal_speed, "m/s", "the planner's nominal speed").above(0.0).max(kMaxSpeed);
    t.add("goal_tolerance_m", &O::goal_tolerance_m, "m", "distance to the path's last waypoint that reaches the goal")
        .above(0.0);
    t.add("lidar_rate_hz", &O::lidar_rate_hz, "Hz", "LiDAR scans per second, at most one per step").above(0.0);
    t.add("braking_deceleration", &O::braking_deceleration, "m/s^2",
          "deceleration of a braking manoeuvre without a dynamic_limits term")
        .above(0.0);
    t.add("detour_to_via", &O::detour_to_via, "", "a plan may end at a detour's via point short of the local goal");
    t.add("detour_to_via_when_stuck", &O::detour_to_via_when_stuck, "",
          "failed plans at rest after which a plan may end at a detour's via point (0: never)")
        .range(0, 1000);
    t.add("teacher_guard", &O::teacher_guard, "", "the field's teacher validates every trajectory where it observed");
    t.add("nearer_goal_attempts", &O::nearer_goal_attempts, "",
          "plans towards nearer waypoints when a plan's trajectory fails (0: the paper's one plan)")
        .range(0, 8);
    t.add("global_replan_when_stuck", &O::global_replan_when_stuck, "",
          "failed plans at rest after which the global path is planned again (0: never)")
        .range(0, 1000);
    t.add("replan_when_invalidated", &O::replan_when_invalidated, "",
          "a scan that shows the plan being flown unsafe brings the next plan forward (false: plans at the period only)");
    t.add("v_max", &O::v_max, "m/s", "speed limit without a dynamic_limits term").above(0.0);
    t.add("a_max", &O::a_max, "m/s^2", "acceleration limit without a dynamic_limits term").above(0.0);
    t.add("stall_time_s", &O::stall_time_s, "s", "time within which the path left must shrink").above(0.0);
    t.add("stall_progress_m", &O::stall_progress_m, "m", "how much the path left must shrink in stall_time_s")
        .above(0.0);
    t.add("prior_survey_m", &O::prior_survey_spacing_m, "m",
          "metres between the prior map's survey poses along the path (0: no survey)")
        .min(0.0);
    t.add("global_planning_margin_m", &O::global_planning_margin_m, "m",
          "growth of a goal-only scenario's global planning box around start and goal")
        .min(0.0);
    t.add("warm_start", &O::warm_start, "", "each plan starts from the unflown part of the previous one");
    return t;
  }();
  return table;
}

void check_flight_options(const FlightOptions& o, const std::string& origin) {
  flight_option_table().check(o, origin);
  // Plans and scans happen on whole follower steps: a period shorter than one step (a rate
  // above one per step) would silently become one step.
  const auto refuse = [&](const char* name, const ParamSpec& expected, double got, const std::string& why) {
    throw Error(origin + ": '" + name + "' must be " + expected.expectation() + " (" + why + "), got " +
                to_text(ParamValue(got)));
  };
  const std::string per_step = "step_s is " + to_text(ParamValue(o.step_s)) + " s";
  if (o.replanning_period_s < o.step_s) {
    refuse("replanning_period_s", ParamSpec().range(o.step_s, kMaxReplanningPeriod), o.replanning_period_s,
           per_step + ", at most one plan per step");
  }
  if (o.lidar_rate_hz > 1.0 / o.step_s) {
    refuse("lidar_rate_hz", ParamSpec().above(0.0).max(1.0 / o.step_s), o.lidar_rate_hz,
           per_step + ", at most one scan per step");
  }
  if (!(o.braking_jerk > 0.0)) {
    throw Error(origin + ": 'braking_jerk' must be > 0 m/s^3 (infinite: no jerk limit), got " +
                to_text(ParamValue(o.braking_jerk)));
  }
}

}  // namespace c3to
