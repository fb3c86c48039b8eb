# A flight on a voxel ESDF built online from the simulated LiDAR (c3to fly --pipeline ...).
# The LiDAR's +-15 degree rings leave the space below and above the vehicle unobserved; the map
# reads unobserved space as free (unknown_space: free) but assumes what it saw continues 0.4 m
# into it (unknown_margin: the rings cut a pole 1.2 m ahead at 1.82 m, and without the margin the
# space over its unseen top reads as clear as open air), and no unseen point reads more than 1 m
# (unknown_max_distance: else unseen space far from what was seen reads clearer than the seen
# corridor and draws the optimiser into it). docs/fields.md.
field:
  plugin: voxel_esdf_field
  params: {voxel_size: 0.1, unknown_space: free, unknown_margin: 0.4, unknown_max_distance: 1.0, max_range: 10.0,
           free_ray_radius_voxels: 1.0}
trajectory: {plugin: quintic_polynomial}
goal_selector:
  plugin: furthest_safe_waypoint
  # min_clearance: metres beyond robot_radius (a goal needs the planning radius plus 0.2 m of
# field distance); side_search:
  # an unsafe furthest waypoint is replaced by a safe point beside it (left or right first), up to
  # 2 m away, instead of stepping back behind the obstacle (as flight_octomap.yaml)
  params: {min_clearance: 0.2, side_search: 2.0, back_to_path: true}
# Plans the global path of a goal-only scenario on the prior map, and again when the map shows it
# blocked or the vehicle is stuck at rest (FlightOptions::global_replan_when_stuck), on the
# flight's map and the prior map together (docs/flight.md); it keeps the local planner's robot
# radius (the vehicle's plus robot_radius_margin), and its clearance cost keeps the path off the
# walls. Space neither map has seen is free to it, as to the local planner: the path is planned
# again when the map shows it blocked. A metre of unseen space costs 3 more than a metre
# of open seen space (unknown_cost; at most 1 more near a wall, from the clearance cost), so a
# replanned path keeps to the rooms and doors the map has seen instead of climbing over a wall
# through the ceiling the LiDAR's rings never saw (a goal-only floor: the vehicle climbed to 0.36 m
# below the ceiling and stalled; 1 and 3 both fly it, 1 loses to the clearance cost in open rooms).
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
