# A closed-loop flight through a real OctoMap, the geb079 corridor shipped with Debian's
# liboctomap-dev, loaded as the prior map (octomap_field, DynamicEDT3D distances):
#   c3to fly --pipeline examples/pipelines/flight_octomap_geb079.yaml \
#            --scenario examples/scenarios/geb079_flight.yaml --out out/geb079
# The same planner settings as octomap_geb079.yaml (see there why unknown space is free). The EDT
# is a rolling box (rolling_margin): it is built around the local window and moved as the vehicle
# flies, so the first plan does not wait for the EDT of the whole map and each move costs the box,
# not the map. The LiDAR's scans of the ground truth go into the map as the vehicle flies.
field:
  plugin: octomap_field
  params:
    map_file: /usr/share/doc/liboctomap-dev/examples/data/geb079.bt
    max_distance: 2.0
    unknown_space: free
    rolling_margin: 1.0   # the EDT serves the local window plus 1 m around the vehicle, not the map
    max_range: 8.0        # the LiDAR's rays update the map up to 8 m (0.08 m voxels: ray casting costs)
trajectory: {plugin: quintic_polynomial}
goal_selector:
  plugin: furthest_safe_waypoint
  params: {min_clearance: 0.2, back_to_path: true}   # a goal needs 0.5 m of field distance; back_to_path: see flight_octomap.yaml
local_window: {size: [6.0, 6.0, 3.2]}
robot_radius: 0.27   # metres: the scenario's 0.25 m drone plus 2 cm. The door at x = 11.4 leaves 0.40 m on the
                     # loaded map; with 0.3 m every plan there failed in flight (0.28-0.30 m at best) once the
                     # map had taken the LiDAR's scans, and the flight stalled (docs/flight_results.md)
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
      - {term: rest_at_goal, weight: 300}   # the last plans arrive at the path's end at rest (else they circle it)
