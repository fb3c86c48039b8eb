# A flight on the exact field of the scenario's ground truth (the oracle: no mapping), with the
# flight pipelines' planner (c3to fly --pipeline ...). It differs from the paper's ceres.yaml in
# what a closed loop needs: the barrier samples every 0.25 m of arc, and a small jerk_smoothness
# term. Each plan is flown only for the replanning period (0.5 s) from the vehicle's state; from
# a slow start the paper's terms pick a trajectory that barely moves at first and sprints at the
# end, which the time scale must stretch to keep within a_max, so the vehicle crept and stalled.
# The jerk term spreads the acceleration over the plan and the vehicle makes way in every period.
field: {plugin: analytic_field}   # the exact field of the scenario's ground truth
trajectory: {plugin: quintic_polynomial}
goal_selector:
  plugin: furthest_safe_waypoint
  # min_clearance: metres beyond robot_radius (a goal needs the planning radius plus 0.2 m of field distance); side_search:
  # an unsafe furthest waypoint is replaced by a safe point up to 1.5 m beside it before the
  # selector steps back along the path (a stepped-back goal in front of a pole was hovered at)
  params: {min_clearance: 0.2, side_search: 1.5, back_to_path: true}
# Plans the global path of a goal-only scenario (s1_goal_only.yaml) on the prior map, and again
# when the map shows it blocked; a scenario that gives its path keeps it, unless the vehicle is
# stuck at rest on it (FlightOptions::global_replan_when_stuck). As in the other flight
# pipelines it keeps the local planner's robot radius and no clearance beyond it (its clearance
# cost keeps the path off the walls): with 0.2 m more, a 1.0 m door was closed to a 0.3 m
# vehicle and a generated indoor floor had no global path at all.
global_planner:
  plugin: lazy_theta_star
  params: {resolution: 0.2, clearance: 0.0}
local_window: {size: [6.0, 6.0, 3.2]}
robot_radius_margin: 0.0        # the planning radius is the vehicle's (the scenario's robot_radius): the field is exact
stages:
  - name: initial
    solver:
      plugin: ceres
      params: {max_iterations: 50, linear_solver: dense_normal_cholesky}
    costs:
      - {term: waypoint_fit, weight: 10}
      - {term: coefficient_smoothness, weight: 1}
  - name: main
    solver:
      plugin: ceres
      params: {max_iterations: 50, linear_solver: dense_normal_cholesky}
    costs:
      - {term: path_length, weight: 1, samples: 5}
      - {term: esdf_barrier, weight: 3, alpha: 4, sigma: 1.5, spacing: 0.25}   # by arc length: no pole between samples
      - {term: coefficient_smoothness, weight: 0.1}
      - {term: jerk_smoothness, weight: 0.01}   # spreads the acceleration: a plan makes way from a slow start
      - {term: goal, weight: 10000}
      - {term: rest_at_goal, weight: 300}   # the last plans arrive at the path's end at rest (else they circle it)
