# The paper's design for a flight (the default of c3to fly): a SIREN trained online in C++ from
# a voxel-ESDF teacher that integrates the simulated LiDAR, planned with Ceres at the paper's
# settings. As the paper's network starts from the prior map, fly it with a prior survey
# (`c3to fly` does so by default with this embedded pipeline: --prior-survey 2): the first
# initial_updates rounds, one per survey scan, train epochs_initial steps each before take-off;
# in flight every scan trains `epochs` steps, half of the near-surface samples around the newest
# hits (recent_surface_fraction), so that the unmapped obstacle shows within a few scans.
# 3 x 128 sine layers and ~3100 samples per step keep a flight of S1 to about a minute of CPU.
# Unobserved space reads as free (see flight_voxel.yaml).
# No bounds: the network's box is the observed space grown by bounds_margin (1 m), growing as the
# vehicle observes more (the growth leaves the network's function as it was), and the voxel
# teacher grows by itself, so the same pipeline flies corridors, forests, indoor floors and real
# maps. max_range is the teacher's, so that the network's box is what the teacher has observed.
# learning_rate 4e-4: the rate these flights were measured with (the default 1e-4 suits 4 x 256).
field:
  plugin: siren_field
  params: {hidden_layers: 3, hidden_width: 128, epochs_initial: 250, initial_updates: 6, epochs: 15, learning_rate: 4.0e-4,
           recent_surface_fraction: 0.5, rays: 150, points_per_ray: 10, surface_samples: 800, free_samples: 800,
           max_range: 10.0}
  teacher:
    plugin: voxel_esdf_field
    params: {voxel_size: 0.1, unknown_space: free, max_range: 10.0, free_ray_radius_voxels: 1.0}
trajectory: {plugin: quintic_polynomial}
goal_selector:
  plugin: furthest_safe_waypoint
  params: {min_clearance: 0.2, back_to_path: true}   # a goal needs the planning radius plus 0.2 m; back_to_path: see flight_octomap.yaml
# Plans the global path of a goal-only scenario on the prior map, and again when the map shows it
# blocked or the vehicle is stuck (FlightOptions::global_replan_when_stuck), on the flight's map
# and the prior map together (docs/flight.md); it keeps the local planner's robot radius (the
# vehicle's plus robot_radius_margin), and its clearance cost keeps the path off the walls. Space
# neither map has seen is free to it, as to the local planner, but costs extra (unknown_cost: see
# flight_voxel.yaml).
global_planner:
  plugin: lazy_theta_star
  params: {resolution: 0.2, clearance: 0.0, unknown_is_free: true, unknown_cost: 3.0}
local_window: {size: [6.0, 6.0, 3.2]}
robot_radius_margin: 0.1   # the planning radius: the vehicle's (the scenario's robot_radius) plus one 10 cm voxel of map error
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
      - {term: jerk_smoothness, weight: 0.01}   # spreads the acceleration: a plan makes way from a slow start (as in flight_analytic.yaml)
      - {term: goal, weight: 10000}
      - {term: rest_at_goal, weight: 300}   # the last plans arrive at the path's end at rest (else they circle it)
