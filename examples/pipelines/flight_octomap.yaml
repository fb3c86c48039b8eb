# A flight on an OctoMap built online from the simulated LiDAR, with its DynamicEDT3D distance
# field (c3to fly --pipeline ...). One pipeline for every world (corridors, forests, indoor
# floors, a real map loaded with map_file): no bounds. The EDT box follows the local window
# (rolling_margin): it serves the window grown by 1 m on every side, is computed over that box
# plus max_distance so that its values equal an EDT over the whole map, and is rebuilt from the
# octree when the window leaves it (about every metre flown): its cost grows with the window, not
# with the world. The margin is no property of a world: a larger one moves the box less often and
# makes every move and every scan's update dearer (docs/fields.md). Before the first region of
# interest (a ROS node, c3to probe) the field serves the whole map.
# Unobserved space reads as free, less a 0.4 m margin next to what was seen (unknown_margin,
# docs/fields.md): the LiDAR's rings cut a pole's top and its back, and without the margin the
# optimiser takes the way over or behind what it did not see (S1 seed 2 and S2 seed 1 climbed
# beside the first pole's unseen top and stalled there, no_progress); with 0.5 m the gaps between
# poles behind a pole's unseen back read too narrow for the 0.4 m planning radius (forests 10 and
# 16 no_progress). No unseen point reads more than 1 m (unknown_max_distance, as in
# flight_voxel.yaml): else unseen space far from what was seen reads clearer than the seen rooms.
field:
  plugin: octomap_field
  params: {resolution: 0.1, rolling_margin: 1.0, unknown_space: free, unknown_margin: 0.4, unknown_max_distance: 1.0,
           max_range: 10.0, discretize: true}
trajectory: {plugin: quintic_polynomial}
goal_selector:
  plugin: furthest_safe_waypoint
  # min_clearance: metres beyond robot_radius (a goal needs the planning radius plus 0.2 m of
# field distance); side_search:
  # an unsafe furthest waypoint is replaced by a safe point beside it (left or right first), up to
  # 2 m away, instead of stepping back behind the obstacle (S2's low box: 8 of 8 noisy OctoMap
  # flights reached the goal with it, 15 of 20 without); back_to_path: a vehicle carried out of
  # reach of the path (S2 seed 4 climbed over the low box's unseen top until no waypoint was in
  # its 3.2 m high window, then hovered) flies back towards it
  params: {min_clearance: 0.2, side_search: 2.0, back_to_path: true}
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
# The planning radius: the vehicle's (the scenario's robot_radius) plus 3 cm. The field reads the
# distance to the occupied voxels' boxes, and an occupied voxel covers the whole voxel the surface
# lies in; the LiDAR's range noise marks the voxel in front of it too, so a 1.0 m door reads
# 0.7-0.9 m wide. It reads farther than the truth only where a round surface clips a voxel's
# corner and the voxel stays free (tests/octomap: at most 2.7 cm at 0.1 m, on a pole's diagonal):
# the margin covers that, and no more, since every centimetre more narrows every door by two.
# (Indoor floors stalled at doors with 5 cm; 2.5 cm, chosen on path 5, 13, 18, 19, 36 and
# goal-only 5, 12, 16, 29, covered the reading between cell centres this field had before; every
# flight bench checks the margin, docs/flight_results.md.)
robot_radius_margin: 0.03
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
