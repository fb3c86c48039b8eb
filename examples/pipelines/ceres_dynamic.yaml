# Beyond the paper: the Ceres pipeline plus dynamic feasibility for a 1 m/s time scale
# (velocity and acceleration limits) and a jerk-integral smoothness term.
field: {plugin: analytic_field}   # the exact field of the scenario's ground truth
trajectory: {plugin: quintic_polynomial}
goal_selector:
  plugin: furthest_safe_waypoint
  params: {min_clearance: 0.2}   # metres beyond robot_radius: a goal needs 0.5 m of field distance
local_window: {size: [6.0, 6.0, 3.2]}
robot_radius: 0.3               # metres: every validation sample needs this much clearance
stages:
  - name: initial
    solver:
      plugin: ceres
      params: {max_iterations: 50}
    costs:
      - {term: waypoint_fit, weight: 10}
      - {term: coefficient_smoothness, weight: 1}
  - name: main
    solver:
      plugin: ceres
      params: {max_iterations: 50}
    costs:
      - {term: path_length, weight: 1, samples: 5}
      - {term: esdf_barrier, weight: 3, alpha: 4, sigma: 1.5, samples: 10}
      - {term: jerk_smoothness, weight: 0.01}
      - {term: dynamic_limits, weight: 100, v_max: 2.0, a_max: 3.0}
      - {term: goal, weight: 10000}
