# The paper's design for a flight (the default of c3to fly): a SIREN trained online in C++ from
# a voxel-ESDF teacher that integrates the simulated LiDAR, planned with Ceres at the paper's
# settings. The network and the training budget are small so that a flight of S1 takes under 3
# minutes on 2 cores: 2 x 64 sine layers, ~1600 samples and 3 AdamW steps per scan (40 for the
# first 2). Unobserved space reads as free (see flight_voxel.yaml).
field:
  plugin: siren_field
  params: {hidden_layers: 2, hidden_width: 64, epochs_initial: 40, initial_updates: 2, epochs: 3,
           rays: 100, points_per_ray: 8, surface_samples: 400, free_samples: 400,
           bounds_min: [-2.0, -4.5, -0.5], bounds_max: [13.0, 4.5, 4.5]}   # the S1/S2 corridor
  teacher:
    plugin: voxel_esdf_field
    params: {voxel_size: 0.1, unknown_space: free, max_range: 10.0, free_ray_radius_voxels: 1.0}
trajectory: {plugin: quintic_polynomial}
goal_selector:
  plugin: furthest_safe_waypoint
  params: {min_clearance: 0.2}   # metres beyond robot_radius: a goal needs 0.5 m of field distance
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
