# A flight on a voxel ESDF built online from the simulated LiDAR (c3to fly --pipeline ...).
# The LiDAR's +-15 degree rings leave the space below and above the vehicle unobserved; the map
# reads unobserved space as free (unknown_policy: free) and observes every obstacle it flies by.
field:
  plugin: voxel_esdf_field
  params: {voxel_size: 0.1, unknown_policy: free, max_range: 15.0, free_ray_radius_voxels: 1.0}
trajectory: {plugin: quintic_polynomial}
goal_selector:
  plugin: furthest_safe_waypoint
  params: {min_clearance: 0.5}
local_window: {size: [6.0, 6.0, 3.2]}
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
