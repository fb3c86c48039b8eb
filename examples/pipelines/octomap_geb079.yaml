# The C-3TO planner on a real OctoMap: the geb079 corridor shipped with Debian's liboctomap-dev,
# with distances from DynamicEDT3D (octomap_field). Plan one local step with
#   c3to plan --pipeline examples/pipelines/octomap_geb079.yaml \
#             --scenario examples/scenarios/geb079_corridor.yaml --out out/geb079
# The whole corridor flown closed-loop on this map is the test
# Geb079.FliesTheCorridorClosedLoopOnTheLoadedMap (tests/octomap/geb079_test.cpp).
#
# The corridor is about 2.2 m wide (about 1.1 m clearance on the centre line), and at x = 11.4
# obstacles 1 m apart (a door frame, by their look) leave 0.40 m clearance at best.
# sigma = 1.0 m, the half-width, keeps the barrier near 1 on the centre line and makes it grow
# as e^(alpha (sigma - o)) towards a wall. On the receding-horizon flight sigma 0.6 / 1.0 / 1.5 /
# 2.0 gave the same minimum clearance (0.40 m, at the door) and mean 1.03 / 1.06 / 1.05 / 1.05 m.
# A goal selector clearance of 0.3 m instead of 0.5 m (min_clearance 0 instead of 0.2) gave the same flight.
# The scan leaves small unobserved holes inside the corridor: as obstacles they would halve the
# clearance, so unknown space is free here (as DynamicEDT3D's own example does); on a map still
# being explored use the default, occupied. For the same reason the planner may fly through
# them (unknown_is_free: true); the default, false, fails any plan that touches unknown space.
field:
  plugin: octomap_field
  params:
    map_file: /usr/share/doc/liboctomap-dev/examples/data/geb079.bt
    max_distance: 2.0
    unknown_space: free
    # The flight's LiDAR reaches 100 m: its rays that return nothing (through the map's unknown
    # parts and out of the corridor's ends) would otherwise carve free space that far and grow the
    # EDT box tenfold, to a coarser level whose cells narrow the door (no progress at x = 11.4).
    max_range: 10.0
trajectory: {plugin: quintic_polynomial}
goal_selector:
  plugin: furthest_safe_waypoint
  params: {min_clearance: 0.2}   # metres beyond robot_radius: a goal needs 0.5 m of field distance
local_window: {size: [6.0, 6.0, 3.2]}
robot_radius: 0.3               # metres: every validation sample needs this much clearance
unknown_is_free: true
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
      - {term: esdf_barrier, weight: 3, alpha: 4, sigma: 1.0, samples: 5}
      - {term: coefficient_smoothness, weight: 0.1}
      - {term: goal, weight: 10000}
