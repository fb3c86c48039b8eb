# A flight on an OctoMap built online from the simulated LiDAR, with its DynamicEDT3D distance
# field over a rolling box around the local window (rolling_margin), so it flies any world, of
# any size, without bounds (c3to fly --pipeline ...; flight_octomap.yaml is the same over a fixed
# box around the S1/S2 corridor). Unobserved space reads as free (see flight_voxel.yaml).
field:
  plugin: octomap_field
  params: {resolution: 0.1, rolling_margin: 1.0, unknown_space: free,
           max_range: 10.0, discretize: true}
trajectory: {plugin: quintic_polynomial}
goal_selector:
  plugin: furthest_safe_waypoint
  params: {min_clearance: 0.2, back_to_path: true}   # a goal needs 0.5 m of field distance; back_to_path: see flight_octomap.yaml
local_window: {size: [6.0, 6.0, 3.2]}
robot_radius: 0.4   # the scenario's 0.3 m robot plus one 10 cm voxel of map error
unknown_is_free: true   # the LiDAR leaves space below and above the vehicle unobserved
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
      - {term: goal, weight: 10000}
      - {term: rest_at_goal, weight: 300}   # the last plans arrive at the path's end at rest (else they circle it)
