# The paper's C-3TO planner with Ceres Solver: 6 x 6 x 3.2 m window, stage 1 fits the in-window
# waypoints (50 iterations), stage 2 optimises length, clearance, smoothness and the goal
# (50 iterations, n_ESDF = 5). Plan with:  c3to plan --pipeline ceres.yaml --scenario S.yaml
# The normal-equations Cholesky solve is 1.4x faster than Ceres's default QR on this 15-parameter
# problem (measured with benchmarks/planner) and reaches the same results.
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
      - {term: esdf_barrier, weight: 3, alpha: 4, sigma: 1.5, samples: 5}
      - {term: coefficient_smoothness, weight: 0.1}
      - {term: goal, weight: 10000}
