# The paper's design for a flight (the default of c3to fly): a SIREN trained online in C++ from
# a voxel-ESDF teacher that integrates the simulated LiDAR, planned with Ceres at the paper's
# settings. The network and the training budget are small so that a flight of S1 takes well
# under 3 minutes on 2 cores: 3 x 64 sine layers, ~3300 samples and 5 AdamW steps per scan
# (30 for the first 3). Unobserved space reads as free (see flight_voxel.yaml).
field:
  plugin: siren_field
  params: {hidden_layers: 3, hidden_width: 64, epochs_initial: 30, initial_updates: 3, epochs: 5,
           rays: 200, points_per_ray: 8, surface_samples: 800, free_samples: 900}
  teacher:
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
